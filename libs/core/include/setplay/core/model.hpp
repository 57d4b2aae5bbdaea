// The Setplay language as values: what the parser builds, the validator checks, the
// printer writes and the JSON form mirrors. Free of any wire format and of Spirit.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <type_traits>
#include <utility>
#include <string>
#include <variant>
#include <vector>

namespace setplay {

// Where a node was written: byte offsets [begin, end) into the source text.
// Spans say where, not what: node equality ignores them, so parse(print(x)) == x holds
// node for node although every offset moved. Compare .begin/.end to test positions.
struct Span {
  std::uint32_t begin = 0;
  std::uint32_t end = 0;
  friend bool operator==(const Span&, const Span&) { return true; }
  bool empty() const { return begin == end; }
};

// A heap cell with value semantics, for the recursive parts of the tree.
template <class T>
class Box {
 public:
  Box() : ptr_(std::make_unique<T>()) {}
  Box(T value) : ptr_(std::make_unique<T>(std::move(value))) {}
  Box(const Box& other) : ptr_(std::make_unique<T>(*other.ptr_)) {}
  Box(Box&&) noexcept = default;
  Box& operator=(const Box& other) {
    if (this != &other) ptr_ = std::make_unique<T>(*other.ptr_);
    return *this;
  }
  Box& operator=(Box&&) noexcept = default;
  T& operator*() { return *ptr_; }
  const T& operator*() const { return *ptr_; }
  T* operator->() { return ptr_.get(); }
  const T* operator->() const { return ptr_.get(); }
  friend bool operator==(const Box& a, const Box& b) { return *a.ptr_ == *b.ptr_; }

 private:
  std::unique_ptr<T> ptr_;  // never null, except after a move
};

// An optional value kept on the heap: 8 bytes in its parent where std::optional<Condition>
// takes 280, for the large parts that many nodes leave out (a transition's condition, a
// participant's position). The subset of std::optional's interface the layers use, so
// `if (s.condition) use(*s.condition)` and `s.condition = c` read the same.
template <class T>
class OptionalBox {
 public:
  OptionalBox() = default;
  OptionalBox(std::nullopt_t) {}
  OptionalBox(T value) : ptr_(std::make_unique<T>(std::move(value))) {}
  OptionalBox(const OptionalBox& other) : ptr_(other.ptr_ ? std::make_unique<T>(*other.ptr_) : nullptr) {}
  OptionalBox(OptionalBox&&) noexcept = default;
  OptionalBox& operator=(const OptionalBox& other) {
    if (this != &other) ptr_ = other.ptr_ ? std::make_unique<T>(*other.ptr_) : nullptr;
    return *this;
  }
  OptionalBox& operator=(OptionalBox&&) noexcept = default;
  OptionalBox& operator=(std::nullopt_t) {
    ptr_.reset();
    return *this;
  }
  // A template, so that `box = {}` picks the (non-template) move assignment: empty.
  template <class U = T>
    requires std::is_constructible_v<T, U&&> && (!std::is_same_v<std::remove_cvref_t<U>, OptionalBox>)
  OptionalBox& operator=(U&& value) {
    if (ptr_) *ptr_ = T(std::forward<U>(value));
    else ptr_ = std::make_unique<T>(std::forward<U>(value));
    return *this;
  }

  bool has_value() const { return ptr_ != nullptr; }
  explicit operator bool() const { return has_value(); }
  T& operator*() { return *ptr_; }
  const T& operator*() const { return *ptr_; }
  T* operator->() { return ptr_.get(); }
  const T* operator->() const { return ptr_.get(); }
  T& value() {
    if (!ptr_) throw std::bad_optional_access();
    return *ptr_;
  }
  const T& value() const {
    if (!ptr_) throw std::bad_optional_access();
    return *ptr_;
  }
  template <class U>
  T value_or(U&& fallback) const {
    return ptr_ ? *ptr_ : static_cast<T>(std::forward<U>(fallback));
  }
  void reset() { ptr_.reset(); }
  template <class... Args>
  T& emplace(Args&&... args) {
    ptr_ = std::make_unique<T>(std::forward<Args>(args)...);
    return *ptr_;
  }
  friend bool operator==(const OptionalBox& a, const OptionalBox& b) {
    if (!a.ptr_ || !b.ptr_) return !a.ptr_ && !b.ptr_;
    return *a.ptr_ == *b.ptr_;
  }
  friend bool operator==(const OptionalBox& a, std::nullopt_t) { return !a.ptr_; }
  // As std::optional: equal to a value when it holds an equal one.
  template <class U>
    requires(!std::is_same_v<std::remove_cvref_t<U>, OptionalBox> &&
             !std::is_same_v<std::remove_cvref_t<U>, std::nullopt_t>)
  friend bool operator==(const OptionalBox& a, const U& value) {
    return a.ptr_ && *a.ptr_ == value;
  }

 private:
  std::unique_ptr<T> ptr_;  // null: no value
};

// A `;` line comment (our extension). Kept so that a format does not lose it.
struct Comment {
  std::string text;  // without the leading ';' and without the line end
  Span span;
  bool operator==(const Comment&) const = default;
};

// A real number as written, or the name of an integer/decimal parameter standing for it.
struct Number {
  double value = 0;
  std::string param;  // non-empty: a parameter reference, `value` is then meaningless
  bool operator==(const Number&) const = default;
  bool is_param() const { return !param.empty(); }
};

enum class Team { our, opp };

// A role (`receiver`, `(playerRole :roleName receiver)`) or an explicit player
// (`(player :team our :number 7)`; number 0 is the "all eleven" wildcard).
struct PlayerRef {
  std::string role;  // non-empty: a role reference
  Team team = Team::our;
  std::uint32_t number = 0;
  Span span;
  bool operator==(const PlayerRef&) const = default;
  bool is_role() const { return !role.empty(); }
};

// ---------------------------------------------------------------------------- points
struct Point;

struct PointXY {  // (pt :x X :y Y)
  Number x, y;
  bool operator==(const PointXY&) const = default;
};
struct PointBall {  // (pt ball)
  bool operator==(const PointBall&) const = default;
};
struct PointOfPlayer {  // (pt :player P)
  PlayerRef player;
  bool operator==(const PointOfPlayer&) const = default;
};
struct PointRelative {  // (ptRel :x X :y Y :pt P): P shifted by (X, Y)
  Number x, y;
  Box<Point> origin;
  bool operator==(const PointRelative&) const = default;
};
struct PointVariable {  // (ptVar :name N [:value P])
  std::string name;
  std::optional<Box<Point>> value;
  bool operator==(const PointVariable&) const = default;
};
struct PointParam {  // a bare parameter name
  std::string name;
  bool operator==(const PointParam&) const = default;
};
struct PointArithmetic {  // (+ P Q), also - * /
  char op = '+';
  Box<Point> lhs, rhs;
  bool operator==(const PointArithmetic&) const = default;
};

struct Point {
  std::variant<PointXY, PointBall, PointOfPlayer, PointRelative, PointVariable, PointParam,
               PointArithmetic>
      value;
  Span span;
  bool operator==(const Point&) const = default;
};

// --------------------------------------------------------------------------- regions
struct Region;

struct RegionNamed {  // (regNamed :name N); the names are in vocabulary.hpp's field profiles
  std::string name;
  bool operator==(const RegionNamed&) const = default;
};
struct RegionVariable {  // (regVar :name N [:value R])
  std::string name;
  std::optional<Box<Region>> value;
  bool operator==(const RegionVariable&) const = default;
};
struct RegionParam {  // a bare parameter name (point or region parameter)
  std::string name;
  bool operator==(const RegionParam&) const = default;
};
struct Arc {  // (arc :center P :radius_small R :radius_large R :angle_begin A :angle_span A)
  Point center;
  Number radius_small, radius_large, angle_begin, angle_span;  // metres, degrees
  bool operator==(const Arc&) const = default;
};
struct Triangle {  // (triang :points (list P P P)); the validator checks the count
  std::vector<Point> points;
  bool operator==(const Triangle&) const = default;
};
struct Rectangle {  // (rec :points (list P P)): two opposite corners
  std::vector<Point> points;
  bool operator==(const Rectangle&) const = default;
};

struct Region {
  std::variant<Point, RegionNamed, RegionVariable, RegionParam, Arc, Triangle, Rectangle> value;
  Span span;
  bool operator==(const Region&) const = default;
};

// --------------------------------------------------------------------------- actions
// Action and condition kinds, their names and argument shapes are tabled in
// vocabulary.hpp; one flat node per family keeps every layer table-driven.
enum class ActionKind : std::uint8_t {
  pos, bto, mark, markl, markGoal, oline, clear, hold, dribble, shoot, tackle, intercept,
  receiveBall, stop, attentionTo, htype, seq, moveToOffSideLine,
  extension  // an unknown head of a known shape; `name` holds it
};

// What `attentionTo :object` looks at.
struct AttentionObject {
  enum class Kind : std::uint8_t { ball, opp_goal, own_goal, player } kind = Kind::ball;
  PlayerRef player;  // for Kind::player
  Span span;
  bool operator==(const AttentionObject&) const = default;
};

struct Action {
  ActionKind kind = ActionKind::hold;
  std::string name;                      // the head as written; canonical for known kinds
  std::optional<Box<Region>> region;     // :region
  std::vector<PlayerRef> players;        // :players
  OptionalBox<std::string> type;         // :type normal|fast|slow (or a team's own)
  std::vector<AttentionObject> objects;  // attentionTo :object
  OptionalBox<Number> value;             // htype N, moveToOffSideLine :y D
  std::vector<Action> actions;           // seq
  Span span;
  bool operator==(const Action&) const = default;
};

// ------------------------------------------------------------------------ conditions
enum class ConditionKind : std::uint8_t {
  true_, false_, ppos, bpos, bowner, playm, canShoot, canPassPl, canPassReg, and_, or_, not_,
  compare,  // (time > 100), (our_goals == 1), (opp_goals ...), (goal_diff ...)
  nearOffsideLine,
  extension  // an unknown head of a known shape; `name` holds it
};

enum class CompareOp : std::uint8_t { lt, le, eq, ne, ge, gt };

struct Condition {
  ConditionKind kind = ConditionKind::true_;
  std::string name;                    // the head as written; canonical for known kinds
  std::vector<PlayerRef> players;      // :players, or :from of canPassPl/canPassReg
  std::vector<PlayerRef> to_players;   // :to of canPassPl
  std::optional<Box<Region>> region;   // :region, or :to of canPassReg
  std::optional<std::uint32_t> min, max;  // ppos
  std::string play_mode;               // playm
  std::string subject;                 // compare: time | our_goals | opp_goals | goal_diff
  CompareOp op = CompareOp::eq;        // compare
  std::int64_t operand = 0;            // compare
  OptionalBox<std::string> type;       // extension :type
  std::vector<Condition> operands;     // and, or (any count), not (one)
  Span span;
  bool operator==(const Condition&) const = default;
};

// ------------------------------------------------------------------ steps and plays
struct Directive {  // (do|dont :players L :actions A)
  bool forbid = false;  // dont
  std::vector<PlayerRef> players;
  std::vector<Action> actions;
  Span span;
  bool operator==(const Directive&) const = default;
};

enum class TransitionKind : std::uint8_t { next_step, finish, abort };

struct Transition {
  TransitionKind kind = TransitionKind::next_step;
  std::uint32_t next_step = 0;  // for next_step
  OptionalBox<Condition> condition;
  std::vector<Directive> directives;
  std::vector<Comment> comments;  // written before this transition
  Span span;
  bool operator==(const Transition&) const = default;
};

struct Participant {  // ROLE, or (at ROLE REGION)
  PlayerRef player;
  OptionalBox<Region> at;
  Span span;
  bool operator==(const Participant&) const = default;
};

struct Step {
  std::uint32_t id = 0;
  std::uint32_t wait_time = 0;   // cycles
  std::uint32_t abort_time = 0;  // cycles; 0 means no timeout
  std::vector<Participant> participants;
  OptionalBox<Condition> condition;
  std::optional<PlayerRef> lead_player;
  std::vector<Transition> transitions;
  std::vector<Comment> comments;  // written before this step
  Span span;
  bool operator==(const Step&) const = default;
};

enum class ParamType : std::uint8_t { integer, decimal, region, point };

struct Parameter {  // (integer :name N), (decimal ...), (regVar ...), (ptVar ...), (parameter :name N :type T)
  std::string name;
  ParamType type = ParamType::integer;
  Span span;
  bool operator==(const Parameter&) const = default;
};

struct Setplay {
  std::string name;
  std::optional<std::uint32_t> id;
  bool invertible = false;
  std::string version;                 // free token, e.g. splanner_1.5; empty: absent
  OptionalBox<std::string> comment;    // :comment ( free text ), without the parentheses
  std::vector<Parameter> parameters;
  std::vector<PlayerRef> players;      // declared roles and explicit players
  OptionalBox<Condition> abort_condition;
  std::vector<Step> steps;
  std::vector<Comment> comments;          // written before this setplay
  std::vector<Comment> trailing_comments;  // after its last step, inside it
  Span span;
  bool operator==(const Setplay&) const = default;
};

// A whole file: any number of setplays.
struct Document {
  std::vector<Setplay> setplays;
  std::vector<Comment> trailing_comments;  // after the last setplay
  bool operator==(const Document&) const = default;
};

}  // namespace setplay

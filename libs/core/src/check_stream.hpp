// The pieces of `setplay check`'s one-setplay-at-a-time path (check_each, setplay.hpp)
// that only core uses: the parser handing over each setplay, the validator and the
// profile inference fed one setplay at a time.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "setplay/core/setplay.hpp"

namespace setplay {

// parse() for a command that looks at one setplay at a time (`setplay check` of a large
// file): each setplay goes to `each` as soon as it is built, recovered ones too, and is
// not kept afterwards (`each` may move from it); the document's trailing comments are
// not collected. `next_offset` is where the text after that setplay begins: every syntax
// problem found later lies at or past it. Syntax problems are appended to `diagnostics`
// as found, not sorted (a batch's tokenizer's, then the builder's); sorted stably by
// position, the whole list is parse()'s.
using SetplayHandler = std::function<void(Setplay& setplay, std::uint32_t next_offset)>;
void parse_each(std::string_view text, const ParseLimits& limits, Diagnostics& diagnostics,
                const SetplayHandler& each);

namespace detail {
// A set of byte strings in one block of text and an open-addressed table of their
// indices: a file of a million setplays must not hold a million hash nodes.
class SeenKeys {
 public:
  bool insert(std::string_view key);  // false when it was there already

 private:
  std::string_view key(std::uint32_t index) const;
  void grow();
  std::string text_;
  std::vector<std::uint32_t> ends_;   // key i is text_[ends_[i - 1], ends_[i])
  std::vector<std::uint32_t> slots_;  // key index + 1; 0: empty
};
}  // namespace detail

// validate() a setplay at a time, for setplays handed over by parse_each(): fed a
// document's setplays in order, check() finds what validate() finds with Target::none,
// batch by batch. Holds only the names and ids seen so far (for W261 and W262).
class SetplayValidator {
 public:
  // The findings of the next setplay under each of `profiles` (at least one) into the
  // batch of the same index (replacing what it held), each in source order. True when
  // they cannot differ between those profiles (the checks never looked at the profile):
  // then only the first batch is filled.
  bool check(const Setplay& setplay, std::span<const FieldProfile* const> profiles,
             std::span<Diagnostics> batches);
  // For validate(): the same findings, appended to `out` unsorted; under a target its
  // agent rules too (agent_checks.hpp), with the set piece's ball when known.
  void check_unsorted(const Setplay& setplay, const FieldProfile& profile, Diagnostics& out,
                      Target target = Target::none, std::optional<Vec2> ball = std::nullopt);

 private:
  void header(const Setplay& setplay, Diagnostics& out);
  detail::SeenKeys names_, ids_;
};

// infer_profile() a setplay at a time: add() a document's setplays in order.
class ProfileInference {
 public:
  void add(const Setplay& setplay);
  // infer_profile() of a document of the setplays added so far.
  const FieldProfile& result() const;
  bool any() const { return any_; }  // whether a literal point was seen
  // What result() may still become, whatever setplays are added later: the profiles
  // holding every point so far and the default one, smallest first, without repeats.
  // One left: the profile is decided.
  std::vector<const FieldProfile*> candidates() const;

 private:
  bool any_ = false;
  double far_x_ = 0, far_y_ = 0;
};

}  // namespace setplay

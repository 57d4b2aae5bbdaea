// The one shape of a failure that is not a diagnostic: reading a file, decoding JSON,
// writing a library file. A value or a Failure; callers test it and read one or the
// other (like C++23's std::expected, which GCC 12 lacks). Header-only, so core, which
// does no I/O, can use it too. Diagnostics (FILE:LINE:COL ... [code]) stay Diagnostics.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <variant>

namespace setplay {

struct Failure {
  std::string message;     // for people; names what failed and why
  std::string where = {};  // optional: the JSON pointer ("/setplays/0/name") or file it is about
};

// "WHERE: MESSAGE", or the message alone when it is about no field.
inline std::string describe(const Failure& failure) {
  return failure.where.empty() ? failure.message : failure.where + ": " + failure.message;
}

template <class T>
class [[nodiscard]] Result {
 public:
  Result(T value) : state_(std::in_place_index<0>, std::move(value)) {}
  Result(Failure failure) : state_(std::in_place_index<1>, std::move(failure)) {}

  bool ok() const { return state_.index() == 0; }
  explicit operator bool() const { return ok(); }

  // Only when ok() (std::get throws std::bad_variant_access otherwise).
  T& value() & { return std::get<0>(state_); }
  const T& value() const& { return std::get<0>(state_); }
  T&& value() && { return std::get<0>(std::move(state_)); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }

  // Only when !ok().
  const Failure& error() const { return std::get<1>(state_); }

 private:
  std::variant<T, Failure> state_;
};

template <>
class [[nodiscard]] Result<void> {
 public:
  Result() = default;  // success
  Result(Failure failure) : failure_(std::move(failure)) {}

  bool ok() const { return !failure_.has_value(); }
  explicit operator bool() const { return ok(); }
  const Failure& error() const { return *failure_; }  // only when !ok()

 private:
  std::optional<Failure> failure_;
};

}  // namespace setplay

// `SETPLAY_TRY(name, expr)`: evaluates `expr` (a Result<T>); on a Failure returns it from
// the enclosing function (whose Result type takes a Failure), else binds its value to
// `name`.
#define SETPLAY_TRY_CONCAT_(a, b) a##b
#define SETPLAY_TRY_NAME_(line) SETPLAY_TRY_CONCAT_(setplay_try_result_, line)
#define SETPLAY_TRY(name, expr)                                    \
  auto SETPLAY_TRY_NAME_(__LINE__) = (expr);                       \
  if (!SETPLAY_TRY_NAME_(__LINE__)) return SETPLAY_TRY_NAME_(__LINE__).error(); \
  auto name = std::move(*SETPLAY_TRY_NAME_(__LINE__))

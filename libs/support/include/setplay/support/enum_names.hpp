// One name table per enum: the names an enum is written with in files, messages and
// /api/profiles, and the reverse lookup, from one list instead of a switch and a loop
// at each place that reads a name back. Rows are in the enum's order (checked at
// compile time where the table is made with `in_order`).
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>

namespace setplay {

template <class E>
struct EnumName {
  E value;
  std::string_view name;
};

template <class E, std::size_t N>
class EnumNames {
 public:
  constexpr explicit EnumNames(const EnumName<E> (&rows)[N]) {
    for (std::size_t i = 0; i < N; ++i) rows_[i] = rows[i];
  }

  // The value's name; empty for a value the table lacks.
  constexpr std::string_view name(E value) const {
    for (const EnumName<E>& row : rows_)
      if (row.value == value) return row.name;
    return {};
  }
  constexpr std::optional<E> parse(std::string_view name) const {
    for (const EnumName<E>& row : rows_)
      if (row.name == name) return row.value;
    return std::nullopt;
  }
  // "a, b, c", or with `last` before the last name: "a, b or c".
  std::string list(std::string_view last = ", ") const {
    std::string text;
    for (std::size_t i = 0; i < N; ++i) {
      if (i) text += i + 1 == N ? last : std::string_view(", ");
      text += rows_[i].name;
    }
    return text;
  }
  // Rows whose values are 0, 1, 2, ... in order: then every enumerator below N has a name.
  constexpr bool in_order() const {
    for (std::size_t i = 0; i < N; ++i)
      if (static_cast<std::size_t>(static_cast<std::underlying_type_t<E>>(rows_[i].value)) != i) return false;
    return true;
  }
  // The names alone, in the rows' order: for a span of names that outlives the table.
  constexpr std::array<std::string_view, N> names() const {
    std::array<std::string_view, N> out{};
    for (std::size_t i = 0; i < N; ++i) out[i] = rows_[i].name;
    return out;
  }
  static constexpr std::size_t size() { return N; }
  constexpr auto begin() const { return rows_.begin(); }
  constexpr auto end() const { return rows_.end(); }

 private:
  std::array<EnumName<E>, N> rows_{};
};

// `enum_names<Outcome>({{Outcome::finished, "finished"}, ...})`
template <class E, std::size_t N>
constexpr EnumNames<E, N> enum_names(const EnumName<E> (&rows)[N]) {
  return EnumNames<E, N>(rows);
}

}  // namespace setplay

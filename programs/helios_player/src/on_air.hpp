// The setplay messages as rcssserver carries them (docs/rcss.md, "On the air"): a say of
// at most 10 characters, of which librcsc's free-message header takes the first, so a
// message has 9. The start is written as the FC Portugal agent writes it (`S`, the id in
// 3 characters, one character per role: 1-9, a = 10, b = 11); the step forms travel as
// text. Pure functions: no librcsc, so they are tested in `make test`.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace setplay::helios {

inline constexpr std::size_t kAirLength = 9;  // the say's 10 characters less the header
inline constexpr char kAirHeader = '9';        // librcsc's header of a 9-character free message

// The executor's text (exec::encode_message) as the 9 characters said, padded with
// spaces; nullopt when it does not fit (more than 5 roles, an id outside -99..999, a
// player number above 11).
std::optional<std::string> to_air(std::string_view text);
// What was heard (9 characters, the header already taken off) as the executor's text;
// nullopt for what is not one of our forms (the executor would ignore it anyway).
std::optional<std::string> from_air(std::string_view air);

}  // namespace setplay::helios

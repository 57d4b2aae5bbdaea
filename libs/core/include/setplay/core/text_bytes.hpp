// The bytes a setplay text may hold: UTF-8 without NUL (E102, E103 in docs/diagnostics.md).
// One definition for the lexer and for the server's rule on what a save may write.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

namespace setplay {

inline std::uint32_t width_of_utf8_lead(unsigned char lead) {
  if (lead < 0x80) return 1;
  if (lead >= 0xC2 && lead <= 0xDF) return 2;
  if (lead >= 0xE0 && lead <= 0xEF) return 3;
  if (lead >= 0xF0 && lead <= 0xF4) return 4;
  return 0;
}

// Length of the well-formed UTF-8 sequence at text[i], 0 if there is none.
inline std::uint32_t utf8_sequence_at(std::string_view text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char lead = byte(i);
  const std::uint32_t width = width_of_utf8_lead(lead);
  if (width <= 1 || i + width > text.size()) return width == 1 ? 1 : 0;
  for (std::uint32_t k = 1; k < width; ++k)
    if ((byte(i + k) & 0xC0) != 0x80) return 0;
  const unsigned char second = byte(i + 1);
  if (lead == 0xE0 && second < 0xA0) return 0;  // overlong
  if (lead == 0xED && second > 0x9F) return 0;  // surrogates
  if (lead == 0xF0 && second < 0x90) return 0;  // overlong
  if (lead == 0xF4 && second > 0x8F) return 0;  // above U+10FFFF
  return width;
}

struct BadTextByte {
  std::size_t offset = 0;
  bool nul = false;  // a NUL byte (E102); otherwise a byte that is not UTF-8 (E103)
};

// The first byte of `text` that no setplay text may hold; nullopt when it is all UTF-8.
inline std::optional<BadTextByte> first_bad_text_byte(std::string_view text) {
  for (std::size_t i = 0; i < text.size();) {
    const auto byte = static_cast<unsigned char>(text[i]);
    if (byte == 0) return BadTextByte{i, true};
    if (byte < 0x80) {
      ++i;
      continue;
    }
    const std::uint32_t width = utf8_sequence_at(text, i);
    if (width == 0) return BadTextByte{i, false};
    i += width;
  }
  return std::nullopt;
}

}  // namespace setplay

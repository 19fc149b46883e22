// Byte-level check that a deck is text: no NUL or control bytes, valid UTF-8.

#include <fmt/format.h>

#include "frate/errors.hpp"
#include "frate/namelist.hpp"

namespace frate::namelist {

namespace {

// length of the UTF-8 sequence starting at s[i], 0 when it is not valid
std::size_t utf8_length(std::string_view s, std::size_t i) {
  const auto b0 = static_cast<unsigned char>(s[i]);
  if (b0 < 0x80) return 1;
  std::size_t n = 0;
  unsigned lo = 0x80, hi = 0xBF;  // allowed range of the second byte
  if (b0 >= 0xC2 && b0 <= 0xDF) {
    n = 2;
  } else if (b0 >= 0xE0 && b0 <= 0xEF) {
    n = 3;
    if (b0 == 0xE0) lo = 0xA0;  // no overlong forms
    if (b0 == 0xED) hi = 0x9F;  // no surrogates
  } else if (b0 >= 0xF0 && b0 <= 0xF4) {
    n = 4;
    if (b0 == 0xF0) lo = 0x90;
    if (b0 == 0xF4) hi = 0x8F;  // nothing above U+10FFFF
  } else {
    return 0;
  }
  if (i + n > s.size()) return 0;
  for (std::size_t k = 1; k < n; ++k) {
    const auto b = static_cast<unsigned char>(s[i + k]);
    const unsigned l = k == 1 ? lo : 0x80, h = k == 1 ? hi : 0xBF;
    if (b < l || b > h) return 0;
  }
  return n;
}

}  // namespace

std::string quote40(std::string_view s) {
  // whole UTF-8 characters only
  std::size_t n = 0, chars = 0;
  while (n < s.size() && chars < 40) {
    const std::size_t k = utf8_length(s, n);
    n += k == 0 ? 1 : k;
    ++chars;
  }
  return n < s.size() ? std::string(s.substr(0, n)) + "..." : std::string(s);
}

void check_text(std::string_view text, const std::string& file_name) {
  int line = 1, column = 1;
  std::size_t i = 0, line_start = 0;
  while (i < text.size()) {
    if (static_cast<std::size_t>(column) > k_max_line_chars) {
      throw InputError({file_name, line, 0, {}, {}},
                       fmt::format("line {} is longer than {} characters: '{}'", line, k_max_line_chars,
                                   quote40(text.substr(line_start))));
    }
    const auto b = static_cast<unsigned char>(text[i]);
    // control bytes other than the usual white space
    const bool control = (b < 0x20 && b != '\t' && b != '\n' && b != '\r' && b != '\f' && b != '\v') ||
                         b == 0x7F;
    if (control) {
      throw InputError({file_name, line, column, {}, {}},
                       fmt::format("the deck is not text: byte 0x{:02X}{} (a binary file?)", b,
                                   b == 0 ? " (NUL)" : ""));
    }
    const std::size_t n = utf8_length(text, i);
    if (n == 0) {
      throw InputError({file_name, line, column, {}, {}},
                       fmt::format("the deck is not text: byte 0x{:02X} is not valid UTF-8", b));
    }
    if (b == '\n') {
      ++line;
      column = 1;
      line_start = i + 1;
    } else {
      ++column;
    }
    i += n;
  }
}

}  // namespace frate::namelist

#pragma once
// TOML files (studies, criteria) are read as ASCII: toml++ 3.3 (Debian 12) reaches an
// unreachable branch on some non-ASCII whitespace (found by fuzz/fuzz_study.cpp), and
// nothing in a study or criteria file needs more than ASCII.

#include <string>
#include <string_view>

#include <fmt/format.h>

#include "frate/errors.hpp"

namespace frate {

/// Throws InputError at the first byte outside printable ASCII, tab, CR and LF.
inline void require_ascii(std::string_view text, const std::string& file) {
  int line = 1, column = 1;
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (c >= 0x80 || (c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7f)
      throw InputError({file, line, column, "", ""},
                       fmt::format("byte 0x{:02X} is not ASCII text: study and criteria files are read as ASCII", c));
    if (c == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
}

}  // namespace frate

#pragma once
// What the TOML readers (studies, criteria files) share: the parse of a whole document
// and typed reads whose errors name file, line, column, table and key. Include it only
// where toml++ is there (FRATE_HAVE_TOML).

#include <cmath>
#include <string>
#include <string_view>

#include <fmt/format.h>

// toml++ 3.3 asserts in parse_key() that a table header starts with a key character, then
// reports the very case it asserted away as an error ("[`set]": "expected bare key starting
// character or string delimiter"; fuzz/fuzz_study.cpp found it). With asserts on that is an
// abort, and under NDEBUG with clang the assertion becomes __builtin_assume, undefined
// behaviour. So toml++'s assertions are off, and NDEBUG is lifted while it is read so that
// they never turn into assumptions: the error is reported in every build. This header is the
// only one that includes toml++, so every translation unit sees the same definitions.
#define TOML_ASSERT(expr) static_cast<void>(0)
#if defined(NDEBUG)
#undef NDEBUG
#define FRATE_TOML_NDEBUG
#endif
#include <toml++/toml.h>
#if defined(FRATE_TOML_NDEBUG)
#define NDEBUG
#undef FRATE_TOML_NDEBUG
#endif

#include "core/ascii.hpp"
#include "frate/errors.hpp"

namespace frate {

/// Parses a TOML document read as ASCII (core/ascii.hpp); a syntax error is an InputError
/// at its line and column.
inline toml::table parse_toml(std::string_view text, const std::string& file) {
  require_ascii(text, file);
  try {
    return toml::parse(text, file);
  } catch (const toml::parse_error& e) {
    const auto& b = e.source().begin;
    throw InputError({file, static_cast<int>(b.line), static_cast<int>(b.column), "", ""},
                     std::string(e.description()));
  }
}

/// Typed reads of one file's nodes: `group` is the table, `var` the key.
struct TomlReader {
  std::string file;

  InputError error(const toml::source_region& at, const std::string& group, const std::string& var,
                   const std::string& problem) const {
    return InputError({file, static_cast<int>(at.begin.line), static_cast<int>(at.begin.column), group, var},
                      problem);
  }
  /// A finite number (an integer converts).
  double number(const toml::node& n, const std::string& group, const std::string& var) const {
    if (auto v = n.value<double>()) {
      if (!std::isfinite(*v))
        throw error(n.source(), group, var, fmt::format("expected a finite number, got {}", *v));
      return *v;
    }
    throw error(n.source(), group, var, n.is_boolean() ? "expected a number, got a boolean (true / false)"
                                                       : "expected a number");
  }
  std::string string(const toml::node& n, const std::string& group, const std::string& var) const {
    if (auto v = n.value<std::string>()) return *v;
    throw error(n.source(), group, var, "expected a string");
  }
  bool boolean(const toml::node& n, const std::string& group, const std::string& var) const {
    if (auto v = n.value_exact<bool>()) return *v;
    throw error(n.source(), group, var, "expected true or false");
  }
};

}  // namespace frate

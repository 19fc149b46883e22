#pragma once
// The message a study text is refused with, for tests of exact messages.

#include <string>

#include "frate/sweep.hpp"
#include "support/errors.hpp"

namespace frate::testing {

/// What parse_study(text, "s.toml") threw as a frate::Error, or "no error".
inline std::string study_error(const std::string& text) {
  return error_of([&] { (void)parse_study(text, "s.toml"); });
}

}  // namespace frate::testing

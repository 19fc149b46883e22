#pragma once
// The message a frate::Error carries, for tests of exact messages.

#include <functional>
#include <string>

#include "frate/errors.hpp"

namespace frate::testing {

/// What `f` threw as a frate::Error, or "no error".
inline std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace frate::testing

#pragma once
// A WHEELSET input with its description changed, for the wheelset and truck tests.

#include <functional>
#include <memory>

#include "frate/input.hpp"
#include "frate/wheelset.hpp"

namespace frate::testing {

/// `in` with `change` applied to a copy of its wheelset description.
inline Input with(const Input& in, const std::function<void(WheelsetDescription&)>& change) {
  auto d = std::make_shared<WheelsetDescription>(*wheelset_description(in));
  change(*d);
  Input out = in;
  out.vehicle = std::move(d);
  return out;
}

}  // namespace frate::testing

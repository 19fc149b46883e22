#pragma once
#include "frate/compat.hpp"
#include "frate/input.hpp"
#include "frate/model.hpp"

namespace frate::vehicles {

/// The FRATF1 model of a validated deck (the rail input is set by the factory).
/// Throws ModelError when the deck cannot make one.
Model build_fratf1(const Input& in, const CompatProfile& cp);

}  // namespace frate::vehicles

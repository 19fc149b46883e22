#pragma once
// Tests look inside a model's vehicle through these.

#include <stdexcept>

#include "frate/model.hpp"
#include "vehicles/fratf1/fratf1.hpp"
#include "vehicles/fratx1/fratx1.hpp"

namespace frate::test {

inline const vehicles::Fratx1& fratx1(const Model& m) {
  const auto* v = dynamic_cast<const vehicles::Fratx1*>(m.vehicle.get());
  if (!v) throw std::logic_error("not a FRATX1 model");
  return *v;
}

inline const vehicles::Fratf1& fratf1(const Model& m) {
  const auto* v = dynamic_cast<const vehicles::Fratf1*>(m.vehicle.get());
  if (!v) throw std::logic_error("not a FRATF1 model");
  return *v;
}

/// The parts both vehicles share.
inline const ModelCore& core(const Model& m) {
  if (const auto* x = dynamic_cast<const vehicles::Fratx1*>(m.vehicle.get())) return x->core();
  return fratf1(m).core();
}

}  // namespace frate::test

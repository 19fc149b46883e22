#pragma once
// Assembly helpers shared by the FRATX1 and FRATF1 model builders.

#include <array>

#include "elements/truck.hpp"
#include "frate/compat.hpp"
#include "frate/input.hpp"
#include "frate/model.hpp"
#include "model/excitation.hpp"
#include "model/model_core.hpp"

namespace frate::detail {

constexpr double pi = 3.14159265358979323846;

/// Throws ModelError unless v > 0.
void require_positive(double v, const char* name);

/// The number of ladings n (MLAD(1..n) > 0, numbered from 1), each with INLAD and its
/// vertical KLAD > 0. `max_lading` is how many the configuration carries (FRATX1 4;
/// FRATF1 2 per trailer NMAS includes). Throws ModelError otherwise.
int count_ladings(const Vehic& v, int max_lading);

/// Truck B (b = 0: springs 1-6) or A (b = 1: 7-12) with the CompatProfile's truck switches;
/// f4s is the carbody dead weight on the truck (MCPL's C1), lb.
elements::TruckParams make_truck(const Input& in, const CompatProfile& cp, int b, double f4s);

/// The forcing functions of Section 6, with g and the degree constant of the profile.
Excitation make_excitation(const Input& in, double g, double deg);

/// FRATF1 assembly (src/model/build_fratf1.cpp).
Model build_fratf1(const Input& in, const CompatProfile& cp);

/// Static loads of the FRATF1 chain (FRATF1.md §4 steps 1-2), lb.
struct Fratf1Loads {
  std::array<double, 2> hitch{}, tyre{}, tandem{};  // per trailer: H, one tyre (T + M4·g)/2, T
  std::array<double, 2> centre_plate{};             // F4, F10
};
Fratf1Loads fratf1_static_loads(const ModelCore& c);

}  // namespace frate::detail

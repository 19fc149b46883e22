#pragma once
// What both vehicles are made of: two trucks (the one truck model), a carbody on their
// centre plates and its sprung ladings (4 slots in a deck, N in a vehicle file). Built by
// each vehicle's builder, read-only afterwards. Program-specific parts (FRATX1's torsion
// mode, FRATF1's flatcar modes and trailers) live in the vehicle's own folder.

#include <array>
#include <vector>

#include "elements/force_elements.hpp"
#include "elements/truck.hpp"

namespace frate {

/// One sprung lading mass (Section 7.1): Z, X, φ on KLAD/CLAD at its c.g., referenced to
/// the body that carries it (FRATX1: the carbody; FRATF1: its trailer).
struct LadingCore {
  double m = 0.0;        // MLAD, lb.s²/in
  double hl = 0.0;       // HL, in above the carrying body's c.g.
  double dlad = 0.0;     // DLAD, in forward (toward truck B)
  double rlad = 0.0;     // RLAD, in lateral
  elements::LinearSpringDamper z, x, phi;  // KLAD/CLAD (3i+1, 3i+2, 3i+3)
  double c_phi = 0.0, c_z = 0.0, c_x = 0.0;  // FRATX1 torsion mode at the lading: COEF(2+i), COEF(8+i), COEF(14+i)
  double inv_m = 0.0, inv_inertia = 0.0;     // 1/MLAD, 1/INLAD
};

/// The parameters both vehicles share.
struct ModelCore {
  std::array<elements::TruckParams, 2> truck;  // B (springs 1-6), A (7-12)
  double half_l = 0.0;     // L/2, in
  double h_half = 0.0;     // H/2: carbody (flatcar) c.g. to its bottom and top, in
  double cp_lever = 0.0;   // H/2 + HTRK/2: carbody c.g. to the spring-5 point, in
  double m3 = 0.0;         // M(3), lb.s²/in
  // reciprocals for the equations of motion: trucks (mass, roll inertia), carbody
  std::array<double, 2> inv_truck_mass{}, inv_truck_inertia{};
  double inv_m3 = 0.0;                          // 1/M(3)
  double inv_i3 = 0.0, inv_i4 = 0.0, inv_i5 = 0.0;  // 1/INERT(3..5): roll, pitch, yaw
  std::vector<LadingCore> lading;  // the lading slots (Vehic::lading_slots), sized at build
  int n_lading = 0;                // the ladings in use, 1..n_lading (<= lading.size())
  double bx = 0.0, by = 0.0, bz = 0.0;  // BX, BY, BZ: a lading corner from its c.g., in
  double g = 386.0;                     // in/s²
};

/// Slots of a vehicle's memory block (run.hpp Memory) the two trucks' friction snubbers
/// keep, first in the block (vehicles/common/truck_chain.hpp truck_memory).
inline constexpr int truck_memory_slots = 6;

}  // namespace frate

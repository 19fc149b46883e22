#pragma once
// Jointed-track excitation: the RECSIN inputs (Section 6.3) that simulate
// bolted rail with cusped joints at a constant train speed.
//
// A rail joint passes a wheel once per rail length Lr, and the rectified sine
// |sin(TH + PH)| repeats every half period, so
//   FQ = V / (2 Lr)                                  (V in ft/s, Lr in ft)
// and one rail length is 180 deg of phase. Hence
//   PHAS(1) = 0                      B truck, left rail
//   PHAS(3) = stagger                B truck, right rail (90 staggered, 0 square)
//   PHAS(4) = 180 L / Lr             A truck, left rail  (L = truck spacing)
//   PHAS(6) = 180 L / Lr + stagger   A truck, right rail
// each reduced to [0, 360). The manual's FRATX1 example (16 mph, L = 486 in,
// 39 ft rail) gives FQ = 0.301 Hz, PHAS(4) = 186.9, PHAS(6) = 276.9.
// docs/sweep.md derives it.

#include <array>
#include <string_view>

#include "frate/input.hpp"

namespace frate {

enum class Joints {
  staggered,  // right-rail joints half a rail length from the left-rail joints
  square,     // joints opposite each other
};

/// "staggered" / "square".
std::string_view joints_name(Joints j);

/// Parses "staggered" or "square" (any case). Throws InputError otherwise.
Joints parse_joints(std::string_view s);

/// The track and the speed.
struct JointedTrack {
  double speed_mph = 0.0;        // V, mph
  double rail_length_ft = 39.0;  // Lr, ft
  Joints joints = Joints::staggered;
};

/// What the track gives the EXCIT group.
struct RecsinInputs {
  double fq_Hz = 0.0;               // FQ, Hz
  std::array<double, 6> phas_deg{};  // PHAS(1..6), deg; PHAS(2), PHAS(5) (lateral) are 0
};

/// mph to ft/s: 5280/3600 = 22/15.
constexpr double mph_to_ft_per_s(double mph) { return mph * 22.0 / 15.0; }

/// The RECSIN inputs for a track and a truck spacing `truck_spacing_in` (VEHIC L, in).
/// Throws InputError when the speed or the rail length is not positive or the
/// spacing is negative.
RecsinInputs jointed_track_excitation(const JointedTrack& track, double truck_spacing_in);

/// Sets SINEIN = .F., RECSIN = .T., FQ, FQDOT = 0, BETA = 0 and PHAS(1), PHAS(3),
/// PHAS(4), PHAS(6) from the track and the deck's L. AMP, DIN and the rest are
/// the deck's. Throws InputError as jointed_track_excitation().
void apply_jointed_track(Input& input, const JointedTrack& track);

}  // namespace frate

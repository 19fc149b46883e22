#include "frate/track.hpp"

#include <cctype>
#include <cmath>
#include <string>

#include <fmt/format.h>

#include "frate/errors.hpp"

namespace frate {

namespace {

// an angle in degrees reduced to [0, 360)
double wrap_deg(double a) {
  double r = std::fmod(a, 360.0);
  if (r < 0.0) r += 360.0;
  if (r >= 360.0) r -= 360.0;  // fmod of a value just below a multiple can round up
  return r;
}

InputError track_error(const std::string& variable, const std::string& problem) {
  SourceLocation where;
  where.group = "track";
  where.variable = variable;
  return InputError(where, problem);
}

}  // namespace

std::string_view joints_name(Joints j) { return j == Joints::staggered ? "staggered" : "square"; }

Joints parse_joints(std::string_view s) {
  std::string low(s);
  for (char& c : low) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (low == "staggered") return Joints::staggered;
  if (low == "square") return Joints::square;
  throw track_error("joints", fmt::format("\"{}\" is neither \"staggered\" nor \"square\"", s));
}

RecsinInputs jointed_track_excitation(const JointedTrack& track, double truck_spacing_in) {
  if (!(track.speed_mph > 0.0) || !std::isfinite(track.speed_mph))
    throw track_error("speed_mph", fmt::format("the speed must be positive, not {}", track.speed_mph));
  if (!(track.rail_length_ft > 0.0) || !std::isfinite(track.rail_length_ft))
    throw track_error("rail_length_ft",
                      fmt::format("the rail length must be positive, not {}", track.rail_length_ft));
  if (!(truck_spacing_in >= 0.0) || !std::isfinite(truck_spacing_in))
    throw track_error("L", fmt::format("the truck spacing must not be negative, not {}", truck_spacing_in));

  // one rail length per half period of the rectified sine
  const double v_ft_per_s = mph_to_ft_per_s(track.speed_mph);
  const double stagger_deg = track.joints == Joints::staggered ? 90.0 : 0.0;
  // the A truck meets the joints L later: one rail length is 180 deg
  const double truck_deg = 180.0 * (truck_spacing_in / 12.0) / track.rail_length_ft;

  RecsinInputs r;
  r.fq_Hz = v_ft_per_s / (2.0 * track.rail_length_ft);
  if (!std::isfinite(r.fq_Hz) || !std::isfinite(truck_deg))
    throw track_error(std::isfinite(r.fq_Hz) ? "rail_length_ft" : "speed_mph",
                      fmt::format("{} mph on {} ft rail gives FQ = {} Hz, not a finite frequency", track.speed_mph,
                                  track.rail_length_ft, r.fq_Hz));
  r.phas_deg[0] = 0.0;
  r.phas_deg[2] = wrap_deg(stagger_deg);
  r.phas_deg[3] = wrap_deg(truck_deg);
  r.phas_deg[5] = wrap_deg(truck_deg + stagger_deg);
  return r;
}

void apply_jointed_track(Input& input, const JointedTrack& track) {
  const RecsinInputs r = jointed_track_excitation(track, input.vehic.l);
  input.excit.sinein = false;
  input.excit.recsin = true;
  input.excit.fq = r.fq_Hz;
  input.excit.fqdot = 0.0;
  input.excit.beta = 0.0;
  for (int i : {0, 2, 3, 5}) input.excit.phas[static_cast<std::size_t>(i)] = r.phas_deg[static_cast<std::size_t>(i)];
}

}  // namespace frate

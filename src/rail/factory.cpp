// The rail input a deck asks for (EXCIT, Section 6): a track geometry file (TRACK, a frate
// extension) or the 1981 sources, alone or summed with HUNT.
// Adding a source: a RailInput class (sources.hpp or a file of its own) and a branch here.

#include <cmath>

#include "frate/errors.hpp"
#include "frate/track_curves.hpp"
#include "frate/track_geometry.hpp"
#include "rail/factory.hpp"
#include "rail/sources.hpp"

namespace frate::rail {

namespace {
constexpr double pi = 3.14159265358979323846;
}  // namespace

Phase phase_of(const Excit& e) {
  Phase p;
  p.fq = e.fq;
  p.fqdot = e.fqdot;
  p.beta_b = e.beta / 60.0;
  p.th_end = 2.0 * pi * e.ndecay;
  p.s1 = e.s1;
  p.s2 = e.s2;
  p.s3 = e.s3;
  return p;
}

TrainSpeed implied_speed(const Excit& e) {
  constexpr double mph = 22.0 / 15.0;        // ft/s per mph
  constexpr double rail_length_ft = 39.0;   // the jointed rail RECSIN stands for
  if (!e.track.empty() && e.tspeed > 0.0) return {e.tspeed * mph, e.taccel * mph};  // V = TSPEED + TACCEL·t
  if (e.recsin && !e.sinein && e.fq > 0.0 && e.fqdot == 0.0) return {2.0 * rail_length_ft * e.fq, 0.0};
  if (e.tspeed > 0.0) return {e.tspeed * mph, 0.0};  // --speed-mph given
  return {};
}

std::shared_ptr<const RailInput> make_rail_input(const Input& in, double g, double deg_per_rad) {
  const Excit& e = in.excit;
  std::vector<std::shared_ptr<const RailInput>> parts;
  if (!e.track.empty()) {  // a track geometry file (docs/track.md) replaces the 1981 rail inputs
    // (a designed alignment has no irregularities: its cross-level is the model factory's CantRailInput)
    if (!is_alignment_track(in)) parts.push_back(make_track_rail_input(in));
  } else if (e.sinein || e.recsin) {  // SINEIN takes precedence
    PeriodicInput::Params p;
    p.wave = e.sinein ? PeriodicInput::Wave::sine : PeriodicInput::Wave::rectified_sine;
    p.phase = phase_of(e);
    for (int i = 0; i < 6; ++i) {
      p.amp[i] = e.amp[i];
      p.ph_rad[i] = e.phas[i] / deg_per_rad;
    }
    using A = PeriodicInput::Amplitude;
    p.fin_kind = e.din != 0.0 ? A::displacement : e.vin != 0.0 ? A::velocity : e.gin != 0.0 ? A::acceleration : A::none;
    p.din = e.din;
    p.vin = e.vin;
    p.gin_accel = g * e.gin;
    parts.push_back(std::make_shared<PeriodicInput>(p));
  } else if (e.pulse) {
    if (!(e.speed > 0.0) || !(e.pl > 0.0)) throw ModelError("PULSE needs SPEED > 0 and PL > 0");
    PulseInput::Params p;
    for (int i = 0; i < 6; ++i) p.amp[i] = e.amp[i];
    p.din = e.din;
    p.duration = e.pl / e.speed;
    p.omega = 2.0 * pi * e.speed / e.pl;
    const double delay = (in.vehic.l / 12.0) / e.speed;  // L in inches, SPEED in ft/s
    p.t0_b = e.bfront ? 0.0 : delay;
    p.t0_a = e.bfront ? delay : 0.0;
    parts.push_back(std::make_shared<PulseInput>(p));
  }
  if (e.hunt) {
    HuntInput::Params p;
    p.phase = phase_of(e);
    p.fcrb = e.fcrb;
    p.fcra = e.fcra;
    p.phasb = e.phasb / deg_per_rad;
    p.phasa = e.phasa / deg_per_rad;
    parts.push_back(std::make_shared<HuntInput>(p));
  }
  if (parts.empty()) return std::make_shared<NoInput>();
  if (parts.size() == 1) return parts.front();
  return std::make_shared<SumOfInputs>(std::move(parts));
}

}  // namespace frate::rail

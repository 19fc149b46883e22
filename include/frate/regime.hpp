#pragma once
// Standard test regimes (issue 13): a perturbation built on the jointed-track RECSIN
// inputs (track.hpp), run across speeds, each run judged by a criteria set, and a
// report of the worst margin per criterion against speed. docs/criteria.md.
//
//   twist-roll    staggered 39-ft joints, vertical inputs (AMP 1,0,1,1,0,1)
//   pitch-bounce  square 39-ft joints, vertical inputs
//   yaw-sway      a lateral cusp at each joint (AMP 0,1,0,0,1,0), the A truck L later
//   spiral        tangent, entry spiral, curve, exit spiral, tangent (docs/curving.md §5):
//                 each speed runs the car through the designed alignment
//   curving       the same route, its speeds those of a range of cant deficiency on the curve
//
// The depth is the rectified sine's peak-to-peak, DIN (Section 6.3: ZI = AMP·DIN·(|sin| - 0.5)).
// RECSIN and not a track geometry file: for one periodic joint shape RECSIN is the exact
// closed form, and a sampled file only approximates it (its interpolant rounds the joints'
// cusps, which the criteria's accelerations see); docs/criteria.md, "Regimes".

#include <atomic>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "frate/alignment.hpp"
#include "frate/compat.hpp"
#include "frate/criteria.hpp"
#include "frate/input.hpp"

namespace frate {

enum class Regime { twist_roll, pitch_bounce, yaw_sway, spiral, curving };

std::string_view regime_name(Regime r);  // "twist-roll" ...
/// Throws InputError for an unknown name.
Regime parse_regime(std::string_view name);

struct RegimeSpec {
  Regime regime = Regime::twist_roll;
  std::vector<double> speeds_mph;  // frate's default 10:40:0.5
  double depth_in = 0.75;          // DIN, in; frate's default
  double rail_length_ft = 39.0;
  Fidelity fidelity = Fidelity::documented;
  // spiral and curving (frate's defaults, docs/curving.md §5)
  double spiral_ft = 300.0;     // each spiral's length
  double radius_ft = 1146.28;   // the curve's radius (5 deg)
  double cant_in = 4.0;         // its superelevation, the outer rail above the inner
  int hand = 1;                 // +1 right-hand, -1 left-hand
  double curve_ft = 500.0;      // the body of the curve
  double tangent_ft = 100.0;    // the tangents before and after
  std::vector<double> deficiencies_in;  // curving: the cant deficiencies the speeds stand for
};

/// The route of a spiral or curving regime (spec's tangents, spirals and curve).
Alignment regime_alignment(const RegimeSpec& spec);
/// The speeds of a curving regime: the curve's speed at each cant deficiency, mph.
std::vector<double> curving_regime_speeds(const RegimeSpec& spec);

/// The deck of one speed: SINEIN off, RECSIN on, FQ and PHAS from the track, AMP and DIN
/// from the regime. Spiral and curving: no rail input of the deck's, TSPEED the speed and
/// STOPTM the time the car takes from the first tangent to the last (its rear truck 10 ft
/// into the first tangent at t = 0, onto the last at the end); the route is put on the model
/// by run_regime. Validated; throws InputError, also when the joints' frequency FQ is
/// not below the step's Nyquist frequency 1/(2·DELTAT) (the step would alias the input).
Input regime_input(const Input& base, const RegimeSpec& spec, double speed_mph);

struct RegimeCase {
  double speed_mph = 0.0;
  bool ok = false;
  std::string message;                         // why not ok
  std::vector<double> margin_fraction;         // per criterion; NaN when not evaluated
  std::vector<double> worst;                   // per criterion, in its unit
  std::vector<char> pass;                      // per criterion
};

/// One criterion across the speeds of a regime.
struct RegimeVerdict {
  int evaluated = 0;                           // speeds that evaluated it
  int failing_speeds = 0;
  std::string failing;                         // the failing speeds as ranges, "14-19.5, 22"
  double worst_margin = std::numeric_limits<double>::quiet_NaN();  // fraction of |limit|
  double at_mph = std::numeric_limits<double>::quiet_NaN();
};

struct RegimeResult {
  RegimeSpec spec;
  std::string deck;
  criteria::CriteriaSet set;
  std::vector<std::string> units;              // per criterion (from the first evaluated case)
  std::vector<RegimeCase> cases;               // in speed order
  bool interrupted = false;                    // `cancel` stopped it: the speeds not run are not ok
  /// The lowest speed at which any criterion fails; NaN when none fails.
  double critical_speed_mph() const;
  /// Criterion k across the speeds.
  RegimeVerdict verdict(std::size_t k) const;
};

/// The verdict in sight: "2 of 3 criteria FAIL: a, b (set S; verdicts in WHERE)", then one
/// line per failing criterion (its failing speeds and worst margin); "3 of 3 criteria PASS
/// at every speed (...)" when none fails.
std::string regime_verdict_lines(const RegimeResult& r, const std::string& where);

/// Runs every speed on `jobs` threads (0: hardware concurrency). When `cancel` is set
/// and becomes true, no further speed starts (those running finish).
RegimeResult run_regime(const Input& base, const std::string& deck_name, const RegimeSpec& spec,
                        const criteria::CriteriaSet& set, int jobs, const std::atomic<bool>* cancel = nullptr);

/// Writes DIR/report.md, DIR/regime.csv, DIR/regime.json (what report.md says, for
/// write_html_report()) and, with PLplot and `plots`, DIR/margin_<id>.png/svg (margin as a
/// fraction of the limit against speed, with the limit at 0). Files are whole or absent.
/// Returns the report's path. Throws IoError.
std::string write_regime_report(const RegimeResult& r, const std::string& dir, bool plots = true);

}  // namespace frate

// The regimes' perturbations (docs/criteria.md, "Regimes"): what each one puts on the
// rails, read back from the built model's rail input. Twist and roll: staggered joints
// (the rails' dips half a rail apart, crosslevel up to the depth); pitch and bounce: square
// joints (both rails alike, no crosslevel); yaw and sway: an alignment perturbation (the
// lateral inputs only, the A truck meeting the B truck's input L/V later).

#include <algorithm>
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "frate/compat.hpp"
#include "frate/input.hpp"
#include "frate/model.hpp"
#include "frate/regime.hpp"
#include "frate/track.hpp"

using namespace frate;

namespace {

struct Extent {
  double vertical = 0.0, crosslevel = 0.0, lateral = 0.0;  // largest |ZI|, |ZI1 - ZI3|, |ZI2|
  double lag_error = 0.0;  // largest |ZI5(t) - ZI2(t + L/V)| (the A truck L behind)
  double square_error = 0.0;  // largest |ZI1 - ZI3| + |ZI4 - ZI6|
};

Extent extent(Regime regime, double speed_mph) {
  const Input base = read_input(std::string(FRATE_SOURCE_DIR) + "/examples/fradx1.nml");
  RegimeSpec spec;
  spec.regime = regime;
  spec.depth_in = 0.75;
  const Input in = regime_input(base, spec, speed_mph);
  EXPECT_TRUE(in.excit.recsin);
  EXPECT_TRUE(in.excit.track.empty());
  const Model m = build_model(in, compat_profile(Fidelity::documented, in.program));
  const double lag_s = (in.vehic.l / 12.0) / mph_to_ft_per_s(speed_mph);
  Extent e;
  for (int k = 0; k <= 2000; ++k) {
    const double t = 0.001 * k;
    RailSample s, later;
    m.rail->evaluate(t, s);
    m.rail->evaluate(t + lag_s, later);
    for (int i : {0, 2, 3, 5}) e.vertical = std::max(e.vertical, std::fabs(s.zi[static_cast<std::size_t>(i)]));
    e.crosslevel = std::max(e.crosslevel, std::fabs(s.zi[0] - s.zi[2]));
    e.lateral = std::max({e.lateral, std::fabs(s.zi[1]), std::fabs(s.zi[4])});
    e.lag_error = std::max(e.lag_error, std::fabs(s.zi[4] - later.zi[1]));
    e.square_error = std::max(e.square_error, std::fabs(s.zi[0] - s.zi[2]) + std::fabs(s.zi[3] - s.zi[5]));
  }
  return e;
}

}  // namespace

TEST(CriteriaRegimeInput, TwistRollIsStaggeredVerticalJoints) {
  const Extent e = extent(Regime::twist_roll, 18.5);
  EXPECT_NEAR(e.vertical, 0.75 / 2.0, 1e-3);     // DIN·(|sin| - 1/2): ±DIN/2
  EXPECT_NEAR(e.crosslevel, 0.75, 0.01);  // the rails half a rail apart: DIN·(|sin| - |cos|), up to DIN
  EXPECT_GT(e.square_error, 0.3);
  EXPECT_EQ(e.lateral, 0.0);
}

TEST(CriteriaRegimeInput, PitchBounceIsSquareVerticalJoints) {
  const Extent e = extent(Regime::pitch_bounce, 18.5);
  EXPECT_NEAR(e.vertical, 0.75 / 2.0, 1e-3);
  EXPECT_LT(e.square_error, 1e-12);  // both rails alike on each truck: no crosslevel
  EXPECT_EQ(e.lateral, 0.0);
}

TEST(CriteriaRegimeInput, YawSwayIsAnAlignmentPerturbation) {
  const Extent e = extent(Regime::yaw_sway, 18.5);
  EXPECT_EQ(e.vertical, 0.0);
  EXPECT_NEAR(e.lateral, 0.75 / 2.0, 1e-3);
  EXPECT_LT(e.lag_error, 1e-9);  // the A truck meets the same alignment L/V later
}

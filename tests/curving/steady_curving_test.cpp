// Steady curving (frate/steady_curving.hpp, docs/curving.md): the trucks carry the car's
// unbalanced load, the balance speed loads both rails alike, the signs, the 213.57 check,
// and the frate curve command.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "frate/alignment.hpp"
#include "frate/errors.hpp"
#include "frate/input.hpp"
#include "frate/model.hpp"
#include "frate/run.hpp"
#include "frate/steady_curving.hpp"
#include "frate/vehicle_registry.hpp"
#include "model/fixtures.hpp"
#include "support/command.hpp"

namespace frate {
namespace {

namespace fs = std::filesystem;

Model documented(const Input& in) { return build_model(in, compat_profile(Fidelity::documented, in.program)); }
Model boxcar() { return documented(testing::fratx1_example()); }
Model hopper() { return documented(read_input(FRATE_SOURCE_DIR "/examples/vehicles/covered-hopper-100t.toml")); }
Model trailers() { return documented(read_input(FRATE_SOURCE_DIR "/examples/fradf1.nml")); }  // FRATF1, two trailers

constexpr double mph = curving::ft_per_s_per_mph;

// M·((V²/R)cos θ − g sin θ) and M·(g cos θ + (V²/R) sin θ), the model's g, in lb
void expect_loads_balance(const Model& m, const SteadyCurve& c) {
  const SteadyCurveResult r = steady_curving(m, c);
  const double v = 12.0 * c.speed_mph * mph, radius = 12.0 * c.radius_ft;
  const double th = curving::cant_angle_rad(c.cant_in);
  const double lat = r.mass * (v * v / radius * std::cos(th) - m.g * std::sin(th));
  const double vert = r.mass * (m.g * std::cos(th) + v * v / radius * std::sin(th));
  EXPECT_NEAR(r.lateral_sum_lb, lat, 0.005 * std::abs(lat)) << c.speed_mph << " mph";
  EXPECT_NEAR(r.vertical_sum_lb, vert, 0.005 * vert) << c.speed_mph << " mph";
  EXPECT_GT(std::abs(lat), 100.0);  // a load to carry, not zero against zero
}

TEST(SteadyCurving, TrucksCarryTheUnbalancedLoadOfTheWholeCar) {
  for (const Model& m : {boxcar(), hopper(), trailers()}) {
    expect_loads_balance(m, {1146.0, 1, 4.0, 50.0});   // above balance (5 deg curve, 4 in)
    expect_loads_balance(m, {1146.0, -1, 4.0, 50.0});  // left-hand
    expect_loads_balance(m, {1146.0, 1, 4.0, 15.0});   // below balance: the load is inward
  }
}

TEST(SteadyCurving, TheMassIsTheWholeCar) {
  // trucks, carbody and the four ladings of the manual's boxcar: M(1) + M(2) + M(3) + ΣMLAD
  const Input in = testing::fratx1_example();
  const SteadyCurveResult r = steady_curving(documented(in), {1146.0, 1, 4.0, 40.0});
  double expect = in.vehic.m[0] + in.vehic.m[1] + in.vehic.m[2];
  for (double ml : in.vehic.mlad) expect += ml;
  EXPECT_DOUBLE_EQ(r.mass, expect);
}

TEST(SteadyCurving, AtTheBalanceSpeedBothRailsCarryTheSameLoad) {
  for (const Model& m : {boxcar(), hopper()}) {
    const double radius_ft = 1146.0, cant = 4.0;
    const double th = curving::cant_angle_rad(cant);
    // a_u = 0 exactly: V² = g R tan θ with the model's g
    const double v_in = std::sqrt(m.g * 12.0 * radius_ft * std::tan(th));
    const SteadyCurveResult r = steady_curving(m, {radius_ft, 1, cant, v_in / 12.0 / mph});
    for (const TruckCurving& t : r.truck) {
      EXPECT_NEAR(t.wheel_left_lb, t.wheel_right_lb, 0.005 * t.wheel_right_lb);
      EXPECT_NEAR(t.lateral_lb, 0.0, 1e-6 * t.wheel_right_lb);
    }
    EXPECT_NEAR(r.unbalanced_g, 0.0, 1e-12);
  }
}

TEST(SteadyCurving, AboveBalanceTheOuterWheelsAreLoadedBelowItTheInner) {
  const Model m = boxcar();
  const SteadyCurveResult fast = steady_curving(m, {1146.0, 1, 4.0, 55.0});
  const SteadyCurveResult slow = steady_curving(m, {1146.0, 1, 4.0, 10.0});
  const SteadyCurveResult fast_left = steady_curving(m, {1146.0, -1, 4.0, 55.0});
  for (int b = 0; b < 2; ++b) {
    // right-hand curve: the left rail is the outer one
    EXPECT_GT(fast.truck[b].wheel_left_lb, 1.05 * fast.truck[b].wheel_right_lb);
    EXPECT_GT(slow.truck[b].wheel_right_lb, 1.05 * slow.truck[b].wheel_left_lb);
    EXPECT_GT(fast_left.truck[b].wheel_right_lb, 1.05 * fast_left.truck[b].wheel_left_lb);
    // the rails push the truck toward the centre above balance (+x: the right rail)
    EXPECT_GT(fast.truck[b].lateral_lb, 0.0);
    EXPECT_LT(slow.truck[b].lateral_lb, 0.0);
    EXPECT_LT(fast_left.truck[b].lateral_lb, 0.0);
  }
  EXPECT_GT(fast.cant_deficiency_in, 0.0);
  EXPECT_LT(slow.cant_deficiency_in, 0.0);
  // the carbody leans out: its right side up in a right-hand curve, and more so than the track frame's load
  EXPECT_GT(fast.carbody_roll_rad, 0.0);
  EXPECT_LT(fast_left.carbody_roll_rad, 0.0);
  EXPECT_GT(fast.carbody_lateral_g, fast.unbalanced_g);
}

TEST(SteadyCurving, StraightTrackIsTheStaticSolution) {
  // at zero speed on an uncanted curve nothing changes: the static wheel loads
  const Model m = boxcar();
  const SteadyCurveResult r = steady_curving(m, {1146.0, 1, 0.0, 0.0});
  for (const TruckCurving& t : r.truck) {
    EXPECT_DOUBLE_EQ(t.wheel_left_lb, t.static_left_lb);
    EXPECT_DOUBLE_EQ(t.wheel_right_lb, t.static_right_lb);
  }
}

TEST(SteadyCurving, UnloadingLimitSitsAtSixtyPercent) {
  const Model m = boxcar();
  const double radius_ft = curving::radius_from_degree_ft(4.0), cant = 3.0;
  const UnloadingLimit u = unloading_limit(m, radius_ft, 1, cant);
  ASSERT_FALSE(u.above_search);
  ASSERT_FALSE(u.below_zero);
  EXPECT_GT(u.cant_deficiency_in, 1.0);
  EXPECT_GE(u.at_limit.min_wheel_fraction(), 0.6);
  EXPECT_NEAR(u.at_limit.min_wheel_fraction(), 0.6, 0.002);
  // a little more deficiency unloads a wheel below 60 %
  const double v_more = curving::curve_speed_ft_per_s(radius_ft, cant, u.cant_deficiency_in + 0.01) / mph;
  EXPECT_LT(steady_curving(m, {radius_ft, 1, cant, v_more}).min_wheel_fraction(), 0.6);
  // the speeds: the physics' and 213.57(b)'s (its 0.0007 is G = 60 in against frate's 59.5, and
  // R = R1/D) within 1 %
  EXPECT_NEAR(u.speed_mph, u.cfr_vmax_mph, 0.01 * u.cfr_vmax_mph);
  EXPECT_NEAR(u.cfr_vmax_mph, curving::cfr_213_57_vmax_mph(cant, u.cant_deficiency_in, 4.0), 1e-9);
}

TEST(SteadyCurving, OutOfRangeCurvesNameTheirOption) {
  const Model m = boxcar();
  auto message = [&](const SteadyCurve& c) {
    try {
      (void)steady_curving(m, c);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message({0.0, 1, 4.0, 40.0}).find("--radius-ft"), std::string::npos);
  EXPECT_NE(message({1000.0, 1, 60.0, 40.0}).find("--cant-in"), std::string::npos);
  EXPECT_NE(message({1000.0, 1, 4.0, -1.0}).find("--speed-mph"), std::string::npos);
}

// ---- the command ------------------------------------------------------------------------

const std::string deck = FRATE_SOURCE_DIR "/examples/fradx1.nml";

TEST(CurveCommand, PrintsTheReportAndTheCheck) {
  const testing::Outcome o = testing::frate("curve " + deck + " --degree 4 --cant-in 3 --speed-mph 50");
  EXPECT_EQ(o.status, 0) << o.output;
  EXPECT_NE(o.output.find("213.57 check"), std::string::npos) << o.output;
  EXPECT_NE(o.output.find("largest cant deficiency E_u = "), std::string::npos) << o.output;
}

TEST(CurveCommand, WritesItsFilesAndRefusesAUsedFolderWithoutForce) {
  const fs::path dir = fs::temp_directory_path() / "frate_curve_cli_test";
  fs::remove_all(dir);
  const std::string args = "curve " + deck + " --radius-ft 1146 --cant-in 4 --speeds 30:60:10 --out " + dir.string();
  testing::Outcome o = testing::frate(args);
  ASSERT_EQ(o.status, 0) << o.output;
  const std::string csv = testing::slurp(dir / "curve.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 5) << csv;  // header + 4 speeds
  EXPECT_NE(testing::slurp(dir / "curve.txt").find("213.57 check"), std::string::npos);
  o = testing::frate(args);
  EXPECT_EQ(o.status, 2) << o.output;
  o = testing::frate(args + " --force");
  EXPECT_EQ(o.status, 0) << o.output;
  fs::remove_all(dir);
}

TEST(CurveCommand, BadOptionsExitWithTwoAndSayWhy) {
  struct Case {
    std::string args, says;
  };
  const Case cases[] = {
      {"--cant-in 4 --speed-mph 40", "give the curve: --radius-ft R or --degree D"},
      {"--radius-ft 1000 --cant-in 4", "give a speed: --speed-mph V or --speeds A:B:S"},
      {"--radius-ft 1000 --degree 4 --cant-in 4 --speed-mph 40", "excludes"},
      {"--radius-ft 1000 --cant-in 70 --speed-mph 40", "--cant-in: the cant 70 in is out of range"},
      {"--degree 200 --cant-in 4 --speed-mph 40", "200 degrees is not a degree of curve"},
      {"--radius-ft 1000 --cant-in 4 --speed-mph -5", "-5 mph is not a train speed"},
      {"--radius-ft 1000 --cant-in 4 --speeds 10:5:1", "--speeds"},
      {"--radius-ft 1000 --cant-in 4 --speed-mph 40 --hand up", "--hand"},
  };
  for (const Case& c : cases) {
    const testing::Outcome o = testing::frate("curve " + deck + " " + c.args);
    EXPECT_EQ(o.status, 2) << c.args << "\n" << o.output;
    EXPECT_NE(o.output.find(c.says), std::string::npos) << c.args << "\n" << o.output;
  }
}

}  // namespace
}  // namespace frate

// Runs on curves (frate/track_curves.hpp, docs/curving.md §4): a spiral at crawling speed is
// the static solution of its twisted track, the unloading grows with the twist rate, and a
// geometry file with curves runs end to end.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <span>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "frate/alignment.hpp"
#include "frate/errors.hpp"
#include "frate/input.hpp"
#include "frate/model.hpp"
#include "frate/run.hpp"
#include "frate/simulator.hpp"
#include "frate/steady_curving.hpp"
#include "frate/track_curves.hpp"
#include "frate/track_geometry.hpp"
#include "frate/vehicle_registry.hpp"
#include "model/fixtures.hpp"
#include "rail/sources.hpp"
#include "support/command.hpp"

namespace frate {
namespace {

namespace fs = std::filesystem;
using Kind = AlignmentElement::Kind;

constexpr double mph = curving::ft_per_s_per_mph;
constexpr double tangent_ft = 200.0, cg_start_ft = 60.0;  // trucks at 40 and 80 ft: on the tangent

// the manual's boxcar without its friction snubbers (a frictionless car has one static state)
Input frictionless() {
  Input in = testing::fratx1_example();
  in.vehic.ffsb = in.vehic.ffsa = 0.0;
  return in;
}

// tangent, spiral, a 5 deg right-hand curve of 1500 ft with 4 in of cant, spiral, tangent
std::shared_ptr<const CurvePath> spiralled(double spiral_ft) {
  std::vector<AlignmentElement> e(5);
  e[0] = {Kind::tangent, tangent_ft};
  e[1] = {Kind::spiral, spiral_ft};
  e[2] = {Kind::curve, 1500.0, curving::radius_from_degree_ft(5.0), AlignmentElement::Hand::right, 4.0};
  e[3] = {Kind::spiral, spiral_ft};
  e[4] = {Kind::tangent, tangent_ft};
  return std::make_shared<AlignmentPath>(Alignment(e, "test"));
}

Model on_spiral(double spiral_ft, double speed_mph, const Input& in = frictionless()) {
  Model m = build_model(in, compat_profile(Fidelity::documented, in.program), std::make_shared<rail::NoInput>());
  m.speed_ft_per_s = speed_mph * mph;
  put_on_curves(m, spiralled(spiral_ft), cg_start_ft, true);
  return m;
}

// the time at which the car's c.g. is at s_ft
double time_at(const Model& m, double s_ft) { return (s_ft - cg_start_ft) / m.speed_ft_per_s; }

constexpr int wheels[4] = {0, 2, 6, 8};  // F1, F3, F7, F9

TEST(TrackCurves, ASpiralAtCrawlingSpeedIsTheStaticSolutionOfItsTwistedTrack) {
  const Model m = on_spiral(200.0, 1.0);
  const double t = time_at(m, tangent_ft + 100.0);  // the c.g. at mid-spiral
  const long steps = std::lround(t / m.deltat);
  Simulator sim(m);
  for (long i = 0; i < steps; ++i) ASSERT_TRUE(sim.step());
  const FrameView run = sim.frame();
  State s = static_equilibrium_at(m, sim.time());
  const StaticFrame st = static_frame(m, s, true);
  const StaticFrame level = static_frame(m, static_equilibrium(m));
  double unloading = 0.0;
  for (int k : wheels) {
    const double f0 = level.force[static_cast<std::size_t>(k)];
    EXPECT_NEAR(run.force[static_cast<std::size_t>(k)], st.force[static_cast<std::size_t>(k)], 0.005 * f0) << "F" << k + 1;
    unloading = std::max(unloading, 1.0 - st.force[static_cast<std::size_t>(k)] / f0);
  }
  EXPECT_GT(unloading, 0.02);  // the twist unloads a wheel: a real test
  // the rails: the B truck (ahead) is 20.25 ft further up the ramp than the c.g., the A truck as far behind
  const double de = 0.5 * 20.25 * 4.0 / 200.0;  // ΔE/2, in
  EXPECT_NEAR(st.rail.zi[0], de, 1e-3);
  EXPECT_NEAR(st.rail.zi[2], -de, 1e-3);
  EXPECT_NEAR(st.rail.zi[3], -de, 1e-3);
}

TEST(TrackCurves, WheelUnloadingGrowsWithTheTwistRate) {
  // at mid-spiral the cant is 2 in whatever the spiral's length (the same cant excess at
  // crawling speed); the twist between the trucks doubles as the spiral halves
  std::vector<double> unloading;
  for (double spiral_ft : {400.0, 200.0, 100.0}) {
    const Model m = on_spiral(spiral_ft, 1.0);
    const StaticFrame level = static_frame(m, static_equilibrium(m));
    State s = static_equilibrium_at(m, time_at(m, tangent_ft + 0.5 * spiral_ft));
    const StaticFrame st = static_frame(m, s, true);
    double u = 0.0;
    for (int k : wheels)
      u = std::max(u, 1.0 - st.force[static_cast<std::size_t>(k)] / level.force[static_cast<std::size_t>(k)]);
    unloading.push_back(u);
  }
  EXPECT_GT(unloading[1], unloading[0] + 0.02);
  EXPECT_GT(unloading[2], unloading[1] + 0.02);
  // the twist's share is linear in the twist rate: each halving adds twice the step before
  EXPECT_NEAR(unloading[2] - unloading[1], 2.0 * (unloading[1] - unloading[0]), 0.1 * (unloading[2] - unloading[1]));
}

TEST(TrackCurves, InTheBodyOfTheCurveTheRunSettlesOnTheSteadyState) {
  // through the spiral at 30 mph, then 1300 ft (30 s) into the curve, where the sway the spiral
  // started (about 0.5 Hz, decaying over some 20 s) has died out: the time-domain run's wheel
  // and lateral forces are frate curve's steady state (the manual's boxcar, its friction
  // snubbers included)
  const Input in = testing::fratx1_example();
  const Model m = on_spiral(200.0, 30.0, in);
  const long steps = std::lround(time_at(m, tangent_ft + 200.0 + 1300.0) / m.deltat);
  Simulator sim(m);
  for (long i = 0; i < steps; ++i) ASSERT_TRUE(sim.step());
  const SteadyCurveResult st = steady_curving(build_model(in, compat_profile(Fidelity::documented, in.program)),
                                              {curving::radius_from_degree_ft(5.0), 1, 4.0, 30.0});
  const FrameView fr = sim.frame();
  const std::span<const double> f = fr.force;
  for (int b = 0; b < 2; ++b) {
    const TruckCurving& t = st.truck[b];
    EXPECT_NEAR(f[static_cast<std::size_t>(6 * b)], t.wheel_left_lb, 0.005 * t.static_left_lb) << b;
    EXPECT_NEAR(f[static_cast<std::size_t>(6 * b + 2)], t.wheel_right_lb, 0.005 * t.static_right_lb) << b;
    EXPECT_NEAR(f[static_cast<std::size_t>(6 * b + 1)], t.lateral_lb, 0.02 * std::abs(t.lateral_lb)) << b;
  }
}

TEST(TrackCurves, OnTheCurveTheFrameHasTheCurvesCant) {
  // in the body of the curve both trucks are at the c.g.'s cant: no cross-level input
  const Model m = on_spiral(200.0, 30.0);
  RailSample r;
  m.rail->evaluate(time_at(m, tangent_ft + 200.0 + 300.0), r);
  for (double z : r.zi) EXPECT_NEAR(z, 0.0, 1e-12);
  const CurvingPoint p = m.curving->at(time_at(m, 500.0), 0.0);
  EXPECT_NEAR(p.cant_angle_rad, curving::cant_angle_rad(4.0), 1e-12);
  EXPECT_NEAR(p.curvature_per_in, 1.0 / (12.0 * curving::radius_from_degree_ft(5.0)), 1e-15);
}

// ---- a geometry file with curves, end to end ------------------------------------------

// 1200 ft at 1 ft: tangent to 300 ft, a 200 ft spiral to a 4 deg right-hand curve with 3 in,
// the curve to 1200 ft; small surface waves on top
std::string curved_file() {
  std::string s = "# a curve\ndistance_ft,surface_in,crosslevel_in,alignment_in,gauge_in,curvature_deg,superelevation_in\n";
  for (int i = 0; i <= 1200; ++i) {
    const double ramp = std::clamp((i - 300.0) / 200.0, 0.0, 1.0);
    s += fmt::format("{},{:.4f},0,0,0,{:.4f},{:.4f}\n", i, 0.05 * std::sin(i / 10.0), 4.0 * ramp, 3.0 * ramp);
  }
  return s;
}

TEST(TrackCurves, AGeometryFileWithCurvesRunsEndToEndAndTheListingEchoesIt) {
  const fs::path dir = fs::temp_directory_path() / "frate_track_curves_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path file = dir / "curved.csv";
  std::ofstream(file) << curved_file();
  const testing::Outcome o = testing::frate("run " FRATE_SOURCE_DIR "/examples/fradx1.nml --track " + file.string() +
                                            " --speed-mph 30 --out " + (dir / "out").string());
  ASSERT_EQ(o.status, 0) << o.output;
  const std::string listing = testing::slurp(dir / "out" / "listing.txt");
  EXPECT_NE(listing.find("CURVE 1: 301.0 TO 1200.0 FT, RIGHT-HAND"), std::string::npos) << listing.substr(0, 4000);
  EXPECT_NE(listing.find("(4.000 DEG), SUPERELEVATION 3.000 IN"), std::string::npos);

  // the model the run used: on the curves, its c.g. L/2 behind the leading truck
  Input in = read_input(FRATE_SOURCE_DIR "/examples/fradx1.nml");
  in.excit.track = file.string();
  in.excit.tspeed = 30.0;
  const Model m = build_model(in, compat_profile(Fidelity::documented, in.program));
  ASSERT_TRUE(m.curving);
  EXPECT_NEAR(m.curving->distance_ft(0.0, 0.0), 0.5 * in.vehic.l / 12.0, 1e-9);
  fs::remove_all(dir);
}

TEST(TrackCurves, ADesignedAlignmentIsATrackFile) {
  const fs::path dir = fs::temp_directory_path() / "frate_track_alignment_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "route.toml") << "[[alignment]]\ntype = \"tangent\"\nlength_ft = 200\n"
                                       "[[alignment]]\ntype = \"spiral\"\nlength_ft = 150\n"
                                       "[[alignment]]\ntype = \"curve\"\nlength_ft = 1000\ndegree = 4\n"
                                       "hand = \"left\"\ncant_in = 3\n";
  const testing::Outcome o = testing::frate("run " FRATE_SOURCE_DIR "/examples/fradx1.nml --no-plots --track " +
                                            (dir / "route.toml").string() + " --speed-mph 30 --out " +
                                            (dir / "out").string());
  ASSERT_EQ(o.status, 0) << o.output;
  const std::string listing = testing::slurp(dir / "out" / "listing.txt");
  EXPECT_NE(listing.find("  SPIRAL: 200.0 TO 350.0 FT\n  CURVE 1: 350.0 TO 1350.0 FT, LEFT-HAND, R = 1433 FT (4.000 DEG)"),
            std::string::npos)
      << listing.substr(0, 6000);
  fs::remove_all(dir);
}

TEST(TrackCurves, AFileWithoutCurvesIsNotOnCurves) {
  Input in = read_input(FRATE_SOURCE_DIR "/examples/fradx1.nml");
  const fs::path file = fs::temp_directory_path() / "frate_track_curves_straight.csv";
  std::string s = "distance_ft,surface_in,crosslevel_in,alignment_in,gauge_in\n";
  for (int i = 0; i <= 1200; ++i) s += fmt::format("{},0,0,0,0\n", i);
  std::ofstream(file) << s;
  in.excit.track = file.string();
  in.excit.tspeed = 30.0;
  EXPECT_FALSE(build_model(in, compat_profile(Fidelity::documented, in.program)).curving);
  fs::remove(file);
}

TEST(TrackCurves, CurveColumnsAreCheckedLikeTheOthers) {
  auto message = [](const std::string& text) {
    try {
      (void)parse_track_geometry(text, "t.csv");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string rows = "0,0,0,0,0,1\n1,0,0,0,0,1\n2,0,0,0,0,1\n3,0,0,0,0,1\n";
  EXPECT_NE(message("distance_ft,surface_in,crosslevel_in,alignment_in,gauge_in,curvature_rad\n" + rows)
                .find("curvature is in deg"),
            std::string::npos);
  EXPECT_NE(message("distance_ft,surface_in,crosslevel_in,alignment_in,gauge_in,curvature\n" + rows)
                .find("write curvature_deg"),
            std::string::npos);
  EXPECT_NE(message("distance_ft,surface_in,crosslevel_in,alignment_in,gauge_in,curvature_deg\n0,0,0,0,0,190\n" + rows)
                .find("not a degree of curve"),
            std::string::npos);
  const TrackGeometry g =
      parse_track_geometry("distance_ft,surface_in,crosslevel_in,alignment_in,gauge_in,superelevation_mm\n" +
                               std::string("0,0,0,0,0,25.4\n1,0,0,0,0,25.4\n2,0,0,0,0,25.4\n3,0,0,0,0,25.4\n"),
                           "t.csv");
  ASSERT_EQ(g.superelevation_in.size(), 4u);
  EXPECT_DOUBLE_EQ(g.superelevation_in[0], 1.0);
  EXPECT_EQ(g.curvature_deg.size(), 4u);  // zero when absent beside a superelevation column
}

}  // namespace
}  // namespace frate

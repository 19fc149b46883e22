// Physics of the documented model: static equilibrium, energy conservation without
// dampers, dissipation with them, wheel lift, blow-up.

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "frate/rk4.hpp"
#include "frate/listing.hpp"
#include "frate/run.hpp"
#include "frate/run_options.hpp"
#include "model/fixtures.hpp"
#include "frate/simulator.hpp"
#include "frate/vehicle_registry.hpp"
#include "support/vehicles.hpp"

namespace frate {
namespace {

const CompatProfile documented = compat_profile(Fidelity::documented, vehicle_kind_id("FRATX1"));

double car_weight(const Input& in, double g) {
  double w = in.vehic.m[2] * g;
  for (double m : in.vehic.mlad) w += m * g;
  return w;
}

TEST(EngineStatics, NewtonResidualBelowOneBillionthOfTheCarWeight) {
  const Input in = testing::fratx1_example();
  const Model m = build_model(in, documented);
  const State s = static_equilibrium(m);
  EXPECT_LT(static_residual(m, s), 1e-9 * car_weight(in, m.g));
  // and the closed form is not an equilibrium of the documented model (lading in η0)
  Model mc = build_model(in, compat_profile(Fidelity::compat1981, vehicle_kind_id("FRATX1")));
  const State c = static_equilibrium(mc);
  EXPECT_GT(static_residual(m, c), 1e-6 * car_weight(in, m.g));
}

TEST(EngineStatics, AsymmetricLadingPitchesTheCar) {
  Input in = testing::fratx1_example();
  in.vehic.mlad = {19.43, 19.43, 0.0, 0.0};  // only the two B-end ladings
  const Model m = build_model(in, documented);
  const State s = static_equilibrium(m);
  EXPECT_LT(static_residual(m, s), 1e-9 * car_weight(in, m.g));
  EXPECT_LT(s.y[Model::disp(m.dof.theta)], 0.0);  // B end (y > 0) goes down
  EXPECT_LT(s.y[Model::disp(m.dof.z_b)], s.y[Model::disp(m.dof.z_a)]);
}

/// The example with every damper off and the snubbers inactive, no excitation.
Input conservative_deck() {
  Input in = testing::fratx1_example();
  in.excit.recsin = false;
  std::fill(in.vehic.c.begin(), in.vehic.c.end(), 0.0);
  in.vehic.ccp6 = in.vehic.ccp12 = 0.0;
  in.vehic.clsb = in.vehic.clsa = 0.0;
  in.vehic.klsb = in.vehic.klsa = 0.0;
  in.vehic.chsb = in.vehic.chsa = 0.0;
  in.vehic.clad.assign(in.vehic.clad.size(), 0.0);
  in.modal.zeta[0] = 0.0;
  return in;
}

/// Largest |E(t) - E(0)| over a run from a kicked static state.
double energy_drift(const Input& in, double h, double t_end, double* e_kick = nullptr) {
  Input deck = in;
  deck.contrl.deltat = h;
  const Model m = build_model(deck, documented);
  State s = static_equilibrium(m);
  const double e_static = energy(m, s).total();
  s.y[Model::vel(m.dof.z_c)] = 0.5;
  s.y[Model::vel(m.dof.phi_c)] = 0.004;
  s.y[Model::vel(m.dof.x_c)] = 0.3;
  s.y[Model::vel(m.dof.eta)] = 0.1;
  s.y[Model::vel(m.lading_x(0))] = 0.2;
  const double e0 = energy(m, s).total();
  if (e_kick) *e_kick = e0 - e_static;
  Simulator sim(m, s);
  double drift = 0.0;
  const long n = std::lround(t_end / h);
  for (long i = 0; i < n; ++i) {
    sim.step();
    drift = std::max(drift, std::abs(energy(m, sim.state(), sim.time()).total() - e0));
  }
  return drift;
}

TEST(EngineEnergy, ConservedWithoutDampersToRk4Accuracy) {
  const Input in = conservative_deck();
  double kick = 0.0;
  const double d1 = energy_drift(in, 0.002, 1.0, &kick);
  const double d2 = energy_drift(in, 0.001, 1.0);
  EXPECT_GT(kick, 1.0);
  EXPECT_LT(d1, 1e-3 * kick);
  EXPECT_LT(d2, d1 / 8.0);  // the drift is RK4 truncation: it falls with the step
}

TEST(EngineEnergy, DampersOnlyDissipate) {
  Input in = testing::fratx1_example();
  in.excit.recsin = false;
  in.contrl.deltat = 0.001;
  const Model m = build_model(in, documented);
  State s = static_equilibrium(m);
  s.y[Model::vel(m.dof.z_c)] = 2.0;  // enough to slip the friction snubbers
  s.y[Model::vel(m.dof.phi_c)] = 0.01;
  s.y[Model::vel(m.dof.x_b)] = 1.0;
  Simulator sim(m, s);
  double e_prev = energy(m, s).total();
  const double e_start = e_prev;
  double worst_rise = 0.0;
  for (long i = 0; i < 1000; ++i) {
    sim.step();
    const double e = energy(m, sim.state(), sim.time()).total();
    worst_rise = std::max(worst_rise, e - e_prev);
    e_prev = e;
  }
  EXPECT_LT(worst_rise, 1e-6 * (e_start - e_prev));
  EXPECT_LT(e_prev, e_start);
}

TEST(EngineSeparation, LargeRollInputLiftsAWheelAndIsListed) {
  Input in = testing::fratx1_example();
  in.excit.recsin = false;
  in.excit.sinein = true;
  in.excit.fq = 1.2;  // near the car's roll resonance
  in.excit.din = 1.5;
  in.excit.phas = {0.0, 0.0, 180.0, 0.0, 0.0, 180.0};
  in.contrl.stoptm = 6.0;
  in.contrl.debug = false;
  const Model m = build_model(in, documented);
  const Results r = run(m, run_options(in));
  ASSERT_FALSE(r.failure.has_value());
  ASSERT_FALSE(r.separations.empty());
  // the first spring to separate (centre plate lifts in roll are listed too, as their own kind)
  const auto sep = std::find_if(r.separations.begin(), r.separations.end(),
                                [](const Separation& s) { return s.kind == Separation::Kind::spring; });
  ASSERT_NE(sep, r.separations.end());
  const int first = sep->spring;
  EXPECT_TRUE(first == 1 || first == 3 || first == 7 || first == 9 || first == 4 || first == 10);
  const std::string listing = run_listing(m, r);
  EXPECT_NE(listing.find("SEPARATIONS"), std::string::npos);
  EXPECT_LE(r.separations.size(), 100u);
}

TEST(EngineSeparation, TheExampleHasNone) {
  Input in = testing::fratx1_example();
  in.contrl.stoptm = 2.0;
  const Results r = run(in, documented, run_options(in));
  EXPECT_TRUE(r.separations.empty());
}

TEST(EngineBlowup, UnstableStepStopsWithTimeAndDofAndKeepsTheHistory) {
  Input in = testing::fratx1_example();
  in.contrl.deltat = 0.05;  // far beyond RK4's stability limit for the wheel modes
  in.contrl.stoptm = 20.0;
  RunOptions o = run_options(in);
  o.print_every_steps = 1;
  o.store_from_s = 0.0;
  const Results r = run(in, documented, o);
  ASSERT_TRUE(r.failure.has_value());
  EXPECT_GT(r.failure->t, 0.0);
  EXPECT_LT(r.failure->t, 20.0);
  EXPECT_FALSE(r.failure->dof.empty());
  EXPECT_FALSE(r.history.empty());
  EXPECT_LT(r.history.back().t, r.failure->t);
  for (double v : r.history.back().y) EXPECT_TRUE(std::isfinite(v));
}

TEST(EngineRun, StoresThePrintScheduleAndTheDebugWindow) {
  Input in = testing::fratx1_example();
  in.contrl.stoptm = 1.0;
  in.contrl.startm = 0.5;
  const Results r = run(in, documented, run_options(in));
  EXPECT_EQ(r.steps, 200);
  // every NPRINT = IPRINT·IFQ = 2·10 steps from 0.5 to 1.0 s: 6 frames; DEBUG 0..0.01: 3 frames
  ASSERT_EQ(r.history.size(), 6u);
  EXPECT_NEAR(r.history.front().t, 0.5, 1e-12);
  EXPECT_NEAR(r.history.back().t, 1.0, 1e-12);
  EXPECT_NEAR(r.history[1].t - r.history[0].t, 0.1, 1e-12);
  // the blocks are contiguous and row-major: frame i's state is row i
  EXPECT_EQ(r.history.state().size(), 6u * static_cast<std::size_t>(r.history.n_state()));
  EXPECT_EQ(r.history[2].y.data(), r.history.state().data() + 2 * r.history.n_state());
  EXPECT_EQ(r.state_names[1], "X1");
  EXPECT_EQ(r.state_names[0], "X1'");
  EXPECT_EQ(r.input_names[6], "ZI'(1)");
  ASSERT_EQ(r.debug.size(), 3u);
  EXPECT_EQ(r.debug[0].t, 0.0);
}

}  // namespace
}  // namespace frate

namespace frate {
namespace {

TEST(EngineRocking, SideBearingContactAndCentrePlateLiftStayBounded) {
  // a hard rock-and-roll input: roll resonance, 1.5 in crosslevel, hydraulic snubbers on
  Input in = testing::fratx1_example();
  in.excit.recsin = false;
  in.excit.sinein = true;
  in.excit.fq = 1.2;
  in.excit.din = 1.5;
  in.excit.phas = {0.0, 0.0, 180.0, 0.0, 0.0, 180.0};
  in.vehic.chsb = in.vehic.chsa = 50.0;
  in.contrl.stoptm = 6.0;
  in.contrl.debug = false;
  for (Fidelity fid : {Fidelity::documented, Fidelity::compat1981}) {
    const Model m = build_model(in, compat_profile(fid, vehicle_kind_id("FRATX1")));
    RunOptions o = run_options(in);
    o.store_from_s = 0.0;
    o.print_every_steps = 1;
    const Results r = run(m, o);
    ASSERT_FALSE(r.failure.has_value());
    const double mcpl = test::core(m).truck[0].roll.mcpl;
    bool contact = false, lifted = false;
    for (const FrameView f : r.history) {
      const double d6 = f.y[Model::disp(m.dof.phi_b)] - f.y[Model::disp(m.dof.phi_c)] -
                        test::fratx1(m).mode().coef[0] * f.y[Model::disp(m.dof.eta)];
      contact |= std::abs(d6) > in.vehic.gapb;
      lifted |= std::abs(f.force[5]) >= mcpl * (1 - 1e-12);
      EXPECT_LE(std::abs(f.force[5]), mcpl * (1 + 1e-12));
      EXPECT_GE(f.force[3], 0.0);  // the centre plate never pulls
      for (int k : {0, 2, 6, 8}) EXPECT_GE(f.force[k], 0.0);  // nor do the wheels
    }
    EXPECT_TRUE(contact) << fidelity_name(fid);
    EXPECT_TRUE(lifted) << fidelity_name(fid);
    // the lift is listed as its own kind, at the first frame where F6 reaches MCPL
    double first_lift = -1.0;
    for (const FrameView f : r.history)
      if (first_lift < 0.0 && std::abs(f.force[5]) >= mcpl) first_lift = f.t;
    const auto lift = std::find_if(r.separations.begin(), r.separations.end(), [](const Separation& s) {
      return s.kind == Separation::Kind::centre_plate_lift && s.spring == 6;
    });
    ASSERT_NE(lift, r.separations.end()) << fidelity_name(fid);
    EXPECT_DOUBLE_EQ(lift->t, first_lift) << fidelity_name(fid);
  }
}

}  // namespace
}  // namespace frate

namespace frate {
namespace {

/// FRATF1 example, documented mode, no excitation, kicked from its static state; returns
/// (largest |E - E0|, E0 - E_static, E_end - E0) over t_end.
std::array<double, 3> fratf1_energy_run(bool dampers, double h, double t_end) {
  Input in = read_input(FRATE_SOURCE_DIR "/examples/fradf1.nml");
  in.excit.recsin = false;
  in.contrl.deltat = h;
  if (!dampers) {
    std::fill(in.vehic.c.begin(), in.vehic.c.end(), 0.0);
    in.vehic.ccp6 = in.vehic.ccp12 = in.vehic.clsb = in.vehic.clsa = 0.0;
    in.vehic.klsb = in.vehic.klsa = 0.0;
    in.vehic.xzcmom = in.vehic.xrcmom = 0.0;
    in.vehic.clad.assign(in.vehic.clad.size(), 0.0);
    in.modal.zeta.fill(0.0);
  }
  const Model m = build_model(in, compat_profile(Fidelity::documented, vehicle_kind_id("FRATF1")));
  State s = static_equilibrium(m);
  const double e_static = energy(m, s).total();
  s.y[Model::vel(m.dof.z_c)] = 0.5;
  s.y[Model::vel(m.dof.phi_body[0])] = 0.01;
  s.y[Model::vel(m.dof.pitch_body[1])] = 0.005;
  s.y[Model::vel(m.dof.x_tandem[0])] = 0.3;
  s.y[Model::vel(m.dof.eta + 1)] = 0.2;
  const double e0 = energy(m, s).total();
  Simulator sim(m, s);
  double drift = 0.0, rise = 0.0, prev = e0;
  const long n = std::lround(t_end / h);
  for (long i = 0; i < n; ++i) {
    sim.step();
    const double e = energy(m, sim.state(), sim.time()).total();
    drift = std::max(drift, std::abs(e - e0));
    rise = std::max(rise, e - prev);
    prev = e;
  }
  return {dampers ? rise : drift, e0 - e_static, prev - e0};
}

TEST(EngineEnergy, Fratf1ConservedWithoutDampers) {
  const auto a = fratf1_energy_run(false, 0.002, 1.0);
  const auto b = fratf1_energy_run(false, 0.001, 1.0);
  EXPECT_GT(a[1], 1.0);
  EXPECT_LT(a[0], 1e-3 * a[1]);
  EXPECT_LT(b[0], a[0] / 8.0);
}

TEST(EngineEnergy, Fratf1DampersOnlyDissipate) {
  const auto r = fratf1_energy_run(true, 0.001, 1.0);
  EXPECT_LT(r[2], -0.5 * r[1]);   // most of the kick is gone after 1 s
  EXPECT_LT(r[0], 1e-6 * r[1]);   // and the energy never rose on the way
}

}  // namespace
}  // namespace frate

namespace frate {
namespace {

// Section 3.3.6 "spring forces reset to zero": a spring already separated at the start
// (the empty flatcar's left B wheel, unloaded by the RECSIN step of DIN/2 at t = 0) is
// listed at the first step
TEST(EngineSeparation, ASpringSeparatedAtTheStartIsListedAtTheFirstStep) {
  Input in = read_input(FRATE_SOURCE_DIR "/examples/fradf1_nmas3.nml");
  in.contrl.stoptm = 0.02;
  const Model m = build_model(in, compat_profile(Fidelity::documented, vehicle_kind_id("FRATF1")));
  const Results r = run(m, run_options(in));
  ASSERT_FALSE(r.debug.empty());
  EXPECT_EQ(r.debug[0].force[0], 0.0);  // F1 at t = 0
  ASSERT_FALSE(r.separations.empty());
  EXPECT_EQ(r.separations[0].spring, 1);
  EXPECT_DOUBLE_EQ(r.separations[0].t, m.deltat);
  EXPECT_EQ(r.separations[0].kind, Separation::Kind::spring);
}

}  // namespace
}  // namespace frate

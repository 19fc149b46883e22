// The two-axle truck of the WHEELSET kind (issue 20, docs/hunting.md §1.1): with very stiff
// primary springs its linear critical speed is the rigid truck's, computed here from the
// 4-DOF rigid-truck equations independently of the model; on a held frame each wheelset is
// Wickens's (closed form), its critical speed rising with the primary yaw stiffness; on the
// example's soft secondary the critical speed rises with it up to an optimum; without creep
// and dampers the energy is conserved; the example is read with its values and hunts; the
// [truck] table's errors.

#include <gtest/gtest.h>

#include <Eigen/Dense>

#include <cmath>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "frate/compat.hpp"
#include "frate/hunting.hpp"
#include "frate/input.hpp"
#include "frate/model.hpp"
#include "frate/run.hpp"
#include "frate/simulator.hpp"
#include "frate/vehicle_registry.hpp"
#include "frate/wheelset.hpp"
#include "support/errors.hpp"
#include "support/wheelset.hpp"

namespace frate {
namespace {

const std::string truck_path = FRATE_SOURCE_DIR "/examples/vehicles/two-axle-truck.toml";

CompatProfile documented() { return compat_profile(Fidelity::documented, vehicle_kind_id("WHEELSET")); }

using frate::testing::with;

HuntingOptions grid() {
  HuntingOptions o;
  o.from_mph = 10.0;
  o.to_mph = 600.0;
  o.step_mph = 5.0;
  return o;
}

// The rigid truck (wheelsets locked to the frame: y_i = y + x_i·ψ, ψ_i = ψ, x_i = ±a), from
// the same linear creep (no spin) and cone: per wheelset Fy_i = -2·f22·(ẏ_i/V - ψ),
// Mψ_i = -2·f11·l0·(l0·ψ̇/V + λ·y_i/r0). Summed over the two wheelsets, with
// M = mf + 2m, J = If + 2I + 2m·a²:
//   M·ÿ + (4f22/V + csy)·ẏ + ksy·y - 4f22·ψ = 0
//   J·ψ̈ + ((4f11·l0² + 4f22·a²)/V + csψ)·ψ̇ + ksψ·ψ + (4f11·λ·l0/r0)·y = 0
// Its critical speed: the largest real part of the eigenvalues crosses zero (bisection, in/s).
double rigid_truck_critical_mph(const WheelsetDescription& d) {
  const WheelsetDescription::Truck& t = *d.truck;
  const double m = d.mass(), a = t.semi_wheelbase_in, l0 = d.l0_in;
  const double M = t.frame_mass(d.gravity_in_s2) + 2.0 * m;
  const double J = t.frame_yaw_inertia + 2.0 * d.yaw_inertia + 2.0 * m * a * a;
  const auto growth = [&](double v) {
    Eigen::Matrix4d A = Eigen::Matrix4d::Zero();  // x = (ẏ, y, ψ̇, ψ)
    A(0, 0) = -(4.0 * d.f22 / v + t.c_sy) / M;
    A(0, 1) = -t.k_sy / M;
    A(0, 3) = 4.0 * d.f22 / M;
    A(1, 0) = 1.0;
    A(2, 2) = -((4.0 * d.f11 * l0 * l0 + 4.0 * d.f22 * a * a) / v + t.c_spsi) / J;
    A(2, 1) = -4.0 * d.f11 * d.conicity * l0 / d.r0_in / J;
    A(2, 3) = -t.k_spsi / J;
    A(3, 2) = 1.0;
    return Eigen::EigenSolver<Eigen::Matrix4d>(A).eigenvalues().real().maxCoeff();
  };
  double lo = 1.0, hi = 1.0;
  while (growth(hi) < 0.0) {
    lo = hi;
    hi *= 1.5;
    if (hi > 1e6) ADD_FAILURE() << "the rigid truck has no critical speed below 1e6 in/s";
  }
  while (hi - lo > 1e-12 * hi) (growth(0.5 * (lo + hi)) < 0.0 ? lo : hi) = 0.5 * (lo + hi);
  return 0.5 * (lo + hi) / 17.6;
}

TEST(WheelsetTruck, TheExampleIsReadWithItsValuesAndHunts) {
  const Input in = read_input(truck_path);
  EXPECT_EQ(program_name(in.program), "WHEELSET");
  const WheelsetDescription* d = wheelset_description(in);
  ASSERT_NE(d, nullptr);
  ASSERT_TRUE(d->truck.has_value());
  EXPECT_EQ(d->truck->semi_wheelbase_in, 35.0);
  EXPECT_EQ(d->truck->half_spacing_in, 40.0);
  EXPECT_EQ(d->truck->k_ppsi(), 2.0 * 2.0e5 * 40.0 * 40.0);
  const Model m = build_model(in, documented());
  EXPECT_EQ(m.n_dof, 6);
  EXPECT_EQ(m.n_force, 20);
  EXPECT_EQ(m.force_names[7], "F_LAT_PRIM1");
  EXPECT_EQ(m.force_names[19], "M_YAW_SEC");
  const LinearHunting h = linear_hunting(in, documented(), grid());
  ASSERT_TRUE(h.critical.has_value());
  // 104.7487 mph from a NumPy eigenvalue script of §1.1's 12x12 state matrix written apart
  // from this code while it was developed (docs/hunting.md §6)
  EXPECT_NEAR(h.critical->speed_mph, 104.7487, 2e-4);
  EXPECT_GT(h.speeds.front().damping_ratio, 0.0);
  // the single-wheelset file keeps its meaning: no truck
  EXPECT_FALSE(wheelset_description(read_input(FRATE_SOURCE_DIR "/examples/vehicles/wickens-wheelset.toml"))
                   ->truck.has_value());
}

TEST(WheelsetTruck, WithStiffPrimariesTheCriticalSpeedIsTheRigidTrucks) {
  const Input in = with(read_input(truck_path), [](WheelsetDescription& d) {
    d.truck->k_py = 1e10;                                                           // lb/in
    d.truck->k_px = 1e13 / (2.0 * d.truck->half_spacing_in * d.truck->half_spacing_in);  // kψp = 1e13
  });
  const double rigid = rigid_truck_critical_mph(*wheelset_description(in));
  const LinearHunting h = linear_hunting(in, documented(), grid());
  ASSERT_TRUE(h.critical.has_value());
  EXPECT_NEAR(h.critical->speed_mph, rigid, 1e-3 * rigid);
  // and the example's flexible primaries do not give the rigid truck's value
  const LinearHunting flexible = linear_hunting(read_input(truck_path), documented(), grid());
  ASSERT_TRUE(flexible.critical.has_value());
  EXPECT_GT(std::abs(flexible.critical->speed_mph - rigid), 0.05 * rigid);
}

// Wickens's single wheelset on springs ky, kψ (docs/hunting.md §4): its critical speed from
// Routh–Hurwitz in closed form, mph
double wickens_critical_mph(const WheelsetDescription& d, double ky, double kpsi) {
  const double m = d.mass(), I = d.yaw_inertia, l0 = d.l0_in;
  const double p = 2.0 * d.f22, q = 2.0 * d.f11 * l0 * l0, c = 2.0 * d.f11 * d.conicity * l0 / d.r0_in;
  const double A = m * q + I * p, B = m * kpsi + I * ky, C = p * kpsi + q * ky, D = ky * kpsi + 2.0 * d.f22 * c;
  const double u2 = ((m * I * C * C + A * A * D) / (A * C) - B) / (p * q);
  return 1.0 / std::sqrt(u2) / 17.6;
}

TEST(WheelsetTruck, OnAStiffSecondaryEachWheelsetIsWickenssOnThePrimary) {
  // the frame held (ksy, ksψ very large, damped): each wheelset is the single wheelset of §1
  // on ky = kpy, kψ = kψp = 2·kpx·b², and Wickens's closed form gives its critical speed,
  // which rises with kψ: 95.38, 104.68 (the wheelset), 121.25, 149.91 mph for
  // kψp = 1.5e6, 3e6, 6e6, 1.2e7 lb·in/rad on kpy = 6000 lb/in
  const Input base = read_input(truck_path);
  double prev = 0.0;
  for (double kpsi : {1.5e6, 3e6, 6e6, 1.2e7}) {
    const Input in = with(base, [&](WheelsetDescription& d) {
      d.truck->k_py = 6000.0;
      d.truck->k_px = kpsi / (2.0 * d.truck->half_spacing_in * d.truck->half_spacing_in);
      d.truck->k_sy = 1e12;
      d.truck->c_sy = 1e6;
      d.truck->k_spsi = 1e15;
      d.truck->c_spsi = 1e9;
    });
    const WheelsetDescription& d = *wheelset_description(in);
    const double wickens = wickens_critical_mph(d, d.truck->k_py, d.truck->k_ppsi());
    const LinearHunting h = linear_hunting(in, documented(), grid());
    ASSERT_TRUE(h.critical.has_value()) << kpsi;
    EXPECT_NEAR(h.critical->speed_mph, wickens, 1e-3 * wickens) << kpsi;
    EXPECT_GT(wickens, 1.04 * prev);
    prev = wickens;
  }
  EXPECT_NEAR(prev, 149.91, 0.01);
}

TEST(WheelsetTruck, AStifferPrimaryYawRaisesTheCriticalSpeedOfTheSoftlyHeldTruck) {
  // on the example's soft secondary the critical speed rises with the primary yaw
  // restraint from a yaw-soft primary (the wheelsets' own yaw instability, as for the single
  // wheelset whose critical speed rises with kψ) to an optimum near kpx = 2.5e4 lb/in, and falls
  // beyond it towards the stiff-primary limit (96.5 mph at 1e8, the rigid truck's 76.3 with a
  // stiff lateral primary too): 54.9, 65.2, 87.9, 113.1, 130.3 mph, then 111.7 at 1e5
  const Input base = read_input(truck_path);
  const auto critical = [&](double kpx) {
    const LinearHunting h =
        linear_hunting(with(base, [&](WheelsetDescription& d) { d.truck->k_px = kpx; }), documented(), grid());
    EXPECT_TRUE(h.critical.has_value()) << kpx;
    return h.critical ? h.critical->speed_mph : 0.0;
  };
  double prev = 0.0;
  for (double kpx : {1e3, 2e3, 5e3, 1e4, 2e4}) {
    const double v = critical(kpx);
    EXPECT_GT(v, 1.02 * prev) << kpx;
    prev = v;
  }
  EXPECT_LT(critical(1e5), 0.9 * prev);  // past the optimum
}

TEST(WheelsetTruck, WithoutCreepAndDampersTheEnergyIsConserved) {
  Input in = with(read_input(truck_path), [](WheelsetDescription& d) {
    d.f11 = d.f22 = 0.0;
    d.truck->c_py = d.truck->c_px = d.truck->c_sy = d.truck->c_spsi = 0.0;
    d.gravitational_stiffness = true;  // a potential of each wheelset's own
  });
  in.contrl.deltat = 1e-4;
  in.contrl.stoptm = 1.0;
  const Model m = build_model(in, documented());
  State s0;
  s0.y.assign(static_cast<std::size_t>(m.n_state()), 0.0);
  s0.y[1] = 0.2;    // y1, in
  s0.y[3] = 0.002;  // ψ1, rad
  s0.y[5] = -0.1;   // y2
  s0.y[9] = 0.05;   // yf
  s0.y[11] = 0.001; // ψf
  const Energy e0 = energy(m, s0);
  EXPECT_GT(e0.gravity, 0.0);
  Simulator sim(m, s0);
  struct Nothing final : StepObserver {
    void on_frame(long, const FrameView&) override {}
  } nothing;
  ASSERT_TRUE(sim.advance_to(m.n_steps, nothing));
  const State& s = sim.state();
  EXPECT_NE(s.y[9], s0.y[9]);  // it moved
  EXPECT_LT(std::abs(energy(m, s).total() - e0.total()) / e0.total(), 1e-7);
}

TEST(WheelsetTruck, BadTruckTablesAreNamedAtFileLineAndKey) {
  const auto error = [](const std::string& text) {
    return testing::error_of([&] { (void)parse_input(text, "t.toml", vehicle_kind_id("WHEELSET")); });
  };
  const std::string head =
      "[wheelset]\nweight = 2700\nyaw_inertia = 7000\nrolling_radius = 18\nhalf_contact_spacing = 29.5\n"
      "[contact]\nconicity = 0.1\n[creep]\nf11 = 1.2e6\nf22 = 1.1e6\n";
  const std::string truck =
      "[truck]\nframe_weight = 5000\nframe_yaw_inertia = 2e4\nsemi_wheelbase = 35\n"
      "primary_lateral_stiffness = 1e5\nprimary_longitudinal_stiffness = 2e5\nprimary_half_spacing = 40\n";
  EXPECT_EQ(error(head + truck), "no error");
  EXPECT_EQ(error(head + truck + "secondary_yaw_stifness = 1\n"),
            "t.toml:18:1: group truck, variable secondary_yaw_stifness: unknown key secondary_yaw_stifness; did you "
            "mean secondary_yaw_stiffness?");
  EXPECT_NE(error(head + "[truck]\nframe_weight = 5000\n").find("missing: [truck] needs frame_yaw_inertia"),
            std::string::npos);
  const std::string both = error(head + "[suspension]\nyaw_stiffness = 1\n" + truck);
  EXPECT_EQ(both.rfind("t.toml:11:", 0), 0u) << both;
  EXPECT_NE(both.find("with a [truck] the wheelsets are held by its primary springs: give no [suspension]"),
            std::string::npos)
      << both;
}

}  // namespace
}  // namespace frate

// The truck's kinematics and generalized forces agree with its energy (virtual work):
// gen_q = -dV/dq for every truck DOF, and the forces on the carbody are the negative
// gradient with respect to the attachment motions.

#include <cmath>

#include <gtest/gtest.h>

#include "elements/truck.hpp"

namespace frate::elements {
namespace {

TruckParams example_truck(double lever) {
  TruckParams p;
  p.mass = 22.28;
  p.roll_inertia = 22000.0;
  p.half_wheel_span = 29.0;
  p.haxl_half = 8.25;
  p.htrk_half = 4.5;
  p.f5_roll_lever = lever;
  p.wheel_left = {91000.0, 0.0};
  p.lateral = {10000.0, 95000.0, 0.5, 0.0};
  p.wheel_right = {91000.0, 0.0};
  p.vertical.k = 48000.0;
  p.lateral_suspension = {13800.0, 0.0};
  p.roll = {2.0e7, 0.0, 0.01, 7.5e7, 0.0, {}, {}, 1e9};
  return p;
}

TruckKinematics example_state() {
  TruckKinematics k{};
  k.x = 0.01;
  k.z = -0.44;
  k.phi = 0.002;
  k.zi_left = -0.02;
  k.zi_lat = 0.03;
  k.zi_right = 0.01;
  k.z_cp = -1.95;
  k.x_cp = 0.05;
  k.phi_cp = -0.001;
  return k;
}

TEST(ElementTruck, PrintedForcesFollowTheKinematics) {
  const TruckParams p = example_truck(4.5);
  const TruckKinematics k = example_state();
  const TruckForces f = truck_forces(p, k, {});
  EXPECT_NEAR(f.f[0], 91000.0 * (-0.02 - (-0.44 - 29.0 * 0.002)), 1e-6);
  EXPECT_NEAR(f.f[2], 91000.0 * (0.01 - (-0.44 + 29.0 * 0.002)), 1e-6);
  const double xi = 0.03 - 8.25 * (0.01 + 0.02) / 58.0;
  EXPECT_NEAR(f.f[1], 10000.0 * (xi - (0.01 + 8.25 * 0.002)), 1e-6);
  EXPECT_NEAR(f.f[3], 48000.0 * (-0.44 + 1.95), 1e-6);
  EXPECT_NEAR(f.f[4], 13800.0 * ((0.01 - 4.5 * 0.002) - 0.05), 1e-6);
  EXPECT_NEAR(f.f[5], 2.0e7 * 0.003, 1e-6);
}

TEST(ElementTruck, GeneralizedForcesAreTheEnergyGradient) {
  const TruckParams p = example_truck(4.5);  // the documented lever HTRK/2
  const TruckKinematics k0 = example_state();
  const TruckForces f = truck_forces(p, k0, {});
  auto v = [&](double TruckKinematics::*q, double dq) {
    TruckKinematics k = k0;
    k.*q += dq;
    return truck_energy(p, k, {});
  };
  auto grad = [&](double TruckKinematics::*q) {
    const double h = 1e-7;
    return (v(q, h) - v(q, -h)) / (2.0 * h);
  };
  EXPECT_NEAR(f.gen_x, -grad(&TruckKinematics::x), 1e-3);
  EXPECT_NEAR(f.gen_z, -grad(&TruckKinematics::z), 1e-2);
  EXPECT_NEAR(f.gen_phi, -grad(&TruckKinematics::phi), 1.0);
  // the reactions on the carbody: F4 up, F5 lateral, F6 roll moment
  EXPECT_NEAR(f.f[3], -grad(&TruckKinematics::z_cp), 1e-2);
  EXPECT_NEAR(f.f[4], -grad(&TruckKinematics::x_cp), 1e-3);
  EXPECT_NEAR(f.f[5], -grad(&TruckKinematics::phi_cp), 1.0);
}

TEST(ElementTruck, FratF1LeverIsNotTheEnergyGradient) {
  // the 1981 FRATF1 lever H/2 + HTRK/2 = 12.5 breaks the virtual-work balance
  const TruckParams p = example_truck(12.5);
  const TruckKinematics k0 = example_state();
  const TruckForces f = truck_forces(p, k0, {});
  TruckKinematics kp = k0, km = k0;
  kp.phi += 1e-7;
  km.phi -= 1e-7;
  const double grad = (truck_energy(p, kp, {}) - truck_energy(p, km, {})) / 2e-7;
  EXPECT_GT(std::abs(f.gen_phi + grad), 100.0);
}

TEST(ElementTruck, RailRateSwitchChangesOnlyTheWheelDampers) {
  TruckParams p = example_truck(4.5);
  p.wheel_left.c = 300.0;
  p.wheel_right.c = 300.0;
  p.lateral.c = 1100.0;
  TruckKinematics k = example_state();
  k.zid_left = 1.0;
  k.zid_right = -1.0;
  k.zid_lat = 0.5;
  p.wheel_damper_sees_rail_rate = true;
  const TruckForces with = truck_forces(p, k, {});
  p.wheel_damper_sees_rail_rate = false;
  const TruckForces without = truck_forces(p, k, {});
  EXPECT_NEAR(with.f[0] - without.f[0], 300.0, 1e-9);
  EXPECT_NEAR(with.f[2] - without.f[2], -300.0, 1e-9);
  const double xid = 0.5 - 8.25 * (-2.0) / 58.0;
  EXPECT_NEAR(with.f[1] - without.f[1], 1100.0 * xid, 1e-9);
  for (int j = 3; j < 6; ++j) EXPECT_EQ(with.f[j], without.f[j]);
}

}  // namespace
}  // namespace frate::elements

// Creep forces (docs/contact.md §4, §5): Kalker's linear law, its signs and the power it
// takes; Johnson-Vermeulen saturation: linear slope at small creep, never above μN,
// C¹ at β = 3; the flange contact element (§6).

#include <gtest/gtest.h>

#include <cmath>

#include "contact/creep.hpp"
#include "contact/flange.hpp"

namespace frate::contact {
namespace {

const ContactMaterial steel{30.0e6, 0.28};

TEST(CreepLinear, KalkerCoefficientsTimesGAb) {
  const HertzEllipse e{0.3, 0.2};
  const KalkerCoefficients c{4.0, 3.5, 1.5, 1.1};
  const double g = 11.7e6;
  const LinearCreep l = LinearCreep::kalker(g, e, c);
  EXPECT_DOUBLE_EQ(l.f11_lb, g * 0.06 * 4.0);
  EXPECT_DOUBLE_EQ(l.f22_lb, g * 0.06 * 3.5);
  EXPECT_DOUBLE_EQ(l.f23_lb_in, g * std::pow(0.06, 1.5) * 1.5);
  EXPECT_DOUBLE_EQ(l.f33_lb_in2, g * 0.06 * 0.06 * 1.1);
  // the forces oppose the slip; spin pushes laterally the way -φ does; Mz couples +ξy
  const CreepForces f = l.forces({0.001, 0.002, 0.01});
  EXPECT_DOUBLE_EQ(f.fx_lb, -l.f11_lb * 0.001);
  EXPECT_DOUBLE_EQ(f.fy_lb, -l.f22_lb * 0.002 - l.f23_lb_in * 0.01);
  EXPECT_DOUBLE_EQ(f.mz_lb_in, l.f23_lb_in * 0.002 - l.f33_lb_in2 * 0.01);
}

TEST(CreepLinear, NeverDoesPositiveWork) {
  // -(Fx·ξx + Fy·ξy + Mz·φ) = f11·ξx² + f22·ξy² + f33·φ² >= 0 for any creepages
  const LinearCreep l = LinearCreep::kalker(11.7e6, {0.3, 0.2}, {4.0, 3.5, 1.5, 1.1});
  for (double sx : {-0.01, 0.0, 0.003})
    for (double sy : {-0.002, 0.0, 0.01})
      for (double ph : {-0.05, 0.0, 0.02}) {
        const CreepForces f = l.forces({sx, sy, ph});
        const double taken = -(f.fx_lb * sx + f.fy_lb * sy + f.mz_lb_in * ph);
        EXPECT_NEAR(taken, l.f11_lb * sx * sx + l.f22_lb * sy * sy + l.f33_lb_in2 * ph * ph, 1e-9 * (1.0 + taken));
        EXPECT_GE(taken, 0.0);
      }
}

TEST(CreepJohnsonVermeulen, LinearSlopeAtSmallCreep) {
  const JohnsonVermeulen jv{0.3};
  const CreepForces lin{-10.0, -20.0, 5.0};  // β = 22.4/6000
  const CreepForces sat = jv.saturate(lin, 20000.0);
  EXPECT_NEAR(sat.fx_lb / lin.fx_lb, 1.0, 2e-3);
  // the slope at zero creep is exactly the linear one: F'_R/F_R = 1 - β/3 + β²/27 → 1
  EXPECT_NEAR(jv.factor(1e-6, 20000.0), 1.0, 1e-9);
}

TEST(CreepJohnsonVermeulen, NeverAboveMuNAndFullySlidingBeyondBetaThree) {
  const JohnsonVermeulen jv{0.3};
  const double n = 20000.0, limit = 0.3 * n;
  double prev = 0.0;
  for (double fr = 0.0; fr <= 10.0 * limit; fr += 0.01 * limit) {
    const double sat = jv.factor(fr, n) * fr;
    EXPECT_LE(sat, limit * (1.0 + 1e-15));
    EXPECT_GE(sat, prev - 1e-9);  // monotone
    prev = sat;
  }
  EXPECT_DOUBLE_EQ(jv.factor(3.0 * limit, n) * 3.0 * limit, limit);
  EXPECT_DOUBLE_EQ(jv.factor(7.0 * limit, n) * 7.0 * limit, limit);
  // C¹ at β = 3: the slope (1 - β/3)² is 0 there
  const double h = 1e-6 * limit;
  const double below = (jv.factor(3.0 * limit - h, n) * (3.0 * limit - h));
  EXPECT_NEAR((limit - below) / h, 0.0, 1e-5);
  // the direction of the linear resultant is kept
  const CreepForces sat = jv.saturate({-30000.0, 40000.0, 100.0}, n);
  EXPECT_NEAR(std::hypot(sat.fx_lb, sat.fy_lb), limit, 1e-9);
  EXPECT_NEAR(sat.fx_lb / sat.fy_lb, -0.75, 1e-15);
}

TEST(CreepJohnsonVermeulen, SaturatedForcesNeverDoPositiveWork) {
  // the factor F'_R/F_R is positive, so the power keeps the linear law's sign (>= 0)
  const LinearCreep l = LinearCreep::kalker(11.7e6, {0.3, 0.2}, {4.0, 3.5, 1.5, 0.0});
  const JohnsonVermeulen jv{0.3};
  for (double sx : {-0.05, -0.001, 0.0, 0.002, 0.04})
    for (double sy : {-0.03, 0.0, 0.0005})
      for (double ph : {-0.1, 0.0, 0.01}) {
        const CreepForces f = jv.saturate(l.forces({sx, sy, ph}), 20000.0);
        EXPECT_GE(-(f.fx_lb * sx + f.fy_lb * sy + f.mz_lb_in * ph), -1e-9);
        EXPECT_LE(std::hypot(f.fx_lb, f.fy_lb), 0.3 * 20000.0 * (1.0 + 1e-12));
      }
}

TEST(CreepJohnsonVermeulen, NoLoadNoForce) {
  const JohnsonVermeulen jv{0.3};
  const CreepForces f = jv.saturate({-100.0, 50.0, 3.0}, 0.0);
  EXPECT_EQ(f.fx_lb, 0.0);
  EXPECT_EQ(f.fy_lb, 0.0);
  EXPECT_EQ(f.mz_lb_in, 0.0);
  EXPECT_EQ(jv.factor(0.0, 1000.0), 1.0);
}

TEST(CreepPolach, KalkerSlopeAtSmallCreepAndMuNAtLarge) {
  const Polach p{0.3};
  const HertzEllipse e{0.28, 0.19};
  const KalkerCoefficients c{4.6, 4.3, 2.0, 0.0};
  const double g = steel.shear_modulus_psi(), n = 20000.0;
  // small creep: the linear law, each direction with its own coefficient
  const CreepForces fx = p.forces({1e-7, 0.0, 0.0}, g, e, c, n);
  EXPECT_NEAR(fx.fx_lb, -g * e.a_in * e.b_in * c.c11 * 1e-7, 1e-6 * g * e.a_in * e.b_in * c.c11 * 1e-7);
  EXPECT_EQ(fx.fy_lb, 0.0);
  const CreepForces fy = p.forces({0.0, -1e-7, 0.0}, g, e, c, n);
  EXPECT_NEAR(fy.fy_lb, g * e.a_in * e.b_in * c.c22 * 1e-7, 1e-6 * g * e.a_in * e.b_in * c.c22 * 1e-7);
  // large creep: μN along the creepage, never above it
  const CreepForces big = p.forces({0.3, 0.4, 0.0}, g, e, c, n);
  EXPECT_NEAR(std::hypot(big.fx_lb, big.fy_lb), 0.3 * n, 1e-3 * 0.3 * n);
  EXPECT_NEAR(big.fx_lb / big.fy_lb, 0.75, 1e-12);
  for (double sx = 0.0; sx < 0.05; sx += 1e-4) EXPECT_LE(-p.forces({sx, 0.0, 0.0}, g, e, c, n).fx_lb, 0.3 * n);
  const CreepForces none = p.forces({0.01, 0.0, 0.0}, g, e, c, 0.0);
  EXPECT_EQ(none.fx_lb, 0.0);
}

TEST(CreepContact, EllipseCoefficientsAndSaturationTogether) {
  // an 18 in wheel on a 10 in crown at 20000 lb: f11 = G·a·b·c11(a/b, 0.28)
  const HertzContact h = HertzContact::wheel_on_rail({18.0, 0.0, 0.1, 0.0}, steel);
  const CreepContact cc = CreepContact::make(h, steel, 0.3);
  const HertzEllipse e = h.ellipse(20000.0);
  const LinearCreep l = cc.linear(20000.0);
  EXPECT_NEAR(l.f11_lb, steel.shear_modulus_psi() * e.a_in * e.b_in * kalker_coefficients(e.a_in / e.b_in, 0.28).c11,
              1e-6 * l.f11_lb);
  // small creep: linear; large creep: μN
  const CreepForces small = cc.forces({1e-6, 0.0, 0.0}, 20000.0);
  EXPECT_NEAR(small.fx_lb, -l.f11_lb * 1e-6, 1e-3 * l.f11_lb * 1e-6);
  const CreepForces big = cc.forces({0.1, 0.0, 0.0}, 20000.0);
  EXPECT_NEAR(big.fx_lb, -0.3 * 20000.0, 1e-9);
}

TEST(ContactFlange, NadalsLimit) {
  constexpr double deg = 3.14159265358979323846 / 180.0;
  // (tan 75° - 0.5)/(1 + 0.5 tan 75°), tan 75° = 2 + sqrt 3
  const double t75 = 2.0 + std::sqrt(3.0);
  EXPECT_NEAR(nadal_limit(75.0 * deg, 0.5), (t75 - 0.5) / (1.0 + 0.5 * t75), 1e-12);
  EXPECT_NEAR(nadal_limit(75.0 * deg, 0.5), 1.1277, 1e-4);
  EXPECT_NEAR(nadal_limit(63.0 * deg, 0.5), 0.7382, 1e-4);
  EXPECT_NEAR(nadal_limit(70.0 * deg, 0.0), std::tan(70.0 * deg), 1e-12);  // no friction: tan δ
  EXPECT_LT(nadal_limit(70.0 * deg, 0.6), nadal_limit(70.0 * deg, 0.3));   // friction lowers it
  EXPECT_LT(nadal_limit(60.0 * deg, 0.5), nadal_limit(70.0 * deg, 0.5));   // a steeper flange raises it
}

TEST(ContactFlange, DeadBandThenStiffRestoringSpring) {
  const FlangeContact f{0.375, 2.0e6, 1000.0};
  EXPECT_EQ(f.force(0.3, 5.0), 0.0);
  EXPECT_EQ(f.force(-0.375, -5.0), 0.0);
  EXPECT_FALSE(f.in_contact(0.375));
  EXPECT_TRUE(f.in_contact(0.376));
  EXPECT_NEAR(f.force(0.4, 0.0), -2.0e6 * 0.025, 1e-6);
  EXPECT_NEAR(f.force(-0.4, 0.0), 2.0e6 * 0.025, 1e-6);
  EXPECT_NEAR(f.force(0.4, 2.0), -(2.0e6 * 0.025 + 1000.0 * 2.0), 1e-6);
  EXPECT_NEAR(f.force(-0.4, -2.0), 2.0e6 * 0.025 + 1000.0 * 2.0, 1e-6);
  // leaving the flange fast, the damper cannot pull the wheel back onto it
  EXPECT_EQ(f.force(0.3751, -100.0), 0.0);
  // continuous at the gap, and force = -dE/dy beyond it
  EXPECT_NEAR(f.force(0.375 + 1e-12, 0.0), 0.0, 1e-5);
  const double y = 0.41, h = 1e-7;
  EXPECT_NEAR(-(f.energy(y + h) - f.energy(y - h)) / (2.0 * h), f.force(y, 0.0), 1e-3);
  EXPECT_EQ(f.energy(0.2), 0.0);
}

}  // namespace
}  // namespace frate::contact

// Every branch of every force law, continuity at each breakpoint, and force = dV/dd
// (each element's energy is the potential of its elastic force).

#include <cmath>

#include <gtest/gtest.h>

#include "elements/force_elements.hpp"

namespace frate::elements {
namespace {

/// Central difference of an energy function.
template <class F>
double slope(F&& v, double d, double h = 1e-7) {
  return (v(d + h) - v(d - h)) / (2.0 * h);
}

TEST(ElementLinear, ForceAndEnergy) {
  const LinearSpringDamper e{100.0, 3.0};
  EXPECT_DOUBLE_EQ(e.force(0.5, 2.0), 56.0);
  EXPECT_DOUBLE_EQ(e.force(-0.5, 0.0), -50.0);
  EXPECT_NEAR(slope([&](double d) { return e.energy(d); }, 0.3), e.force(0.3, 0.0), 1e-6);
}

TEST(ElementCompressionOnly, InContactSpringAndDamper) {
  const CompressionOnly e{91000.0, 300.0};
  EXPECT_DOUBLE_EQ(e.force(0.2, 1.0), 91000.0 * 0.2 + 300.0);
  EXPECT_DOUBLE_EQ(e.force(0.2, -1.0), 91000.0 * 0.2 - 300.0);
}

TEST(ElementCompressionOnly, LiftedWheelDropsSpringAndDamper) {
  const CompressionOnly e{91000.0, 300.0};
  EXPECT_EQ(e.force(-0.01, 0.0), 0.0);
  EXPECT_EQ(e.force(-0.01, 5.0), 0.0);   // the damper drops too
  EXPECT_EQ(e.force(-0.01, -5.0), 0.0);
  EXPECT_EQ(e.force(0.0, 5.0), 0.0);
}

TEST(ElementCompressionOnly, DamperCannotPull) {
  const CompressionOnly e{1000.0, 300.0};
  // k·d = 1, c·ḋ = -300: the sum is negative and is reset to zero
  EXPECT_EQ(e.force(0.001, -1.0), 0.0);
}

TEST(ElementCompressionOnly, ContinuousAtContact) {
  const CompressionOnly e{91000.0, 300.0};
  EXPECT_NEAR(e.force(1e-12, -0.1), e.force(-1e-12, -0.1), 1e-6);
  EXPECT_NEAR(e.force(1e-12, 0.0), 0.0, 1e-6);
  EXPECT_NEAR(slope([&](double d) { return e.energy(d); }, 0.1), e.force(0.1, 0.0), 1e-4);
  EXPECT_EQ(e.energy(-0.1), 0.0);
}

TEST(ElementBilinearLateral, InsideGageSoftSpring) {
  const BilinearLateral e{10000.0, 95000.0, 0.5, 0.0};
  EXPECT_DOUBLE_EQ(e.force(0.3, 0.0), 3000.0);
  EXPECT_DOUBLE_EQ(e.force(-0.3, 0.0), -3000.0);
}

TEST(ElementBilinearLateral, BeyondGageFlangeStiffness) {
  const BilinearLateral e{10000.0, 95000.0, 0.5, 0.0};
  EXPECT_DOUBLE_EQ(e.force(0.6, 0.0), 5000.0 + 95000.0 * 0.1);
  EXPECT_DOUBLE_EQ(e.force(-0.6, 0.0), -5000.0 - 95000.0 * 0.1);
}

TEST(ElementBilinearLateral, ContinuousAtGageAndDamperAdds) {
  const BilinearLateral e{10000.0, 95000.0, 0.5, 1100.0};
  for (double s : {1.0, -1.0}) {
    EXPECT_NEAR(e.force(s * (0.5 - 1e-10), 0.0), e.force(s * (0.5 + 1e-10), 0.0), 1e-4);
    EXPECT_NEAR(e.energy(s * (0.5 - 1e-10)), e.energy(s * (0.5 + 1e-10)), 1e-4);
  }
  EXPECT_DOUBLE_EQ(e.force(0.1, 2.0), 1000.0 + 2200.0);
  for (double d : {0.2, -0.3, 0.7, -0.9})
    EXPECT_NEAR(slope([&](double x) { return e.energy(x); }, d), e.force(d, 0.0), 1e-3);
}

TEST(ElementHydraulic, DownStrokeOnly) {
  const HydraulicSnubber e{400.0};
  EXPECT_DOUBLE_EQ(e.force(2.0), 800.0);  // compressing: acts
  EXPECT_EQ(e.force(-2.0), 0.0);          // extending: none
  EXPECT_EQ(e.force(0.0), 0.0);           // continuous at zero
  EXPECT_DOUBLE_EQ(e.force(-2.0, -1.0), -800.0);  // roll side -1: moving further out
  EXPECT_EQ(e.force(2.0, -1.0), 0.0);
}

TEST(ElementFrictionSnubber, SticksBelowTheLimit) {
  const FrictionSnubber e{200000.0, 2000.0, 4000.0};
  const auto o = e.evaluate(0.01, 0.5, 0.0);
  EXPECT_FALSE(o.slipping);
  EXPECT_DOUBLE_EQ(o.force, 2000.0 + 1000.0);
  EXPECT_DOUBLE_EQ(o.disr_next, 0.0);
}

TEST(ElementFrictionSnubber, SlipsAtTheLimitAndMovesItsMemory) {
  const FrictionSnubber e{200000.0, 2000.0, 4000.0};
  const auto up = e.evaluate(0.05, 0.5, 0.0);
  EXPECT_TRUE(up.slipping);
  EXPECT_DOUBLE_EQ(up.force, 4000.0 + 1000.0);  // the slider caps KS only; CS stays
  EXPECT_NEAR(up.disr_next, 0.05 - 0.02, 1e-15);
  // after the commit, the same deflection gives the same spring force, now sticking
  const auto again = e.evaluate(0.05, 0.0, up.disr_next);
  EXPECT_FALSE(again.slipping);
  EXPECT_NEAR(again.force, 4000.0, 1e-9);
  // reversing unloads along KS and slips the other way at -MFS
  const auto back = e.evaluate(0.05 - 0.03, 0.0, up.disr_next);
  EXPECT_NEAR(back.force, -2000.0, 1e-9);
  const auto down = e.evaluate(-0.05, -0.5, up.disr_next);
  EXPECT_TRUE(down.slipping);
  EXPECT_DOUBLE_EQ(down.force, -4000.0 - 1000.0);
}

TEST(ElementFrictionSnubber, ContinuousAtTheSlipLimit) {
  const FrictionSnubber e{200000.0, 0.0, 4000.0};
  EXPECT_NEAR(e.evaluate(0.02 - 1e-12, 0.0, 0.0).force, e.evaluate(0.02 + 1e-12, 0.0, 0.0).force, 1e-5);
  EXPECT_NEAR(slope([&](double d) { return e.energy(d, 0.0); }, 0.01), e.evaluate(0.01, 0.0, 0.0).force, 1e-3);
}

TEST(ElementFrictionSnubber, WithoutLocalSpringOnlyTheDamper) {
  const FrictionSnubber e{0.0, 2000.0, 4000.0};
  const auto o = e.evaluate(0.3, 0.1, 0.0);
  EXPECT_DOUBLE_EQ(o.force, 200.0);
  EXPECT_DOUBLE_EQ(o.disr_next, 0.3);
}

VerticalSuspension example_vertical() {
  VerticalSuspension v;
  v.k = 48000.0;
  v.c = 450.0;
  v.hydraulic.c = 100.0;
  v.snubber = {200000.0, 2000.0, 4000.0};
  return v;
}

TEST(ElementVerticalSuspension, PathABSpringSnubberAndHydraulicOnCompression) {
  const VerticalSuspension v = example_vertical();
  const auto o = v.evaluate(1.5, 0.1, 1.49);  // snubber spring at 2000 lb, sticking
  EXPECT_NEAR(o.force, 48000.0 * 1.5 + 450.0 * 0.1 + 100.0 * 0.1 + 2000.0 + 200.0, 1e-6);
}

TEST(ElementVerticalSuspension, UpStrokeHasNoHydraulic) {
  const VerticalSuspension v = example_vertical();
  const auto o = v.evaluate(1.5, -0.1, 1.5);
  EXPECT_NEAR(o.force, 48000.0 * 1.5 - 45.0 - 200.0, 1e-6);
}

TEST(ElementVerticalSuspension, PathBCHoldsAtMfs) {
  const VerticalSuspension v = example_vertical();
  const auto o = v.evaluate(1.6, 0.0, 1.5);  // KS·0.1 = 20000 > 4000
  EXPECT_TRUE(o.slipping);
  EXPECT_NEAR(o.force, 48000.0 * 1.6 + 4000.0, 1e-6);
}

TEST(ElementVerticalSuspension, CentrePlateLiftIsZeroForce) {
  const VerticalSuspension v = example_vertical();
  EXPECT_EQ(v.evaluate(-0.01, 1.0, 0.0).force, 0.0);
  EXPECT_EQ(v.evaluate(0.001, -10.0, 0.001).force, 0.0);  // the sum would pull: reset to 0
  EXPECT_NEAR(v.evaluate(1e-12, 0.0, 1e-12).force, 0.0, 1e-6);  // continuous at d = 0
}

TruckRoll example_roll() {
  TruckRoll r;
  r.kcp = 2.0e7;
  r.ccp = 2.0e5;
  r.gap = 0.01;
  r.k = 7.5e7;
  r.c = 6.0e5;
  r.hydraulic.c = 1.0e5;
  r.snubber = {1.0e5 * 39.5 * 39.5, 0.0, 2000.0 * 39.5};
  r.mcpl = 72400.0 * 25.0;
  return r;
}

TEST(ElementTruckRoll, PathAACentrePlateRocking) {
  const TruckRoll r = example_roll();
  const auto o = r.evaluate(0.005, 0.01, RollMemory{});
  EXPECT_NEAR(o.force, 2.0e7 * 0.005 + 2.0e5 * 0.01, 1e-6);
  EXPECT_EQ(o.next.side, 0);
  EXPECT_FALSE(o.lifted);
}

TEST(ElementTruckRoll, PathBBSideBearingContact) {
  TruckRoll r = example_roll();
  r.snubber = {};  // no friction snubber: the B-B line
  r.hydraulic.c = 0.0;
  const auto o = r.evaluate(0.015, 0.0, RollMemory{});
  EXPECT_NEAR(o.force, 2.0e7 * 0.01 + 7.5e7 * 0.005, 1e-6);
  const auto n = r.evaluate(-0.015, 0.0, RollMemory{});
  EXPECT_NEAR(n.force, -(2.0e7 * 0.01 + 7.5e7 * 0.005), 1e-6);
  EXPECT_EQ(n.next.side, -1);
}

TEST(ElementTruckRoll, SnubbersActOnlyAfterContact) {
  const TruckRoll r = example_roll();
  // inside the gap the hydraulic snubber does nothing
  EXPECT_NEAR(r.evaluate(0.005, 0.1, RollMemory{}).force, 2.0e7 * 0.005 + 2.0e5 * 0.1, 1e-6);
  // beyond it: C(6) + CHS6 on the stroke away from centre, C(6) alone on the way back
  const double elastic = 2.0e7 * 0.01 + 7.5e7 * 0.0001;
  const double slider = 1.0e5 * 39.5 * 39.5 * 0.0001;  // 15602 in.lb < MFS6 = 79000
  EXPECT_NEAR(r.evaluate(0.0101, 0.1, RollMemory{}).force, elastic + 6.0e4 + 1.0e4 + slider, 1e-6);
  EXPECT_NEAR(r.evaluate(0.0101, -0.1, RollMemory{}).force, elastic - 6.0e4 + slider, 1e-6);
}

TEST(ElementTruckRoll, RollFrictionSnubberSlipsAtMfs6) {
  const TruckRoll r = example_roll();
  const auto o = r.evaluate(0.02, 0.0, RollMemory{});  // KS6·0.01 = 1.56e6 > 79000
  EXPECT_NEAR(o.force, 2.0e7 * 0.01 + 7.5e7 * 0.01 + 79000.0, 1e-6);
  EXPECT_EQ(o.next.side, 1);
  EXPECT_NEAR(o.next.disr, 0.01 - 79000.0 / (1.0e5 * 39.5 * 39.5), 1e-12);
  // memory belongs to its side: on the other side it starts from zero again
  const auto other = r.evaluate(-0.0101, 0.0, o.next);
  EXPECT_NEAR(other.force, -(2.0e7 * 0.01 + 7.5e7 * 0.0001 + 1.0e5 * 39.5 * 39.5 * 0.0001), 1e-6);
  // back inside the gap the memory resets
  EXPECT_EQ(r.evaluate(0.0, 0.0, o.next).next.side, 0);
}

TEST(ElementTruckRoll, CentrePlateLiftLimitsAtMcpl) {
  const TruckRoll r = example_roll();
  const auto o = r.evaluate(0.05, 0.0, RollMemory{});
  EXPECT_TRUE(o.lifted);
  EXPECT_DOUBLE_EQ(o.force, 72400.0 * 25.0);
  EXPECT_DOUBLE_EQ(r.evaluate(-0.05, 0.0, RollMemory{}).force, -72400.0 * 25.0);
}

TEST(ElementTruckRoll, ElasticPartContinuousAtGapAndPotential) {
  TruckRoll r = example_roll();
  r.ccp = r.c = r.hydraulic.c = 0.0;
  for (double s : {1.0, -1.0}) {
    EXPECT_NEAR(r.evaluate(s * (0.01 - 1e-12), 0.0, {}).force, r.evaluate(s * (0.01 + 1e-12), 0.0, {}).force, 1e-3);
    EXPECT_NEAR(r.energy(s * (0.01 - 1e-12), {}), r.energy(s * (0.01 + 1e-12), {}), 1e-3);
  }
  for (double d : {0.004, -0.007, 0.0104, -0.0103})
    EXPECT_NEAR(slope([&](double x) { return r.energy(x, {}); }, d, 1e-9), r.evaluate(d, 0.0, {}).force,
                1e-3 * std::abs(r.evaluate(d, 0.0, {}).force));
}

}  // namespace
}  // namespace frate::elements

// The car ends at floor level (docs/criteria.md, "The quantities"): a rigid-body check of
// the FRATX1 points carbody.floor_end.B|A and of the criteria quantities built on them.
// Each case sets one acceleration of the state (pitch, roll, yaw, bounce, sway, torsion)
// and compares the point's acceleration with its closed form at the car end.

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "frate/compat.hpp"
#include "frate/criteria.hpp"
#include "frate/input.hpp"
#include "frate/model.hpp"
#include "frate/vehicle.hpp"

using namespace frate;
using namespace frate::criteria;

namespace {

Model example(const std::string& deck = "/examples/fradx1.nml") {
  const Input in = read_input(std::string(FRATE_SOURCE_DIR) + deck);
  return build_model(in, compat_profile(Fidelity::documented, in.program));
}

// a frame at rest in the static position, with DOF k's acceleration `a`
struct Frame {
  std::vector<double> y, ydot, force, zi = std::vector<double>(6), zid = std::vector<double>(6);
  explicit Frame(const Model& m)
      : y(2 * static_cast<std::size_t>(m.n_dof)), ydot(y.size()), force(static_cast<std::size_t>(m.n_force)) {}
  Frame& acc(int dof, double a) {
    ydot[static_cast<std::size_t>(Model::vel(dof))] = a;
    return *this;
  }
  FrameView view() const { return {0.0, y, ydot, force, zi, zid}; }
};

}  // namespace

TEST(CriteriaCarEnd, RigidBodyAccelerationsAtTheFloorEnds) {
  const Model m = example();
  const Vehic& v = m.input.vehic;
  // the example car: OR(1) = 290, OR(2) = -290 in; the floor 44.0 in above the rail (Section 7.1 f)
  // and the c.g. HAXL + HTRK + H/2 = 16.5 + 9.0 + 47.87 in above it: z_f = -29.37 in
  ASSERT_DOUBLE_EQ(v.or_[0], 290.0);
  ASSERT_DOUBLE_EQ(v.or_[1], -290.0);
  const double zf = 44.0 - (16.5 + 9.0 + 95.74 / 2.0);
  const DofIndex& d = m.dof;
  auto at = [&](const Frame& f, const char* end) { return m.vehicle->point_motion(m, end, f.view()); };
  const char* B = "carbody.floor_end.B";
  const char* A = "carbody.floor_end.A";

  // pitch: z'' = y·θ'' at y = +290 (B) and -290 (A); no lateral
  {
    Frame f(m);
    f.acc(d.theta, 0.2);
    EXPECT_NEAR(at(f, B).zdd, 290.0 * 0.2, 1e-12);
    EXPECT_NEAR(at(f, A).zdd, -290.0 * 0.2, 1e-12);
    EXPECT_EQ(at(f, B).xdd, 0.0);
  }
  // roll about the c.g.: x'' = -z_f·φ3'' (the floor is below the c.g., so it swings the other way
  // from the top); on the centre line no vertical
  {
    Frame f(m);
    f.acc(d.phi_c, 0.1);
    EXPECT_NEAR(at(f, B).xdd, -zf * 0.1, 1e-12);
    EXPECT_NEAR(at(f, A).xdd, -zf * 0.1, 1e-12);
    EXPECT_GT(at(f, B).xdd, 0.0);
    EXPECT_EQ(at(f, B).zdd, 0.0);
    EXPECT_NEAR(at(f, B).phidd, 0.1, 1e-15);
  }
  // yaw: x'' = y·α''
  {
    Frame f(m);
    f.acc(d.alpha, 0.05);
    EXPECT_NEAR(at(f, B).xdd, 290.0 * 0.05, 1e-12);
    EXPECT_NEAR(at(f, A).xdd, -290.0 * 0.05, 1e-12);
  }
  // bounce and sway move both ends alike
  {
    Frame f(m);
    f.acc(d.z_c, 10.0).acc(d.x_c, -3.0);
    EXPECT_DOUBLE_EQ(at(f, B).zdd, 10.0);
    EXPECT_DOUBLE_EQ(at(f, A).zdd, 10.0);
    EXPECT_DOUBLE_EQ(at(f, B).xdd, -3.0);
  }
  // the torsion mode (Table 4-6 at the end, y = ±OR(1)): the section roll c = ±1/SRIN3 per unit η,
  // x'' = -z_f·sin c·η'', z'' = -z_f·(1 - cos c)·η''
  {
    Frame f(m);
    f.acc(d.eta, 2.0);
    const double c = 1.0 / std::sqrt(v.inert[2] / 2.0);
    EXPECT_NEAR(at(f, B).phidd, 2.0 * c, 1e-15);
    EXPECT_NEAR(at(f, A).phidd, -2.0 * c, 1e-15);
    EXPECT_NEAR(at(f, B).xdd, -zf * std::sin(c) * 2.0, 1e-12);
    EXPECT_NEAR(at(f, A).xdd, -zf * std::sin(-c) * 2.0, 1e-12);
    EXPECT_NEAR(at(f, B).zdd, -zf * (1.0 - std::cos(c)) * 2.0, 1e-15);
  }
  // displacements and velocities follow the same forms: a pitch of 0.001 rad lifts the B end 0.29 in
  {
    Frame f(m);
    f.y[static_cast<std::size_t>(Model::disp(d.theta))] = 0.001;
    f.y[static_cast<std::size_t>(Model::vel(d.theta))] = 0.01;
    EXPECT_NEAR(at(f, B).z, 0.29, 1e-12);
    EXPECT_NEAR(at(f, B).zd, 2.9, 1e-12);
  }
}

TEST(CriteriaCarEnd, QuantitiesAreThePointsAccelerationsInG) {
  const Model m = example();
  const std::vector<Quantity> vert = resolve_quantity(m, "carbody_end_vertical_acc");
  const std::vector<Quantity> lat = resolve_quantity(m, "carbody_end_lateral_acc");
  ASSERT_EQ(vert.size(), 2u);
  ASSERT_EQ(lat.size(), 2u);
  EXPECT_EQ(vert[0].name, "carbody_end_vertical_acc.B");
  EXPECT_EQ(vert[1].name, "carbody_end_vertical_acc.A");
  EXPECT_EQ(lat[1].name, "carbody_end_lateral_acc.A");
  EXPECT_EQ(vert[0].unit, "g");
  Frame f(m);
  f.acc(m.dof.theta, 0.5).acc(m.dof.phi_c, 0.25);
  const StaticLoads s;
  EXPECT_NEAR(vert[0].value(m, f.view(), s), 290.0 * 0.5 / m.g, 1e-12);
  EXPECT_NEAR(vert[1].value(m, f.view(), s), -290.0 * 0.5 / m.g, 1e-12);
  const double zf = 44.0 - (16.5 + 9.0 + 95.74 / 2.0);
  EXPECT_NEAR(lat[0].value(m, f.view(), s), -zf * 0.25 / m.g, 1e-12);
  // the families are listed for messages and docs
  const auto fam = quantity_families();
  EXPECT_NE(std::find(fam.begin(), fam.end(), "carbody_end_lateral_acc"), fam.end());
}

TEST(CriteriaCarEnd, NotGivenWhereTheDeckOrTheModelCannotPlaceThem) {
  // OR(2) = 0 places no A end: only the B end is offered
  Input in = read_input(std::string(FRATE_SOURCE_DIR) + "/examples/fradx1.nml");
  in.vehic.or_[1] = 0.0;
  const Model m = build_model(in, compat_profile(Fidelity::documented, in.program));
  const std::vector<Quantity> q = resolve_quantity(m, "carbody_end_vertical_acc");
  ASSERT_EQ(q.size(), 1u);
  EXPECT_EQ(q[0].name, "carbody_end_vertical_acc.B");
  // FRATF1: the flatcar's mode shapes at its ends are stations of Table 5-8 whose map is lost
  // (docs/model.md §14), so it offers no car-end point
  EXPECT_TRUE(resolve_quantity(example("/examples/fradf1.nml"), "carbody_end_vertical_acc").empty());
}

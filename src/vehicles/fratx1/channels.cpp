// The FRATX1 output channels of Table 4-5 (15 IPLOT groups, four curves each), and two
// groups more for each lading slot beyond its four (a vehicle file's, docs/vehicle.md).
// Titles follow the legends of Figures 4.8 to 4.14 where they survive and the
// table's rows otherwise. Kinematics use the conventions of docs/model.md:
// roll dz = +x.phi, dx = -z.phi; pitch dz = +y.theta; yaw dx = +y.alpha; the B
// truck at y = +L/2.

#include <array>
#include <string>
#include <utility>

#include <fmt/format.h>

#include "frate/channels.hpp"
#include "frate/model.hpp"
#include "vehicles/common/model_view.hpp"
#include "vehicles/fratx1/fratx1.hpp"

namespace frate::vehicles {

namespace {

using namespace frate::view;

// the geometry and the kinematics are the model's (fratx1.hpp), the ones the springs see
const Fratx1& x1(const Model& m) { return static_cast<const Fratx1&>(*m.vehicle); }
const ModelCore& core(const Model& m) { return x1(m).core(); }
double half_h(const Model& m) { return core(m).h_half; }
double coef(const Model& m, int k) { return x1(m).mode().coef[static_cast<std::size_t>(k - 1)]; }
using Q = double (*)(const Model&, const FrameView&, int);
auto reader(const Model& m, const FrameView& f, Q q) {
  return [&m, &f, q](int k) { return q(m, f, k + 1); };
}

// carbody lateral displacement at a truck (side = +1 B, -1 A), bottom (z = -H/2,
// the centre plate plane) or top (z = +H/2); the torsion mode adds COEF(13|14).eta
// at the bottom and its mirror at the top
double carbody_x(const Model& m, const FrameView& f, int side, double z, Q q) {
  const double c = coef(m, side > 0 ? 13 : 14);
  const double modal = z < 0 ? c : -c;
  return carbody_x_at(core(m), side > 0 ? 0 : 1, z, reader(m, f, q), modal * q(m, f, ETA1));
}

double carbody_z(const Model& m, const FrameView& f, int side, Q q) {
  const int b = side > 0 ? 0 : 1;
  return centre_plate_z(core(m), b, reader(m, f, q), x1(m).mode().c_z[b] * q(m, f, ETA1));
}

// group 1: vertical (Z) input motion
double g1c1(const Model&, const FrameView& f) { return zi(f, 1); }
double g1c2(const Model&, const FrameView& f) { return zi(f, 3) - zi(f, 1); }
double g1c3(const Model&, const FrameView& f) { return zi(f, 4); }
double g1c4(const Model&, const FrameView& f) { return zi(f, 6) - zi(f, 4); }
// group 2: lateral (X) input motion
double g2c1(const Model&, const FrameView& f) { return zi(f, 2); }
double g2c2(const Model& m, const FrameView& f) { return disp(m, f, X1); }
double g2c3(const Model&, const FrameView& f) { return zi(f, 5); }
double g2c4(const Model& m, const FrameView& f) { return disp(m, f, X2); }
// group 3: roll motions, degrees
double g3c1(const Model& m, const FrameView& f) {
  return (zi(f, 3) - zi(f, 1)) / (2.0 * core(m).truck[0].half_wheel_span) * deg_per_rad(m);
}
double g3c2(const Model& m, const FrameView& f) { return disp(m, f, PHI1) * deg_per_rad(m); }
double g3c3(const Model& m, const FrameView& f) { return disp(m, f, PHI2) * deg_per_rad(m); }
double g3c4(const Model& m, const FrameView& f) { return disp(m, f, PHI3) * deg_per_rad(m); }
// groups 4 and 5: wheel-rail forces; the roll moment at the centre plate / 25
double g4c1(const Model& m, const FrameView& f) { return spring_force(m, f, 1); }
double g4c2(const Model& m, const FrameView& f) { return spring_force(m, f, 2); }
double g4c3(const Model& m, const FrameView& f) { return spring_force(m, f, 3); }
double g4c4(const Model& m, const FrameView& f) { return spring_force(m, f, 6) / 25.0; }
double g5c1(const Model& m, const FrameView& f) { return spring_force(m, f, 7); }
double g5c2(const Model& m, const FrameView& f) { return spring_force(m, f, 8); }
double g5c3(const Model& m, const FrameView& f) { return spring_force(m, f, 9); }
double g5c4(const Model& m, const FrameView& f) { return spring_force(m, f, 12) / 25.0; }
// group 6: vertical accelerations, g
double g6c1(const Model& m, const FrameView& f) { return acc(m, f, Z1) / gravity(m); }
double g6c2(const Model& m, const FrameView& f) { return acc(m, f, Z2) / gravity(m); }
double g6c3(const Model& m, const FrameView& f) { return carbody_z(m, f, +1, acc) / gravity(m); }
double g6c4(const Model& m, const FrameView& f) { return carbody_z(m, f, -1, acc) / gravity(m); }
// group 7: lateral accelerations, g
double g7c1(const Model& m, const FrameView& f) { return acc(m, f, X1) / gravity(m); }
double g7c2(const Model& m, const FrameView& f) { return carbody_x(m, f, +1, -half_h(m), acc) / gravity(m); }
double g7c3(const Model& m, const FrameView& f) { return carbody_x(m, f, +1, +half_h(m), acc) / gravity(m); }
double g7c4(const Model& m, const FrameView& f) { return carbody_x(m, f, -1, +half_h(m), acc) / gravity(m); }

// groups 8 and 9: lading corner at (BX, BY, BZ) from the lading c.g.; the lading
// rolls with its own phi and pitches and yaws with the carbody
template <int I>
double corner_z_acc(const Model& m, const FrameView& f) {
  const ModelCore& v = core(m);
  return (acc(m, f, view::lading_dof(m, I, 0)) + v.bx * acc(m, f, view::lading_dof(m, I, 2)) +
          v.by * acc(m, f, THETA)) / gravity(m);
}
template <int I>
double corner_x_acc(const Model& m, const FrameView& f) {
  const ModelCore& v = core(m);
  return (acc(m, f, view::lading_dof(m, I, 1)) - v.bz * acc(m, f, view::lading_dof(m, I, 2)) +
          v.by * acc(m, f, ALPHA)) / gravity(m);
}

// group 10: vertical responses
double g10c1(const Model& m, const FrameView& f) { return disp(m, f, Z1); }
double g10c2(const Model& m, const FrameView& f) { return carbody_z(m, f, +1, disp); }
double g10c3(const Model& m, const FrameView& f) { return disp(m, f, Z2); }
double g10c4(const Model& m, const FrameView& f) { return carbody_z(m, f, -1, disp); }
// group 11: lateral motions of the carbody
double g11c1(const Model& m, const FrameView& f) { return carbody_x(m, f, +1, -half_h(m), disp); }
double g11c2(const Model& m, const FrameView& f) { return carbody_x(m, f, +1, +half_h(m), disp); }
double g11c3(const Model& m, const FrameView& f) { return carbody_x(m, f, -1, -half_h(m), disp); }
double g11c4(const Model& m, const FrameView& f) { return carbody_x(m, f, -1, +half_h(m), disp); }

// groups 12 to 15: c.g. motions of lading I: the carbody point at the lading
// c.g. (the "input") and the lading's response
template <int I>
double lad_z_input(const Model& m, const FrameView& f) {
  const LadingCore& l = core(m).lading[I - 1];  // COEF(8 + I) for I <= 4
  return lading_point_z(l, reader(m, f, disp), l.c_z * disp(m, f, ETA1));
}
template <int I>
double lad_z(const Model& m, const FrameView& f) { return disp(m, f, view::lading_dof(m, I, 0)); }
template <int I>
double lad_x_input(const Model& m, const FrameView& f) {
  const LadingCore& l = core(m).lading[I - 1];  // COEF(14 + I) for I <= 4
  return lading_point_x(l, reader(m, f, disp), l.c_x * disp(m, f, ETA1));
}
template <int I>
double lad_x(const Model& m, const FrameView& f) { return disp(m, f, view::lading_dof(m, I, 1)); }

const std::array<Channel, 60> table_4{{
    {1, 1, "g01c1_vertical_input_b_left", "VERTICAL INPUT, B TRUCK, LEFT SIDE, INCHES", "in", g1c1},
    {1, 2, "g01c2_crosslevel_input_b", "CROSS LEVEL INPUT, B TRUCK, INCHES", "in", g1c2},
    {1, 3, "g01c3_vertical_input_a_left", "VERTICAL INPUT, A TRUCK, LEFT SIDE, INCHES", "in", g1c3},
    {1, 4, "g01c4_crosslevel_input_a", "CROSS LEVEL INPUT, A TRUCK, INCHES", "in", g1c4},
    {2, 1, "g02c1_lateral_input_b", "LATERAL (X) INPUT, B TRUCK, INCHES", "in", g2c1},
    {2, 2, "g02c2_lateral_response_b", "LATERAL RESPONSE, B TRUCK, INCHES", "in", g2c2},
    {2, 3, "g02c3_lateral_input_a", "LATERAL INPUT, A TRUCK, INCHES", "in", g2c3},
    {2, 4, "g02c4_lateral_response_a", "LATERAL RESPONSE, A TRUCK, INCHES", "in", g2c4},
    {3, 1, "g03c1_crosslevel_input_b", "INPUT CROSS LEVEL, B TRUCK, DEGREES", "deg", g3c1},
    {3, 2, "g03c2_roll_truck_b", "ROLL RESPONSE, B TRUCK, DEGREES", "deg", g3c2},
    {3, 3, "g03c3_roll_truck_a", "ROLL RESPONSE, A TRUCK, DEGREES", "deg", g3c3},
    {3, 4, "g03c4_roll_carbody", "ROLL RESPONSE, CARBODY CG, DEGREES", "deg", g3c4},
    {4, 1, "g04c1_wheel_b_left_vertical", "VERTICAL FORCE, LEFT SIDE, POUNDS", "lb", g4c1},
    {4, 2, "g04c2_wheel_b_lateral", "LATERAL FORCE, POUNDS", "lb", g4c2},
    {4, 3, "g04c3_wheel_b_right_vertical", "VERTICAL FORCE, RIGHT SIDE, POUNDS", "lb", g4c3},
    {4, 4, "g04c4_centreplate_roll_moment_b_div25", "ROLL MOMENT AT CENTERPLATE / 25., IN.LB.", "in.lb", g4c4},
    {5, 1, "g05c1_wheel_a_left_vertical", "VERTICAL FORCE, LEFT SIDE, POUNDS", "lb", g5c1},
    {5, 2, "g05c2_wheel_a_lateral", "LATERAL FORCE, POUNDS", "lb", g5c2},
    {5, 3, "g05c3_wheel_a_right_vertical", "VERTICAL FORCE, RIGHT SIDE, POUNDS", "lb", g5c3},
    {5, 4, "g05c4_centreplate_roll_moment_a_div25", "ROLL MOMENT AT CENTERPLATE / 25., IN.LB.", "in.lb", g5c4},
    {6, 1, "g06c1_z_acc_truck_b", "VERTICAL ACCELERATION, B TRUCK C.G., G'S", "g", g6c1},
    {6, 2, "g06c2_z_acc_truck_a", "VERTICAL ACCELERATION, A TRUCK C.G., G'S", "g", g6c2},
    {6, 3, "g06c3_z_acc_carbody_at_b", "VERTICAL ACCELERATION, CARBODY AT B TRUCK, G'S", "g", g6c3},
    {6, 4, "g06c4_z_acc_carbody_at_a", "VERTICAL ACCELERATION, CARBODY AT A TRUCK, G'S", "g", g6c4},
    {7, 1, "g07c1_x_acc_truck_b", "X ACCELERATION, B TRUCK C.G., G'S", "g", g7c1},
    {7, 2, "g07c2_x_acc_carbody_bottom_b", "X ACCELERATION, CARBODY BOTTOM AT B TRUCK, G'S", "g", g7c2},
    {7, 3, "g07c3_x_acc_carbody_top_b", "X ACCELERATION, CARBODY TOP AT B TRUCK, G'S", "g", g7c3},
    {7, 4, "g07c4_x_acc_carbody_top_a", "X ACCELERATION, CARBODY TOP AT A TRUCK, G'S", "g", g7c4},
    {8, 1, "g08c1_z_acc_lading1_corner", "Z ACCEL. CORNER LADING NO 1, G'S", "g", corner_z_acc<1>},
    {8, 2, "g08c2_z_acc_lading2_corner", "Z ACCEL. CORNER LADING NO 2, G'S", "g", corner_z_acc<2>},
    {8, 3, "g08c3_z_acc_lading3_corner", "Z ACCEL. CORNER LADING NO 3, G'S", "g", corner_z_acc<3>},
    {8, 4, "g08c4_z_acc_lading4_corner", "Z ACCEL. CORNER LADING NO 4, G'S", "g", corner_z_acc<4>},
    {9, 1, "g09c1_x_acc_lading1_corner", "X ACCEL. CORNER LADING NO 1, G'S", "g", corner_x_acc<1>},
    {9, 2, "g09c2_x_acc_lading2_corner", "X ACCEL. CORNER LADING NO 2, G'S", "g", corner_x_acc<2>},
    {9, 3, "g09c3_x_acc_lading3_corner", "X ACCEL. CORNER LADING NO 3, G'S", "g", corner_x_acc<3>},
    {9, 4, "g09c4_x_acc_lading4_corner", "X ACCEL. CORNER LADING NO 4, G'S", "g", corner_x_acc<4>},
    {10, 1, "g10c1_z_truck_b", "Z MOTION, B TRUCK C.G., INCHES", "in", g10c1},
    {10, 2, "g10c2_z_carbody_at_b", "Z MOTION, CARBODY AT B TRUCK, INCHES", "in", g10c2},
    {10, 3, "g10c3_z_truck_a", "Z MOTION, A TRUCK C.G., INCHES", "in", g10c3},
    {10, 4, "g10c4_z_carbody_at_a", "Z MOTION, CARBODY AT A TRUCK, INCHES", "in", g10c4},
    {11, 1, "g11c1_x_carbody_bottom_b", "CARBODY BOTTOM AT B TRUCK, INCHES.", "in", g11c1},
    {11, 2, "g11c2_x_carbody_top_b", "CARBODY TOP AT B TRUCK, INCHES.", "in", g11c2},
    {11, 3, "g11c3_x_carbody_bottom_a", "CARBODY BOTTOM AT A TRUCK, INCHES.", "in", g11c3},
    {11, 4, "g11c4_x_carbody_top_a", "CARBODY TOP AT A TRUCK, INCHES.", "in", g11c4},
    {12, 1, "g12c1_lading1_z_input", "Z INPUT, INCHES.", "in", lad_z_input<1>},
    {12, 2, "g12c2_lading1_z", "Z RESPONSE, INCHES.", "in", lad_z<1>},
    {12, 3, "g12c3_lading1_x_input", "X INPUT, INCHES.", "in", lad_x_input<1>},
    {12, 4, "g12c4_lading1_x", "X RESPONSE, INCHES.", "in", lad_x<1>},
    {13, 1, "g13c1_lading2_z_input", "Z INPUT, INCHES.", "in", lad_z_input<2>},
    {13, 2, "g13c2_lading2_z", "Z RESPONSE, INCHES.", "in", lad_z<2>},
    {13, 3, "g13c3_lading2_x_input", "X INPUT, INCHES.", "in", lad_x_input<2>},
    {13, 4, "g13c4_lading2_x", "X RESPONSE, INCHES.", "in", lad_x<2>},
    {14, 1, "g14c1_lading3_z_input", "Z INPUT, INCHES.", "in", lad_z_input<3>},
    {14, 2, "g14c2_lading3_z", "Z RESPONSE, INCHES.", "in", lad_z<3>},
    {14, 3, "g14c3_lading3_x_input", "X INPUT, INCHES.", "in", lad_x_input<3>},
    {14, 4, "g14c4_lading3_x", "X RESPONSE, INCHES.", "in", lad_x<3>},
    {15, 1, "g15c1_lading4_z_input", "Z INPUT, INCHES.", "in", lad_z_input<4>},
    {15, 2, "g15c2_lading4_z", "Z RESPONSE, INCHES.", "in", lad_z<4>},
    {15, 3, "g15c3_lading4_x_input", "X INPUT, INCHES.", "in", lad_x_input<4>},
    {15, 4, "g15c4_lading4_x", "X RESPONSE, INCHES.", "in", lad_x<4>},
}};

constexpr std::array<std::string_view, 15> titles{
    "VERTICAL (Z) INPUT MOTION",
    "LATERAL (X) INPUT MOTION",
    "ROLL MOTIONS",
    "WHEEL-RAIL FORCES, B TRUCK",
    "WHEEL-RAIL FORCES, A TRUCK",
    "VERTICAL (Z) ACCELERATION RESPONSES",
    "LATERAL (X) ACCELERATION RESPONSES",
    "Z ACCEL. AT CORNER OF LADING",
    "X ACCEL. AT CORNER OF LADING",
    "VERTICAL (Z) RESPONSES OF TRUCKS AND CARBODY",
    "LATERAL (X) MOTIONS OF CARBODY",
    "CG MOTIONS OF LADING NO 1.",
    "CG MOTIONS OF LADING NO 2.",
    "CG MOTIONS OF LADING NO 3.",
    "CG MOTIONS OF LADING NO 4.",
};

// ---- lading slots beyond the four of Table 4-5: two groups each (docs/vehicle.md) ----------

/// The channel functions of lading slot I (1-based): c.g. motions, then corner accelerations.
struct LadingFns {
  double (*f[6])(const Model&, const FrameView&);
};
template <std::size_t... I>
constexpr std::array<LadingFns, sizeof...(I)> make_lading_fns(std::index_sequence<I...>) {
  return {{LadingFns{{lad_z_input<I + 1>, lad_z<I + 1>, lad_x_input<I + 1>, lad_x<I + 1>, corner_z_acc<I + 1>,
                      corner_x_acc<I + 1>}}...}};
}
constexpr auto lading_fns = make_lading_fns(std::make_index_sequence<max_lading_slots>{});

}  // namespace

void fill_fratx1_channels(Fratx1Layout& t, int slots) {
  t.channels.assign(table_4.begin(), table_4.end());
  t.titles.assign(titles.begin(), titles.end());
  const auto keep = [&t](std::string s) -> std::string_view { return t.text.emplace_back(std::move(s)); };
  for (int i = 5; i <= slots; ++i) {
    const LadingFns& fn = lading_fns[static_cast<std::size_t>(i - 1)];
    const int g = fratx1_lading_group(i);
    t.titles.push_back(keep(fmt::format("CG MOTIONS OF LADING NO {}.", i)));
    t.titles.push_back(keep(fmt::format("ACCEL. AT CORNER OF LADING NO {}", i)));
    const auto add = [&](int group, int curve, std::string key, std::string title, std::string_view unit, int f) {
      t.channels.push_back({group, curve, keep(fmt::format("g{:02}c{}_{}", group, curve, key)), keep(std::move(title)),
                            unit, fn.f[f]});
    };
    add(g, 1, fmt::format("lading{}_z_input", i), "Z INPUT, INCHES.", "in", 0);
    add(g, 2, fmt::format("lading{}_z", i), "Z RESPONSE, INCHES.", "in", 1);
    add(g, 3, fmt::format("lading{}_x_input", i), "X INPUT, INCHES.", "in", 2);
    add(g, 4, fmt::format("lading{}_x", i), "X RESPONSE, INCHES.", "in", 3);
    add(g + 1, 1, fmt::format("z_acc_lading{}_corner", i), fmt::format("Z ACCEL. CORNER LADING NO {}, G'S", i), "g", 4);
    add(g + 1, 2, fmt::format("x_acc_lading{}_corner", i), fmt::format("X ACCEL. CORNER LADING NO {}, G'S", i), "g", 5);
  }
}

int fratx1_lading_group(int lading) { return lading <= 4 ? 11 + lading : 16 + 2 * (lading - 5); }

std::span<const Channel> fratx1_channels() { return table_4; }
std::span<const std::string_view> fratx1_group_titles() { return titles; }

}  // namespace frate::vehicles

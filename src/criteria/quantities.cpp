// The quantities a criterion may name, formed from one frame (FrameView) and the
// static wheel loads. Forces use the force table of model.hpp: F(k) is force[k-1];
// truck B owns springs 1-6, truck A springs 7-12 in both programs (Section 4.1,
// Table 4-2; Table 5-3): F1, F3 / F7, F9 are the left / right wheel-rail vertical
// forces and F2 / F8 the truck's lateral wheel-rail force, all lumped per truck.
// Accelerations come from the output channel table (channels.hpp), so the
// kinematics of each point are derived once.

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "frate/channels.hpp"
#include "frate/criteria.hpp"
#include "frate/model.hpp"
#include "frate/run.hpp"
#include "frate/vehicle.hpp"

namespace frate::criteria {

namespace {

// the largest L/V reported where the flanging side has unloaded (V -> 0)
constexpr double k_lv_cap = 10.0;

double F(const FrameView& f, int spring) { return f.force[static_cast<std::size_t>(spring - 1)]; }

const char* const k_side_names[4] = {"B_left", "B_right", "A_left", "A_right"};
const int k_side_springs[4] = {1, 3, 7, 9};

// a channel of the program's table as a quantity
void add_channel(std::vector<Quantity>& out, const Model& m, const std::string& family,
                 const std::string& instance, const char* channel, const std::string& how) {
  const Channel* ch = find_channel(m.input, channel);
  if (!ch) return;
  Quantity q;
  q.family = family;
  q.name = family + "." + instance;
  q.unit = std::string(ch->unit);
  q.how = fmt::format("{} (channel {}, {})", how, channel, ch->title);
  q.value = [ch](const Model& mm, const FrameView& f, const StaticLoads&) { return ch->value(mm, f); };
  out.push_back(std::move(q));
}

}  // namespace

std::vector<std::string> quantity_families() {
  return {"wheel_load_ratio",      "truck_side_load_ratio",     "truck_side_lv",
          "axle_lateral_ratio",    "carbody_roll",              "carbody_vertical_acc",
          "carbody_lateral_acc",   "truck_vertical_acc",        "truck_lateral_acc",
          "lading_corner_vertical_acc", "lading_corner_lateral_acc", "carbody_end_vertical_acc",
          "carbody_end_lateral_acc"};
}

StaticLoads static_loads(const Model& m) {
  const StaticFrame f = static_frame(m, static_equilibrium(m));
  StaticLoads out;
  for (int i = 0; i < 4; ++i) out.side[i] = f.force[static_cast<std::size_t>(k_side_springs[i] - 1)];
  return out;
}

std::vector<Quantity> quantities(const Model& m) {
  std::vector<Quantity> out;

  // vertical load per truck side over its static value
  for (const char* family : {"wheel_load_ratio", "truck_side_load_ratio"}) {
    for (int i = 0; i < 4; ++i) {
      const int k = k_side_springs[i];
      Quantity q;
      q.family = family;
      q.name = fmt::format("{}.{}", family, k_side_names[i]);
      q.unit = "-";
      q.how = std::string(family) == "wheel_load_ratio"
                  ? fmt::format("F{} / static F{}: the lumped side force shared equally by the truck's two "
                                "wheels on that side, so a wheel's ratio is the side's", k, k)
                  : fmt::format("F{} / static F{}", k, k);
      q.value = [i, k](const Model&, const FrameView& f, const StaticLoads& s) {
        return s.side[i] > 0.0 ? F(f, k) / s.side[i] : 0.0;
      };
      out.push_back(std::move(q));
    }
  }

  // truck-side L/V on the flanging side: F2 > 0 pushes the truck to +x (right), which
  // is the left rail's reaction on a left flange, so the left side carries it
  for (int t = 0; t < 2; ++t) {
    const int base = 6 * t;
    Quantity q;
    q.family = "truck_side_lv";
    q.name = fmt::format("truck_side_lv.{}", t == 0 ? "B" : "A");
    q.unit = "-";
    q.how = fmt::format("|F{}| / F{} when F{} > 0 (left flange), |F{}| / F{} otherwise: the whole lateral force "
                        "on the flanging side; capped at {:g} where that side unloads",
                        base + 2, base + 1, base + 2, base + 2, base + 3, k_lv_cap);
    q.value = [base, t](const Model&, const FrameView& f, const StaticLoads& s) {
      const double lat = F(f, base + 2);
      const double v = lat > 0.0 ? F(f, base + 1) : F(f, base + 3);
      const double v_static = lat > 0.0 ? s.side[2 * t] : s.side[2 * t + 1];
      const double floor = 1e-6 * std::max(1.0, v_static);
      if (v <= floor) return std::fabs(lat) > 0.0 ? k_lv_cap : 0.0;
      return std::min(k_lv_cap, std::fabs(lat) / v);
    };
    out.push_back(std::move(q));
  }

  // net axle lateral force over the static axle load: the truck's F2 shared by its two axles
  for (int t = 0; t < 2; ++t) {
    const int base = 6 * t;
    Quantity q;
    q.family = "axle_lateral_ratio";
    q.name = fmt::format("axle_lateral_ratio.{}", t == 0 ? "B" : "A");
    q.unit = "-";
    q.how = fmt::format("(|F{}| / 2) / ((static F{} + static F{}) / 2): the truck's lateral force shared "
                        "equally by its two axles, over the static axle load",
                        base + 2, base + 1, base + 3);
    q.value = [base, t](const Model&, const FrameView& f, const StaticLoads& s) {
      const double axle = 0.5 * (s.side[2 * t] + s.side[2 * t + 1]);
      return axle > 0.0 ? 0.5 * std::fabs(F(f, base + 2)) / axle : 0.0;
    };
    out.push_back(std::move(q));
  }

  // carbody roll, degrees
  {
    Quantity q;
    q.family = "carbody_roll";
    q.name = "carbody_roll.cg";
    q.unit = "deg";
    q.how = "PHI3, the carbody roll DOF (y[2*8+1] in FRATX1), times 180/pi";
    const int k = m.dof.phi_c;
    q.value = [k](const Model&, const FrameView& f, const StaticLoads&) {
      return f.y[static_cast<std::size_t>(Model::disp(k))] * 180.0 / std::numbers::pi;
    };
    out.push_back(std::move(q));
  }

  // accelerations at named points, from the vehicle's channel table
  for (const ChannelRole& r : m.vehicle->criteria_channels())
    if (r.lading <= m.n_lading)
      add_channel(out, m, std::string(r.family), std::string(r.where), std::string(r.channel).c_str(), std::string(r.how));

  // the car ends at floor level, from the vehicle's point kinematics (where it names them: a
  // vehicle leaves out an end its deck does not place): z̈ and ẍ over g, no gravity component
  const auto names = m.vehicle->point_names();
  for (int b = 0; b < 2; ++b) {
    const std::string_view point = b == 0 ? "carbody.floor_end.B" : "carbody.floor_end.A";
    if (std::find(names.begin(), names.end(), point) == names.end()) continue;
    for (int lateral = 0; lateral < 2; ++lateral) {
      Quantity q;
      q.family = lateral ? "carbody_end_lateral_acc" : "carbody_end_vertical_acc";
      q.name = fmt::format("{}.{}", q.family, b == 0 ? "B" : "A");
      q.unit = "g";
      q.how = fmt::format("{} acceleration of the carbody at its {} end (y = {}OR({})), floor level (44.0 in above the "
                          "rail, Section 7.1), on the centre line: {} of point {}, over g",
                          lateral ? "lateral" : "vertical", b == 0 ? "B" : "A", b == 0 ? "+" : "-", b + 1,
                          lateral ? "x''" : "z''", point);
      q.value = [point, lateral](const Model& mm, const FrameView& f, const StaticLoads&) {
        const PointMotion p = mm.vehicle->point_motion(mm, point, f);
        return (lateral ? p.xdd : p.zdd) / mm.g;
      };
      out.push_back(std::move(q));
    }
  }
  return out;
}

std::vector<Quantity> resolve_quantity(const Model& m, std::string_view name) {
  return resolve_quantity(m, name, name.starts_with("channel:") ? std::vector<Quantity>() : quantities(m));
}

std::vector<Quantity> resolve_quantity(const Model& m, std::string_view name, std::span<const Quantity> all) {
  std::vector<Quantity> out;
  if (name.starts_with("channel:")) {
    const std::string_view ch_name = name.substr(8);
    add_channel(out, m, "channel", std::string(ch_name), std::string(ch_name).c_str(), "output channel");
    return out;
  }
  for (const Quantity& q : all)
    if (q.family == name || q.name == name) out.push_back(q);
  return out;
}

}  // namespace frate::criteria

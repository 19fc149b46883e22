// A vehicle file with any number of ladings (docs/vehicle.md, "How many ladings"): a car
// with six, each lading's own frequencies over a heavy carbody (the closed form), its
// statics, its channels of ladings 5 and 6, and the limit and a missing key at file:line.

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "frate/channels.hpp"
#include "frate/compat.hpp"
#include "frate/criteria.hpp"
#include "frate/errors.hpp"
#include "frate/input.hpp"
#include "frate/linear_model.hpp"
#include "frate/listing.hpp"
#include "frate/model.hpp"
#include "frate/output.hpp"
#include "frate/run.hpp"
#include "frate/run_options.hpp"
#include "frate/vehicle.hpp"
#include "frate/vehicle_file.hpp"
#include "frate/vehicle_registry.hpp"
#include "support/command.hpp"
#include "support/errors.hpp"

namespace frate {
namespace {

const std::string boxcar_path = FRATE_SOURCE_DIR "/examples/vehicles/boxcar-fratx1.toml";
const std::string six_path = FRATE_SOURCE_DIR "/examples/vehicles/boxcar-six-ladings.toml";

/// Lading i (1-based) of the test car: its own mass and springs, so each has its own roots.
struct Lading {
  double m, inertia, kz, kx, kphi, y;
};
Lading lading(int i) {
  return {10.0 + i, 1.0e4 + 1.0e3 * i, 5.0e4 * (1.0 + 0.2 * i), 5.0e3 * (1.0 + 0.3 * i), 1.0e8 * (1.0 + 0.25 * i),
          250.0 - 100.0 * (i - 1)};
}

/// The boxcar file with its four ladings replaced by n of lading(i), undamped.
std::string car_with(int n) {
  std::string t = testing::slurp(boxcar_path);
  const auto from = t.find("[[lading]]"), to = t.find("[output]");
  std::string ladings;
  for (int i = 1; i <= n; ++i) {
    const Lading l = lading(i);
    ladings += fmt::format(
        "[[lading]]\nmass = {}\nroll_inertia = {}\ncg = {{ x = 0.0, y = {}, z = 31.42 }}\n"
        "vertical = {{ k = {} }}\nlateral = {{ k = {} }}\nroll = {{ k = {} }}\n\n",
        l.m, l.inertia, l.y, l.kz, l.kx, l.kphi);
  }
  t.replace(from, to - from, ladings);
  return t;
}

/// The same with a carbody a million times heavier and rigid (no torsion mode).
std::string heavy(std::string t) {
  for (const auto& [a, b] : std::vector<std::pair<std::string, std::string>>{
           {"mass = 297.41", "mass = 297.41e6"},
           {"roll_inertia = 5.208e5", "roll_inertia = 5.208e11"},
           {"pitch_inertia = 8.861e6", "pitch_inertia = 8.861e12"},
           {"yaw_inertia = 8.513e6", "yaw_inertia = 8.513e12"},
           {"[carbody.torsion]", "[torsion_removed]"}}) {
    const auto at = t.find(a);
    EXPECT_NE(at, std::string::npos) << a;
    t.replace(at, a.size(), b);
  }
  // the removed table's keys go with it
  const auto at = t.find("[torsion_removed]");
  t.erase(at, t.find("[trucks]") - at);
  return t;
}

TEST(VehicleLadings, SixLadingsEachGiveTheirOwnFrequenciesOverAHeavyCarbody) {
  const Input in = parse_vehicle_file(heavy(car_with(6)), "six.toml");
  const Model m = build_model(in, compat_profile(Fidelity::documented, in.program));
  ASSERT_EQ(m.n_lading, 6);
  ASSERT_EQ(m.n_dof, 12 + 3 * 6);
  const LinearModel lm = linearize(m);
  const auto modes = model_modes(lm);
  // over a carbody that hardly moves, each lading direction is its own oscillator:
  // f = sqrt(K/M)/2π (z, x on MLAD; roll on INLAD)
  for (int i = 1; i <= 6; ++i) {
    const Lading l = lading(i);
    const struct {
      std::string dof;
      double k, m;
    } cases[] = {{fmt::format("ZL{}", i), l.kz, l.m}, {fmt::format("XL{}", i), l.kx, l.m},
                 {fmt::format("PHIL{}", i), l.kphi, l.inertia}};
    for (const auto& c : cases) {
      const double f = std::sqrt(c.k / c.m) / (2.0 * std::numbers::pi);
      int found = 0;
      for (const auto& md : modes) {
        if (!md.oscillatory || lm.layout.names[static_cast<std::size_t>(md.reference_dof)] != c.dof) continue;
        ++found;
        EXPECT_NEAR(md.frequency_hz, f, 1e-6 * f) << c.dof;
      }
      EXPECT_EQ(found, 1) << c.dof;
    }
  }
}

TEST(VehicleLadings, SixLadingsStandInEquilibriumAndWeighOnTheTrucks) {
  const Input in = parse_vehicle_file(car_with(6), "six.toml");
  EXPECT_EQ(in.vehic.lading_slots(), 6);
  for (Fidelity fid : {Fidelity::documented, Fidelity::compat1981}) {
    const Model m = build_model(in, compat_profile(fid, in.program));
    double w = in.vehic.m[2] * m.g;
    for (int i = 1; i <= 6; ++i) w += lading(i).m * m.g;
    EXPECT_NEAR(m.vehicle->static_weight(m), w, 1e-12 * w);
    if (fid != Fidelity::documented) continue;
    // the static state is at rest: every acceleration vanishes, and the lading springs
    // carry each lading's weight
    const StaticFrame f = static_frame(m, static_equilibrium(m));
    for (int k = 0; k < m.n_dof; ++k)
      EXPECT_NEAR(f.ydot[static_cast<std::size_t>(2 * k)], 0.0, 1e-9 * m.g) << m.dof_names[static_cast<std::size_t>(k)];
    for (int i = 0; i < 6; ++i)
      EXPECT_NEAR(f.force[static_cast<std::size_t>(m.lading_force(i))], lading(i + 1).m * m.g, 1e-9 * w);
  }
}

TEST(VehicleLadings, ARunWritesTheChannelsOfLadingsFiveAndSix) {
  Input in = parse_vehicle_file(car_with(6), "six.toml");
  const auto channels = all_channels(in);
  ASSERT_EQ(channels.size(), 60u + 2 * 6);
  EXPECT_EQ(group_title(in, 16), "CG MOTIONS OF LADING NO 5.");
  EXPECT_EQ(group_title(in, 19), "ACCEL. AT CORNER OF LADING NO 6");
  const Channel* z6 = find_channel(in, "g18c2_lading6_z");
  ASSERT_NE(z6, nullptr);
  EXPECT_EQ(z6, find_channel(in, "18.2"));
  EXPECT_NE(find_channel(in, "g17c1_z_acc_lading5_corner"), nullptr);
  EXPECT_NE(find_channel(in, "g19c2_x_acc_lading6_corner"), nullptr);
  EXPECT_EQ(find_channel(vehicle_kind_id("VEHICLE"), "18.2"), nullptr);  // the kind's 4-lading template
  for (int& g : in.contrl.iplot) g = 1;
  const Model m = build_model(in, compat_profile(Fidelity::documented, in.program));
  EXPECT_EQ(m.vehicle->channels().size(), channels.size());
  const Results r = run(m, run_options(in));
  ASSERT_FALSE(r.failure.has_value());
  const TimeHistory th = tabulate(m, r, selected_channels(in));
  ASSERT_EQ(th.series.size(), channels.size());
  int seen = 0;
  for (const auto& s : th.series) {
    const std::string_view key = s.channel->key;
    if (key == "g18c2_lading6_z" || key == "g16c2_lading5_z" || key == "g17c1_z_acc_lading5_corner" ||
        key == "g19c2_x_acc_lading6_corner") {
      ++seen;
      EXPECT_GT(s.max - s.min, 1e-4) << key;  // the lading moves on the track input
    }
    if (key == "g18c2_lading6_z") {  // its response about its static deflection, below the carbody's
      EXPECT_LT(s.max, 0.0);
    }
  }
  EXPECT_EQ(seen, 4);
  // the criteria know lading 6's corner
  const auto roles = m.vehicle->criteria_channels();
  EXPECT_NE(std::find_if(roles.begin(), roles.end(),
                         [](const ChannelRole& c) { return c.where == "L6" && c.channel == "19.2" && c.lading == 6; }),
            roles.end());
  const auto q = criteria::resolve_quantity(m, "lading_corner_lateral_acc.L6");
  ASSERT_EQ(q.size(), 1u);
  EXPECT_EQ(q[0].unit, "g");
  // the named points
  const auto points = m.vehicle->point_names();
  EXPECT_NE(std::find(points.begin(), points.end(), "lading6.corner"), points.end());
}

TEST(VehicleLadings, TheExampleRunsFromTheCommand) {
  const testing::Outcome c = testing::frate("check " + six_path);
  EXPECT_EQ(c.status, 0) << c.output;
  EXPECT_NE(c.output.find("MLAD"), std::string::npos) << c.output;
  const testing::Outcome r = testing::frate("run --quiet " + six_path);
  EXPECT_EQ(r.status, 0) << r.output;
}

TEST(VehicleLadings, ALadingBeyondTheLimitOrWithoutAKeyIsToldAtItsTable) {
  const std::string t = car_with(max_lading_slots + 1);
  const auto at = t.rfind("[[lading]]");
  const int line = static_cast<int>(std::count(t.begin(), t.begin() + static_cast<std::ptrdiff_t>(at), '\n')) + 1;
  EXPECT_EQ(testing::error_of([&] { (void)parse_vehicle_file(t, "car.toml"); }),
            fmt::format("car.toml:{}:1: group lading[33]: lading 33 is one too many: a vehicle file carries at "
                        "most 32 ladings (docs/vehicle.md, \"How many ladings\")",
                        line));
  EXPECT_NO_THROW((void)parse_vehicle_file(car_with(max_lading_slots), "car.toml"));
  // lading 6 without its mass
  std::string u = car_with(6);
  const auto sixth = u.rfind("[[lading]]");
  const int line6 = static_cast<int>(std::count(u.begin(), u.begin() + static_cast<std::ptrdiff_t>(sixth), '\n')) + 1;
  u.erase(u.find("mass = ", sixth), u.find('\n', u.find("mass = ", sixth)) + 1 - u.find("mass = ", sixth));
  EXPECT_EQ(testing::error_of([&] { (void)parse_vehicle_file(u, "car.toml"); }),
            fmt::format("car.toml:{}:1: group lading[6], variable mass: missing required key mass", line6));
}

}  // namespace
}  // namespace frate

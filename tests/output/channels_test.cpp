// Output channels against independent computations from the stored state, and
// the CSV / JSON files against the print schedule.

#include <nlohmann/json.hpp>
#include <gtest/gtest.h>

#include "support/vehicles.hpp"

#include <cmath>
#include <set>
#include <fstream>
#include <sstream>

#include "frate/channels.hpp"
#include "frate/compat.hpp"
#include "frate/input.hpp"
#include "frate/model.hpp"
#include "frate/output.hpp"
#include "frate/run.hpp"
#include "frate/run_options.hpp"
#include "frate/vehicle_registry.hpp"

namespace {

// the built-in kinds, by name
const frate::Program X1 = frate::vehicle_kind_id("FRATX1");
const frate::Program F1 = frate::vehicle_kind_id("FRATF1");

struct ExampleRun {
  frate::Input input;
  frate::Model model;
  frate::Results results;
  frate::TimeHistory th;
};

// the FRATX1 example, shortened to 1.5 s with storage from 0.5 s
const ExampleRun& example() {
  static const ExampleRun run = [] {
    ExampleRun r;
    r.input = frate::read_input(FRATE_SOURCE_DIR "/examples/fradx1.nml", X1);
    r.input.contrl.startm = 0.5;
    r.input.contrl.stoptm = 1.5;
    r.input.contrl.iplot.assign(15, 1);  // every group
    r.model = frate::build_model(r.input, frate::compat_profile(frate::Fidelity::documented, r.input.program));
    frate::RunOptions opt = frate::run_options(r.input);
    opt.print_every_steps = frate::print_interval_steps(r.input);
    r.results = frate::run(r.model, opt);
    std::vector<const frate::Channel*> all;
    for (const frate::Channel& ch : frate::all_channels(X1)) all.push_back(&ch);
    r.th = frate::tabulate(r.model, r.results, all);
    return r;
  }();
  return run;
}

const frate::ChannelSeries& series(const ExampleRun& r, std::string_view key) {
  for (const auto& s : r.th.series)
    if (s.channel->key == key) return s;
  throw std::runtime_error("no channel " + std::string(key));
}

TEST(OutputChannels, Fratx1TableHasFifteenGroupsOfFour) {
  const auto chans = frate::all_channels(X1);
  ASSERT_EQ(chans.size(), 60u);
  std::set<std::string_view> keys;
  for (std::size_t i = 0; i < chans.size(); ++i) {
    EXPECT_EQ(chans[i].group, static_cast<int>(i / 4) + 1);
    EXPECT_EQ(chans[i].curve, static_cast<int>(i % 4) + 1);
    EXPECT_FALSE(frate::group_title(X1, chans[i].group).empty());
    keys.insert(chans[i].key);
  }
  EXPECT_EQ(keys.size(), 60u) << "channel keys must be unique";
  EXPECT_EQ(frate::find_channel(X1, "4.1")->key, "g04c1_wheel_b_left_vertical");
  EXPECT_EQ(frate::find_channel(X1, "g03c4_roll_carbody")->group, 3);
  EXPECT_EQ(frate::find_channel(X1, "16.1"), nullptr);
}

TEST(OutputChannels, Fratf1TableHasNineteenGroupsOfFour) {
  const auto chans = frate::all_channels(F1);
  ASSERT_EQ(chans.size(), 76u);  // Table 5-7: 19 groups; IPLOT(20) selects nothing
  std::set<std::string_view> keys;
  for (std::size_t i = 0; i < chans.size(); ++i) {
    EXPECT_EQ(chans[i].group, static_cast<int>(i / 4) + 1);
    EXPECT_EQ(chans[i].curve, static_cast<int>(i % 4) + 1);
    keys.insert(chans[i].key);
  }
  EXPECT_EQ(keys.size(), 76u);
  EXPECT_EQ(frate::group_title(F1, 9), "TRAILER VERTICAL MOTIONS");
  EXPECT_EQ(frate::find_channel(F1, "20.1"), nullptr);
}

TEST(OutputChannels, SelectedGroupsFollowIplot) {
  const frate::Input in = frate::read_input(FRATE_SOURCE_DIR "/examples/fradx1.nml", X1);
  const auto sel = frate::selected_channels(in);
  ASSERT_EQ(sel.size(), 28u);  // IPLOT = 1,2,3,4,0,0,0,0,9,0,11,12,0,0,0
  std::set<int> groups;
  for (const auto* c : sel) groups.insert(c->group);
  EXPECT_EQ(groups, (std::set<int>{1, 2, 3, 4, 9, 11, 12}));
}

TEST(OutputChannels, InputsAndForcesAreTheStoredOnes) {
  const ExampleRun& r = example();
  ASSERT_FALSE(r.results.history.empty());
  const auto& cl = series(r, "g01c2_crosslevel_input_b");
  const auto& f1 = series(r, "g04c1_wheel_b_left_vertical");
  const auto& m6 = series(r, "g04c4_centreplate_roll_moment_b_div25");
  const auto& roll = series(r, "g03c2_roll_truck_b");
  for (std::size_t i = 0; i < r.results.history.size(); ++i) {
    const frate::FrameView f = r.results.history[i];
    EXPECT_DOUBLE_EQ(cl.values[i], f.zi[2] - f.zi[0]);
    EXPECT_DOUBLE_EQ(f1.values[i], f.force[0]);
    EXPECT_DOUBLE_EQ(m6.values[i], f.force[5] / 25.0);
    EXPECT_DOUBLE_EQ(roll.values[i], f.y[frate::Model::disp(r.model.dof.phi_b)] * 180.0 / M_PI);
  }
}

TEST(OutputChannels, LadingCornerAccelerationFollowsRigidBodyKinematics) {
  const ExampleRun& r = example();
  const frate::Vehic& v = r.input.vehic;
  const auto& zc = series(r, "g08c2_z_acc_lading2_corner");
  const auto& xc = series(r, "g09c2_x_acc_lading2_corner");
  const int i = 1;  // lading 2
  double largest = 0.0;
  for (std::size_t n = 0; n < r.results.history.size(); ++n) {
    const frate::FrameView f = r.results.history[n];
    auto a = [&](int dof) { return f.ydot[frate::Model::vel(dof)]; };
    const double z = a(r.model.lading_z(i)) + v.bx * a(r.model.lading_phi(i)) + v.by * a(r.model.dof.theta);
    const double x = a(r.model.lading_x(i)) - v.bz * a(r.model.lading_phi(i)) + v.by * a(r.model.dof.alpha);
    EXPECT_NEAR(zc.values[n], z / r.model.g, 1e-12);
    EXPECT_NEAR(xc.values[n], x / r.model.g, 1e-12);
    largest = std::max(largest, std::abs(zc.values[n]));
  }
  EXPECT_GT(largest, 1e-4) << "the lading must move under the rectified-sine input";
}

TEST(OutputChannels, CarbodyTopAndBottomDifferByTheRollLever) {
  const ExampleRun& r = example();
  const auto& bottom = series(r, "g11c1_x_carbody_bottom_b");
  const auto& top = series(r, "g11c2_x_carbody_top_b");
  const double h = r.input.vehic.h;
  for (std::size_t n = 0; n < r.results.history.size(); ++n) {
    const frate::FrameView f = r.results.history[n];
    const double phi = f.y[frate::Model::disp(r.model.dof.phi_c)];
    const double eta = f.y[frate::Model::disp(r.model.dof.eta)];
    EXPECT_NEAR(bottom.values[n] - top.values[n], h * phi + 2.0 * frate::test::fratx1(r.model).mode().coef[12] * eta, 1e-9);
  }
}

TEST(OutputCsv, RowCountFollowsTheSchedule) {
  const ExampleRun& r = example();
  const int nprint = frate::print_interval_steps(r.input);
  EXPECT_EQ(nprint, 20);  // IPRINT = 2, FQ = .297: IFQ = 10
  const double dt = r.input.contrl.deltat;
  const long first = std::lround(std::ceil(r.input.contrl.startm / (nprint * dt) - 1e-9));
  const long last = std::lround(std::floor(r.input.contrl.stoptm / (nprint * dt) + 1e-9));
  const long expected = last - first + 1;  // 0.5 .. 1.5 s every 0.1 s: 11
  EXPECT_EQ(expected, 11);
  std::ostringstream csv;
  frate::write_csv(r.th, csv);
  std::istringstream in(csv.str());
  std::string line;
  long rows = -1;  // the header
  while (std::getline(in, line)) ++rows;
  EXPECT_EQ(rows, expected);
  EXPECT_EQ(csv.str().rfind("time_s,g01c1_vertical_input_b_left_in,", 0), 0u);
}

TEST(OutputJson, SummaryHasStatisticsOfEveryChannel) {
  const ExampleRun& r = example();
  const auto j = frate::summary_json(r.input, r.model.compat, r.results, r.th);
  EXPECT_EQ(j["program"], "FRATX1");
  ASSERT_EQ(j["channels"].size(), 60u);
  for (const auto& c : j["channels"]) {
    EXPECT_LE(c["min"].get<double>(), c["max"].get<double>());
    EXPECT_GE(c["rms"].get<double>(), 0.0);
    EXPECT_GE(c["t_peak_s"].get<double>(), 0.5 - 1e-9);
  }
  EXPECT_TRUE(j["failure"].is_null());
  EXPECT_TRUE(j["initial_deflections"].contains("Z(1)"));
}

}  // namespace

namespace {

TEST(OutputDocs, EveryChannelIsDocumented) {
  std::ifstream f(FRATE_SOURCE_DIR "/docs/outputs.md");
  std::stringstream ss;
  ss << f.rdbuf();
  const std::string doc = ss.str();
  for (frate::Program p : {X1, F1})
    for (const frate::Channel& ch : frate::all_channels(p))
      EXPECT_NE(doc.find("`" + std::string(ch.key) + "`"), std::string::npos) << ch.key << " is not in docs/outputs.md";
}

}  // namespace

namespace {

// FRATF1: flatcar and trailer points against the state, with the model's own tables
TEST(OutputChannels, Fratf1PointsFollowTheStateAndTheModeShapes) {
  frate::Input in = frate::read_input(FRATE_SOURCE_DIR "/examples/fradf1.nml", F1);
  in.contrl.startm = 0.2;
  in.contrl.stoptm = 0.6;
  in.contrl.iplot.assign(20, 1);
  const frate::Model m = frate::build_model(in, frate::compat_profile(frate::Fidelity::documented, in.program));
  frate::RunOptions opt = frate::run_options(in);
  opt.print_every_steps = 4;
  const frate::Results res = frate::run(m, opt);
  ASSERT_FALSE(res.history.empty());
  ASSERT_FALSE(res.failure.has_value());
  const auto* centre_left = frate::find_channel(F1, "7.3");
  const auto* trailer_b_hitch = frate::find_channel(F1, "9.1");
  const auto* roll_body_a = frate::find_channel(F1, "6.4");
  const auto* lading3_x = frate::find_channel(F1, "14.2");
  ASSERT_TRUE(centre_left && trailer_b_hitch && roll_body_a && lading3_x);
  double moved = 0.0;
  for (const frate::FrameView f : res.history) {
    auto d = [&](int k) { return f.y[frate::Model::disp(k)]; };
    double modal = 0.0;
    for (int mode = 0; mode < m.n_modes; ++mode) modal += in.modal.coef[24 + 46 * mode] * d(m.dof.eta + mode);
    const double z = d(m.dof.z_c) - in.vehic.r[8] / 2.0 * d(m.dof.phi_c) + modal;
    EXPECT_NEAR(centre_left->value(m, f), z, 1e-12);
    EXPECT_NEAR(trailer_b_hitch->value(m, f), d(m.dof.z_body[0]) + in.vehic.or_[6] * d(m.dof.pitch_body[0]), 1e-12);
    EXPECT_NEAR(roll_body_a->value(m, f), d(m.dof.phi_body[1]) * 180.0 / M_PI, 1e-9);
    EXPECT_NEAR(lading3_x->value(m, f), d(m.lading_x(2)), 1e-12);
    moved = std::max(moved, std::abs(modal));
  }
  EXPECT_GT(moved, 1e-3) << "the flexible modes must deflect the flatcar centre";
}

}  // namespace

namespace {

TEST(OutputSchedule, PulseFollowsItsOwnFrequency) {
  frate::Input in = frate::read_input(FRATE_SOURCE_DIR "/examples/fradx1.nml", X1);
  EXPECT_EQ(frate::print_interval_steps(in), 20);  // IPRINT 2 x IFQ 10 (16/.297 = 53.9 -> 10)
  in.excit.fq = 4.0;
  EXPECT_EQ(frate::print_interval_steps(in), 8);   // 16/4 = 4
  in.excit.recsin = in.excit.sinein = false;
  in.excit.pulse = true;
  in.excit.speed = 70.0;
  in.excit.pl = 20.0;                              // 3.5 Hz: int(16/3.5) = 4
  in.excit.fq = 0.1;                               // FQ means nothing for a pulse
  EXPECT_EQ(frate::print_interval_steps(in), 8);
  in.contrl.iprint = 0;                            // taken as 1
  EXPECT_EQ(frate::print_interval_steps(in), 4);
}

}  // namespace

// study.csv, study.json, metrics from a digest, result serialisation, progress.

#include <nlohmann/json.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>

#include "frate/errors.hpp"
#include "frate/sweep.hpp"

namespace frate {
namespace {

Study two_metric_study() {
  return parse_study(R"t(
design = "zip"
[variables]
speed_mph = [8, 8.5]
"K(4)" = [1e5, 0.1]
[[metric]]
channel = "3.4"
stat = "peak"
[[metric]]
kind = "min_wheel_load"
)t", "s.toml");
}

TEST(SweepOutputs, CsvRowsWithStatusAndQuotedMessages) {
  const Study s = two_metric_study();
  const auto cases = expand_cases(s);
  std::vector<CaseResult> results(2);
  results[0] = {1, CaseStatus::ok, "", {0.1 + 0.2, 1.0 / 3.0}};
  results[1] = {2, CaseStatus::blow_up, "numerical failure at t = 1.0000 s in Z3: \"NaN\", stop", {}};
  std::ostringstream out;
  const std::vector<MetricInfo> info{{"peak(3.4)", "peak of ROLL", "deg", "g03c4"}, {"min_wheel_load", "min", "-", ""}};
  write_study_csv(s, info, cases, results, out);
  EXPECT_EQ(out.str(),
            "case,speed_mph [mph],K(4) [lb/in or in.lb/rad],peak(3.4) [deg],min_wheel_load [-],status,message\n"
            "1,8,100000,0.30000000000000004,0.3333333333333333,ok,\n"
            "2,8.5,0.1,,,blow_up,\"numerical failure at t = 1.0000 s in Z3: \"\"NaN\"\", stop\"\n");
}

TEST(SweepOutputs, JsonHoldsTheResolvedStudy) {
  const Study s = two_metric_study();
  const auto cases = expand_cases(s);
  std::vector<CaseResult> results{{1, CaseStatus::ok, "", {1.0, 0.5}}, {2, CaseStatus::input_error, "bad", {}}};
  const std::vector<MetricInfo> info{{"peak(3.4)", "peak of ROLL", "deg", "g03c4"}, {"min_wheel_load", "min", "-", ""}};
  const auto j = study_json(s, "deck.nml", info, cases, results);
  EXPECT_EQ(j["design"], "zip");
  EXPECT_EQ(j["compat"], "documented");
  EXPECT_EQ(j["base_deck"], "deck.nml");
  EXPECT_EQ(j["variables"][0]["name"], "speed_mph");
  EXPECT_EQ(j["variables"][0]["values"][1], 8.5);
  EXPECT_EQ(j["track"]["joints"], "staggered");
  EXPECT_EQ(j["metrics"][0]["unit"], "deg");
  EXPECT_EQ(j["metrics"][0]["channel_key"], "g03c4");
  EXPECT_EQ(j["cases"].size(), 2u);
  EXPECT_EQ(j["status_count"]["ok"], 1);
  EXPECT_EQ(j["status_count"]["input_error"], 1);
  EXPECT_EQ(j["failed"][0]["id"], 2);
}

TEST(SweepMetrics, StatisticsOverTheHistory) {
  const Study s = parse_study(R"t(
[[metric]]
channel = "3.4"
stats = ["min", "max", "p2p", "rms", "peak"]
[[metric]]
kind = "separations"
[[metric]]
kind = "min_wheel_load"
[[metric]]
channel = "4.1"
stat = "max"
)t", "m.toml");
  RunDigest d;
  d.channel_values = {{-3.0, 1.0, 2.0, -1.0}, {}};
  d.separations = 7;
  d.wheel_static = {40000.0, 40000.0, 0.0};
  d.wheel_loads = {{40000.0, 30000.0}, {50000.0, 10000.0}, {-5.0, -5.0}};  // a zero static is skipped
  const auto m = compute_metrics(s, d);
  ASSERT_EQ(m.size(), 8u);
  EXPECT_DOUBLE_EQ(m[0], -3.0);
  EXPECT_DOUBLE_EQ(m[1], 2.0);
  EXPECT_DOUBLE_EQ(m[2], 5.0);
  EXPECT_DOUBLE_EQ(m[3], std::sqrt((9.0 + 1.0 + 4.0 + 1.0) / 4.0));
  EXPECT_DOUBLE_EQ(m[4], 3.0);
  EXPECT_DOUBLE_EQ(m[5], 7.0);
  EXPECT_DOUBLE_EQ(m[6], 0.25);
  EXPECT_TRUE(std::isnan(m[7]));  // no frames
}

TEST(SweepMpi, ResultsRoundTripThroughBytes) {
  std::vector<CaseResult> r{{3, CaseStatus::ok, "", {1.5, -0.0, std::numeric_limits<double>::quiet_NaN(), 1e-310}},
                            {9, CaseStatus::blow_up, std::string("a\0b,\"c\"", 7), {}}};
  const auto back = deserialize_results(serialize_results(r));
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].id, 3);
  EXPECT_EQ(back[0].metrics[0], 1.5);
  EXPECT_TRUE(std::signbit(back[0].metrics[1]));
  EXPECT_TRUE(std::isnan(back[0].metrics[2]));
  EXPECT_EQ(back[0].metrics[3], 1e-310);
  EXPECT_EQ(back[1].status, CaseStatus::blow_up);
  EXPECT_EQ(back[1].message, r[1].message);
  EXPECT_THROW(deserialize_results(serialize_results(r).substr(0, 20)), Error);
}

TEST(SweepProgress, Format) {
  EXPECT_EQ(format_progress(0, 45, 0.0), "0/45 cases");
  EXPECT_EQ(format_progress(9, 45, 3.0), "9/45 cases, 3 cases/s, ETA 12 s");
  EXPECT_EQ(format_progress(100, 1000, 4.0), "100/1000 cases, 25 cases/s, ETA 36 s");
  EXPECT_EQ(format_progress(1, 10000, 2.0), "1/10000 cases, 0.5 cases/s, ETA 5:33:18 h");
  EXPECT_EQ(format_progress(45, 45, 90.0), "45/45 cases, 0.5 cases/s, 1:30 min");
}

TEST(SweepProgress, TerminalRedrawsInPlace) {
  std::ostringstream out;
  ProgressMeter m(out, true, 10);
  m.update(1, 1.0);
  m.update(2, 2.0);
  m.finish(10, 5.0);
  EXPECT_EQ(out.str(),
            "\r1/10 cases, 1 cases/s, ETA 9 s\x1b[K"
            "\r2/10 cases, 1 cases/s, ETA 8 s\x1b[K"
            "\r10/10 cases, 2 cases/s, 5 s\x1b[K\n");
}

TEST(SweepProgress, PipeGetsOccasionalLines) {
  std::ostringstream out;
  ProgressMeter m(out, false, 100);
  for (int d = 0; d < 100; ++d) m.update(d, d * 0.1);
  m.finish(100, 10.0);
  std::size_t lines = 0;
  for (char c : out.str()) lines += c == '\n';
  EXPECT_EQ(lines, 10u);  // 9 tenths and the end
  EXPECT_EQ(out.str().find('\r'), std::string::npos);
}

}  // namespace
}  // namespace frate

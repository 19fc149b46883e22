// Studies through the real engine: the FRATX1 example deck.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "frate/errors.hpp"
#include "frate/sweep.hpp"
#include "frate/variables.hpp"

namespace frate {
namespace {

const std::string k_deck = std::string(FRATE_SOURCE_DIR) + "/examples/fradx1.nml";

Study speed_study(const std::string& extra = "") {
  return parse_study(extra + R"t(
[set]
STARTM = 1.0
STOPTM = 2.0
DEBUG = false
[track]
joints = "staggered"
[variables]
speed_mph = [14, 16, 18]
[[metric]]
channel = "3.4"
stats = ["peak", "rms"]
[[metric]]
channel = "g04c1_wheel_b_left_vertical"
stat = "min"
[[metric]]
kind = "separations"
[[metric]]
kind = "min_wheel_load"
)t", "speed.toml");
}

TEST(SweepEngine, CaseInputAppliesSettingsValuesAndTrack) {
  const Input base = read_input(k_deck);
  const Study s = speed_study();
  const Input in = case_input(base, s, expand_cases(s)[1]);  // 16 mph
  EXPECT_DOUBLE_EQ(in.contrl.stoptm, 2.0);
  EXPECT_FALSE(in.contrl.debug);
  EXPECT_TRUE(in.excit.recsin);
  EXPECT_NEAR(in.excit.fq, 0.3009, 1e-4);  // the deck has 0.297
  EXPECT_NEAR(in.excit.phas[3], 186.9, 0.05);
  EXPECT_NEAR(in.excit.phas[5], 276.9, 0.05);
  EXPECT_NEAR(get_variable(in, "PHAS(4)"), 186.9, 0.05);
}

TEST(SweepEngine, ResultsDoNotDependOnTheWorkerCount) {
  const Input base = read_input(k_deck);
  const Study s = speed_study();
  const auto cases = expand_cases(s);
  const CaseRunner runner = make_case_runner(base, s);
  const auto one = run_cases(cases, runner, 1);
  const auto three = run_cases(cases, runner, 3);
  ASSERT_EQ(one.size(), 3u);
  for (std::size_t i = 0; i < one.size(); ++i) {
    ASSERT_EQ(one[i].status, CaseStatus::ok) << one[i].message;
    EXPECT_EQ(one[i].metrics, three[i].metrics);
    ASSERT_EQ(one[i].metrics.size(), 5u);
    EXPECT_GT(one[i].metrics[0], 0.0);                  // peak roll, deg
    EXPECT_LE(one[i].metrics[1], one[i].metrics[0]);    // rms <= peak
    EXPECT_GT(one[i].metrics[4], 0.0);                  // wheel load fraction
    EXPECT_LT(one[i].metrics[4], 1.0);
  }
}

TEST(SweepEngine, NoExcitationKeepsTheStaticWheelLoad) {
  const Input base = read_input(k_deck);
  const Study s = parse_study(R"t(
[set]
STARTM = 0.5
STOPTM = 1.0
DEBUG = false
"AMP(1)" = 0
"AMP(3)" = 0
"AMP(4)" = 0
"AMP(6)" = 0
[[metric]]
kind = "min_wheel_load"
[[metric]]
channel = "4.1"
stat = "max"
)t", "static.toml");
  const auto r = run_cases(expand_cases(s), make_case_runner(base, s), 1);
  ASSERT_EQ(r[0].status, CaseStatus::ok) << r[0].message;
  EXPECT_NEAR(r[0].metrics[0], 1.0, 1e-3);
  EXPECT_NEAR(r[0].metrics[1], 40500.0, 50.0);  // (F4s + M1 g)/2 = (72400 + 22.28*386)/2
}

TEST(SweepEngine, UnstableCaseIsRecordedAndTheSweepGoesOn) {
  const Input base = read_input(k_deck);
  const Study s = read_study(std::string(FRATE_SOURCE_DIR) + "/tests/sweep/unstable_study.toml");
  const auto r = run_cases(expand_cases(s), make_case_runner(base, s), 2);
  ASSERT_EQ(r.size(), 4u);
  EXPECT_EQ(r[0].status, CaseStatus::ok) << r[0].message;
  EXPECT_EQ(r[1].status, CaseStatus::blow_up);
  EXPECT_NE(r[1].message.find("blew up"), std::string::npos) << r[1].message;
  EXPECT_EQ(r[2].status, CaseStatus::input_error);
  EXPECT_NE(r[2].message.find("DELTAT"), std::string::npos) << r[2].message;
  EXPECT_EQ(r[3].status, CaseStatus::ok) << r[3].message;
}

TEST(SweepEngine, StudyNamesAreCheckedAgainstTheDeckFirst) {
  const Input base = read_input(k_deck);
  auto msg = [&](const std::string& text) {
    try {
      (void)make_case_runner(base, parse_study(text, "bad.toml"));
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(msg("[variables]\nFFSX = [1]\n[[metric]]\nkind = \"separations\"\n").find("bad.toml"), std::string::npos);
  EXPECT_NE(msg("[variables]\n\"K(13)\" = [1]\n[[metric]]\nkind = \"separations\"\n").find("K(13)"), std::string::npos);
  EXPECT_NE(msg("[[metric]]\nchannel = \"3.9\"\nstat = \"max\"\n").find("no such FRATX1 channel"), std::string::npos);
  EXPECT_NE(msg("[track]\nspeed_mph = 16\n[variables]\nFQ = [1]\n[[metric]]\nkind = \"separations\"\n")
                .find("vary speed_mph instead"),
            std::string::npos);
}

TEST(SweepEngine, CompatModeIsApplied) {
  const Input base = read_input(k_deck);
  const Study doc = speed_study();
  const Study old = speed_study("compat = \"1981\"\n");
  ASSERT_EQ(old.fidelity, Fidelity::compat1981);
  const auto c = expand_cases(doc);
  const auto a = run_cases(c, make_case_runner(base, doc), 2);
  const auto b = run_cases(c, make_case_runner(base, old), 2);
  ASSERT_EQ(a[0].status, CaseStatus::ok);
  ASSERT_EQ(b[0].status, CaseStatus::ok);
  EXPECT_NE(a[0].metrics, b[0].metrics);
}

}  // namespace
}  // namespace frate

// The study file and its designs.

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "frate/errors.hpp"
#include "frate/sweep.hpp"
#include "support/study.hpp"

namespace frate {
namespace {

using frate::testing::study_error;

TEST(SweepRange, InclusiveAndExact) {
  const auto v = parse_range("8:30:0.5");
  ASSERT_EQ(v.size(), 45u);
  EXPECT_DOUBLE_EQ(v.front(), 8.0);
  EXPECT_DOUBLE_EQ(v[1], 8.5);
  EXPECT_DOUBLE_EQ(v.back(), 30.0);
  const auto w = parse_range("0:1:0.1");  // round-off in 0.1 steps
  ASSERT_EQ(w.size(), 11u);
  EXPECT_DOUBLE_EQ(w.back(), 1.0);
  EXPECT_DOUBLE_EQ(w[3], 3 * 0.1);
  const auto d = parse_range("10:4:-3");
  EXPECT_EQ(d, (std::vector<double>{10.0, 7.0, 4.0}));
  EXPECT_EQ(parse_range("1:2.5:1"), (std::vector<double>{1.0, 2.0}));  // stop off the grid
  EXPECT_EQ(parse_range(" 5 : 5 : 1 "), (std::vector<double>{5.0}));
}

TEST(SweepRange, Errors) {
  EXPECT_THROW(parse_range("1:2"), InputError);
  EXPECT_THROW(parse_range("1:2:0"), InputError);
  EXPECT_THROW(parse_range("1:2:-1"), InputError);
  EXPECT_THROW(parse_range("a:2:1"), InputError);
  EXPECT_THROW(parse_range("0:1e9:1e-3"), InputError);
}

const char* k_grid = R"t(
title = "two-way"
compat = "1981"
[set]
STOPTM = 12.0
DEBUG = false
[variables]
FFSB = [1000, "2000:3000:1000"]
"K(4)" = "4e4:5e4:5e3"
[[metric]]
channel = "3.4"
stats = ["peak", "p2p"]
[[metric]]
kind = "separations"
)t";

TEST(SweepStudy, GridParsesInFileOrder) {
  const Study s = parse_study(k_grid, "g.toml");
  EXPECT_EQ(s.title, "two-way");
  EXPECT_EQ(s.fidelity, Fidelity::compat1981);
  EXPECT_EQ(s.design, Design::grid);
  ASSERT_EQ(s.variables.size(), 2u);
  EXPECT_EQ(s.variables[0].name, "FFSB");  // file order, not toml++'s sorted order
  EXPECT_EQ(s.variables[0].values, (std::vector<double>{1000, 2000, 3000}));
  EXPECT_EQ(s.variables[1].name, "K(4)");
  EXPECT_EQ(s.variables[1].values.size(), 3u);
  ASSERT_EQ(s.settings.size(), 2u);
  EXPECT_EQ(s.settings[0].name, "STOPTM");
  EXPECT_EQ(s.settings[1].name, "DEBUG");
  EXPECT_EQ(s.settings[1].value, 0.0);
  ASSERT_EQ(s.metrics.size(), 3u);
  EXPECT_EQ(s.metrics[0].name(), "peak(3.4)");
  EXPECT_EQ(s.metrics[1].name(), "p2p(3.4)");
  EXPECT_EQ(s.metrics[2].name(), "separations");
  EXPECT_FALSE(s.track);
}

TEST(SweepStudy, GridIsTheCartesianProductFirstSlowest) {
  const Study s = parse_study(k_grid, "g.toml");
  const auto cases = expand_cases(s);
  ASSERT_EQ(cases.size(), 9u);
  EXPECT_EQ(cases[0].id, 1);
  EXPECT_EQ(cases[0].values, (std::vector<double>{1000, 4e4}));
  EXPECT_EQ(cases[1].values, (std::vector<double>{1000, 4.5e4}));
  EXPECT_EQ(cases[3].values, (std::vector<double>{2000, 4e4}));
  EXPECT_EQ(cases[8].values, (std::vector<double>{3000, 5e4}));
  EXPECT_EQ(cases[8].id, 9);
}

TEST(SweepStudy, Zip) {
  const Study s = parse_study(R"t(
design = "zip"
[variables]
FFSB = [1000, 2000, 3000]
FFSA = "1000:3000:1000"
[[metric]]
kind = "min_wheel_load"
)t", "z.toml");
  const auto cases = expand_cases(s);
  ASSERT_EQ(cases.size(), 3u);
  EXPECT_EQ(cases[2].values, (std::vector<double>{3000, 3000}));
  EXPECT_TRUE(is_one_dimensional(s));

  const Study bad = parse_study(R"t(
design = "zip"
[variables]
FFSB = [1000, 2000, 3000]
FFSA = [1, 2]
[[metric]]
kind = "separations"
)t", "z.toml");
  EXPECT_THROW(expand_cases(bad), InputError);
}

const char* k_random = R"t(
design = "random"
samples = 1000
seed = 42
[variables]
FFSB = { uniform = [1000, 3000] }
"K(4)" = { normal = [4.8e4, 2e3] }
[[metric]]
channel = "4.1"
stat = "min"
)t";

TEST(SweepStudy, RandomIsSeededAndDeterministic) {
  const Study s = parse_study(k_random, "r.toml");
  const auto a = expand_cases(s);
  const auto b = expand_cases(s);
  ASSERT_EQ(a.size(), 1000u);
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].values, b[i].values);
  double mu = 0.0, lo = 1e300, hi = -1e300, m2 = 0.0;
  for (const auto& c : a) {
    lo = std::min(lo, c.values[0]);
    hi = std::max(hi, c.values[0]);
    mu += c.values[1];
  }
  mu /= 1000.0;
  for (const auto& c : a) m2 += (c.values[1] - mu) * (c.values[1] - mu);
  const double sd = std::sqrt(m2 / 999.0);
  EXPECT_GE(lo, 1000.0);
  EXPECT_LT(hi, 3000.0);
  EXPECT_NEAR(mu, 4.8e4, 4 * 2e3 / std::sqrt(1000.0));
  EXPECT_NEAR(sd, 2e3, 200.0);

  Study other = s;
  other.seed = 43;
  EXPECT_NE(expand_cases(other)[0].values, a[0].values);
  EXPECT_FALSE(is_one_dimensional(s));
}

TEST(SweepStudy, SplitMixReferenceValues) {
  // splitmix64 from seed 0, the published reference sequence (Vigna)
  SplitMix64 g(0);
  EXPECT_EQ(g.next(), 0xE220A8397B1DCDAFULL);
  EXPECT_EQ(g.next(), 0x6E789E6AA1B965F4ULL);
  EXPECT_EQ(g.next(), 0x06C45D188009454FULL);
  SplitMix64 u(7);
  for (int i = 0; i < 1000; ++i) {
    const double x = u.uniform01();
    ASSERT_GE(x, 0.0);
    ASSERT_LT(x, 1.0);
  }
}

TEST(SweepStudy, TrackImpliedBySpeedVariable) {
  const Study s = parse_study(R"t(
[variables]
speed_mph = "8:30:0.5"
[[metric]]
channel = "3.4"
stat = "peak"
)t", "t.toml");
  ASSERT_TRUE(s.track);
  EXPECT_EQ(s.track->joints, Joints::staggered);
  EXPECT_DOUBLE_EQ(s.track->rail_length_ft, 39.0);
  EXPECT_TRUE(s.variables[0].is_track());
  EXPECT_EQ(expand_cases(s).size(), 45u);
  EXPECT_TRUE(is_one_dimensional(s));
}

TEST(SweepStudy, TrackTable) {
  const Study s = parse_study(R"t(
[track]
speed_mph = 16
joints = "square"
rail_length_ft = 33
[variables]
FFSB = [1000]
[[metric]]
kind = "separations"
)t", "t.toml");
  ASSERT_TRUE(s.track);
  EXPECT_EQ(s.track->joints, Joints::square);
  EXPECT_DOUBLE_EQ(s.track->speed_mph, 16.0);
  EXPECT_DOUBLE_EQ(s.track->rail_length_ft, 33.0);
}

TEST(SweepStudy, ErrorsNameFileLineAndKey) {
  EXPECT_EQ(study_error("design = \"latin\"\n"),
            "s.toml:1:10: variable design: \"latin\": expected grid, zip, random, monte_carlo or continuation");
  EXPECT_NE(study_error("[variables]\nFFSB = \"1:2:0\"\n[[metric]]\nkind=\"separations\"\n").find("s.toml:2:8: group variables, variable FFSB: range"),
            std::string::npos);
  EXPECT_NE(study_error("[[metric]]\nchannel = \"3.4\"\nstat = \"median\"\n").find("unknown statistic \"median\""),
            std::string::npos);
  EXPECT_NE(study_error("[variables]\nFFSB = [1]\n").find("records no metric"), std::string::npos);
  EXPECT_NE(study_error("speed = 3\n").find("unknown key"), std::string::npos);
  EXPECT_NE(study_error("[variables]\nFFSB = { uniform = [1, 2] }\n[[metric]]\nkind=\"separations\"\n")
                .find("needs design = \"random\""),
            std::string::npos);
  EXPECT_NE(study_error("[track]\njoints = \"square\"\n[[metric]]\nkind=\"separations\"\n").find("speed_mph"),
            std::string::npos);
  EXPECT_NE(study_error("x = = 1\n").find("s.toml:1:"), std::string::npos);  // toml++ syntax error
  EXPECT_NE(study_error("[set]\nFFSB = 1\n[variables]\nFFSB = [1]\n[[metric]]\nkind=\"separations\"\n")
                .find("both set and varied"),
            std::string::npos);
}

TEST(SweepStudy, NoVariablesIsOneCase) {
  const Study s = parse_study("[[metric]]\nkind = \"separations\"\n", "n.toml");
  const auto cases = expand_cases(s);
  ASSERT_EQ(cases.size(), 1u);
  EXPECT_TRUE(cases[0].values.empty());
}

}  // namespace
}  // namespace frate

namespace {

// toml++ 3.3 reaches an unreachable branch on some non-ASCII whitespace (fuzz_study found
// it): study files are read as ASCII, and the first other byte is named by line and column
TEST(StudyFile, ANonAsciiByteIsAnErrorAtItsLineAndColumn) {
  try {
    (void)frate::parse_study("[set]\nSTOPTM = 1.0\n# speed \xe1\x9a\x80 note\n", "s.toml");
    FAIL() << "expected an InputError";
  } catch (const frate::InputError& e) {
    EXPECT_STREQ(e.what(), "s.toml:3:9: byte 0xE1 is not ASCII text: study and criteria files are read as ASCII");
  }
}

// toml++ 3.3 asserts on a table header that starts with another character and reports it
// as an error after the assertion (fuzz_study found it): the error, in every build
TEST(StudyFile, ATableHeaderThatIsNoKeyIsAnError) {
  try {
    (void)frate::parse_study("title = \"x\"\n[`set]\nSTOPTM = 12.0\n", "s.toml");
    FAIL() << "expected an InputError";
  } catch (const frate::InputError& e) {
    EXPECT_STREQ(e.what(),
                 "s.toml:2:2: Error while parsing key: expected bare key starting character or string delimiter, saw '`'");
  }
}

}  // namespace

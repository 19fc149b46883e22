// frate regime spiral and curving (frate/regime.hpp, docs/curving.md §5).

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "frate/input.hpp"
#include "frate/regime.hpp"
#include "model/fixtures.hpp"
#include "support/command.hpp"

namespace frate {
namespace {

namespace fs = std::filesystem;

TEST(CurveRegimes, EachSpeedRunsTheRouteWithoutTheDecksRailInput) {
  RegimeSpec spec;
  spec.regime = Regime::spiral;
  const Input in = regime_input(testing::fratx1_example(), spec, 30.0);
  EXPECT_FALSE(in.excit.recsin);
  EXPECT_FALSE(in.excit.sinein);
  EXPECT_TRUE(in.excit.track.empty());
  EXPECT_DOUBLE_EQ(in.excit.tspeed, 30.0);
  // 100 + 300 + 500 + 300 + 100 ft, less one tangent, at 44 ft/s
  EXPECT_NEAR(in.contrl.stoptm, 1200.0 / 44.0, 1e-12);
  const Alignment a = regime_alignment(spec);
  EXPECT_DOUBLE_EQ(a.length_ft(), 1300.0);
  EXPECT_NEAR(a.at(650.0).cant_in, 4.0, 1e-12);
}

TEST(CurveRegimes, CurvingSpeedsAreTheCurvesAtEachDeficiency) {
  RegimeSpec spec;
  spec.regime = Regime::curving;
  spec.deficiencies_in = {0.0, 3.0};
  const std::vector<double> v = curving_regime_speeds(spec);
  ASSERT_EQ(v.size(), 2u);
  for (std::size_t i = 0; i < v.size(); ++i)
    EXPECT_NEAR(curving::cant_deficiency_in(v[i] * curving::ft_per_s_per_mph, spec.radius_ft, spec.cant_in),
                spec.deficiencies_in[i], 1e-9);
  spec.deficiencies_in = {-5.0};
  EXPECT_THROW((void)curving_regime_speeds(spec), InputError);
}

TEST(CurveRegimes, TheCommandWritesTheRegimeReport) {
  const fs::path dir = fs::temp_directory_path() / "frate_regime_spiral_test";
  fs::remove_all(dir);
  testing::Outcome o = testing::frate("regime spiral " FRATE_SOURCE_DIR "/examples/fradx1.nml --speeds 20:30:10 --no-plots "
                                      "--quiet --out " + dir.string());
  ASSERT_EQ(o.status, 0) << o.output;
  const std::string md = testing::slurp(dir / "report.md");
  EXPECT_NE(md.find("# spiral regime"), std::string::npos) << md;
  EXPECT_NE(md.find("300 ft spiral, a right-hand curve of R = 1146.28 ft"), std::string::npos) << md;
  const std::string csv = testing::slurp(dir / "regime.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 3) << csv;
  EXPECT_EQ(csv.find("failed"), std::string::npos) << csv;
  fs::remove_all(dir);
  o = testing::frate("regime curving " FRATE_SOURCE_DIR "/examples/fradx1.nml --deficiencies 0:3:3 --spiral-ft 150 "
                     "--no-plots --quiet --out " + dir.string());
  ASSERT_EQ(o.status, 0) << o.output;
  EXPECT_NE(testing::slurp(dir / "report.md").find("cant deficiencies 0 to 3 in"), std::string::npos);
  fs::remove_all(dir);
  o = testing::frate("regime spiral " FRATE_SOURCE_DIR "/examples/fradx1.nml --cant-in 70 --out " + dir.string());
  EXPECT_EQ(o.status, 2) << o.output;
  EXPECT_FALSE(fs::exists(dir));
}

}  // namespace
}  // namespace frate

// A study on a track geometry file: [track] file = "..." with speed_mph, against the same
// study on the jointed-track RECSIN (docs/sweep.md).

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include <fmt/format.h>
#include <unistd.h>

#include "frate/errors.hpp"
#include "frate/sweep.hpp"
#include "support/errors.hpp"

namespace frate {
namespace {

const std::string k_deck = std::string(FRATE_SOURCE_DIR) + "/examples/fradx1.nml";

using frate::testing::error_of;

struct TempDir {
  std::filesystem::path path =
      std::filesystem::temp_directory_path() / fmt::format("frate_sweep_track_file_{}", ::getpid());
  TempDir() { std::filesystem::create_directories(path); }
  ~TempDir() { std::filesystem::remove_all(path); }
};

// the FRATX1 example's jointed track (staggered, 39 ft, DIN = 0.5 in) every 1 ft, as
// RECSIN makes it with the A truck leading: DIN·(|sin(πs/Lr)| − 1/2) per rail
void write_jointed(const std::filesystem::path& p, double length_ft) {
  const double pi = 3.141592653589793;
  std::ofstream f(p);
  f << "distance_ft,left_vertical_in,right_vertical_in,left_alignment_in,right_alignment_in\n";
  for (int i = 0; i <= static_cast<int>(length_ft); ++i) {
    const double x = pi * i / 39.0;
    f << fmt::format("{},{:.10f},{:.10f},0,0\n", i, 0.5 * (std::fabs(std::sin(x)) - 0.5),
                     0.5 * (std::fabs(std::sin(x + pi / 2)) - 0.5));
  }
}

const char* k_metrics = R"t(
[[metric]]
channel = "3.4"
stats = ["peak", "rms"]
[[metric]]
kind = "min_wheel_load"
)t";

TEST(SweepTrackFile, AStudyOnAGeometryFileRunsAsTheJointedTrackStudy) {
  const TempDir dir;
  write_jointed(dir.path / "jointed.csv", 700.0);
  const std::string vars = "[set]\nSTOPTM = 19.0\nDEBUG = false\nBFRONT = false\n[variables]\nspeed_mph = [14, 16]\n";
  const Study recsin = parse_study(vars + "[track]\njoints = \"staggered\"\n" + k_metrics, "recsin.toml");
  const Study file = parse_study(vars + "[track]\nfile = \"jointed.csv\"\n" + k_metrics,
                                 (dir.path / "file.toml").string());
  EXPECT_EQ(file.track_file, (dir.path / "jointed.csv").lexically_normal().string());
  const Input base = read_input(k_deck);
  // each case runs the file at its speed, instead of RECSIN
  const Input in = case_input(base, file, expand_cases(file)[1]);
  EXPECT_EQ(in.excit.track, file.track_file);
  EXPECT_EQ(in.excit.tspeed, 16.0);
  const auto a = run_cases(expand_cases(recsin), make_case_runner(base, recsin), 2);
  const auto b = run_cases(expand_cases(file), make_case_runner(base, file), 2);
  ASSERT_EQ(a.size(), 2u);
  ASSERT_EQ(b.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    ASSERT_EQ(a[i].status, CaseStatus::ok) << a[i].message;
    ASSERT_EQ(b[i].status, CaseStatus::ok) << b[i].message;
    ASSERT_EQ(a[i].metrics.size(), 3u);
    for (std::size_t m = 0; m < 3; ++m) EXPECT_NEAR(b[i].metrics[m], a[i].metrics[m], 0.005 * std::fabs(a[i].metrics[m])) << i << " " << m;
  }
  // the speeds differ: the metrics too
  EXPECT_GT(std::fabs(a[0].metrics[0] - a[1].metrics[0]), 0.01 * std::fabs(a[1].metrics[0]));
}

TEST(SweepTrackFile, AFileBringsItsOwnJoints) {
  EXPECT_EQ(error_of([] { parse_study("[track]\nfile = \"r.csv\"\nspeed_mph = 40\nrail_length_ft = 39\n", "s.toml"); }),
            "s.toml:4:18: group track, variable rail_length_ft: a track file brings its own joints: rail_length_ft "
            "and joints are for the jointed-track RECSIN (docs/sweep.md)");
  EXPECT_EQ(error_of([] {
              parse_study("[track]\nfile = \"r.csv\"\n[variables]\nspeed_mph = [30, 40]\nrail_length_ft = [39, 78]\n",
                          "s.toml");
            }),
            "s.toml: group variables, variable rail_length_ft: a track file brings its own joints: rail_length_ft "
            "cannot vary with [track] file");
  EXPECT_EQ(error_of([] { parse_study("[track]\nfile = \"r.csv\"\n", "s.toml"); }),
            "s.toml: group track, variable speed_mph: the track needs speed_mph, in [track] or in [variables]");
  const Study s = parse_study(std::string("[track]\nfile = \"r.csv\"\nspeed_mph = 40\n[variables]\nTSPEED = [1, 2]\n") +
                                  k_metrics,
                              "s.toml");
  EXPECT_EQ(error_of([&] { make_case_runner(read_input(k_deck), s); }),
            "s.toml: group variables, variable TSPEED: the [track] file sets TRACK, TSPEED and TWBASE; vary speed_mph "
            "instead");
}

}  // namespace
}  // namespace frate

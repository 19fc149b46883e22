// frate track random and frate run --track through the command.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <fmt/format.h>

#include "support/command.hpp"

namespace frate {
namespace {

using testing::frate;
using testing::slurp;

TEST(TrackCli, RandomWritesTheSameFileForTheSameSeed) {
  const auto dir = std::filesystem::temp_directory_path() / fmt::format("frate_track_cli_{}", ::getpid());
  std::filesystem::create_directories(dir);
  const std::string a = (dir / "a.csv").string(), b = (dir / "b.csv").string();
  const auto o = frate("track random --class 5 --length-ft 500 --seed 11 --out " + a +
                       " --joints square --joint-depth-in 0.2");
  EXPECT_EQ(o.status, 0) << o.output;
  EXPECT_EQ(o.output, "wrote " + a + ": 1001 samples, 500.0 ft\n");
  EXPECT_EQ(frate("track random --class 5 --length-ft 500 --seed 11 --out " + b +
                  " --joints square --joint-depth-in 0.2")
                .status,
            0);
  EXPECT_EQ(slurp(a), slurp(b));
  EXPECT_EQ(frate("track random --class 7 --length-ft 500 --seed 1 --out " + b).status, 2);
  // the old form still works, and still needs its speed
  EXPECT_EQ(frate("track --speed-mph 16 --truck-spacing-in 486").status, 0);
  const auto no_speed = frate("track --truck-spacing-in 486");
  EXPECT_EQ(no_speed.status, 2);
  EXPECT_EQ(no_speed.output, "frate track: --speed-mph is required (or use `frate track random`)\n");

  // a bad geometry file: one clear message, exit 2
  const auto bad = dir / "bad.csv";
  std::ofstream(bad) << "distance_ft,surface_in,crosslevel_in,alignment_in,gauge_in\n0,0,0,0,0\n1,0,0,nan,0\n";
  const auto r = frate("run " FRATE_SOURCE_DIR "/examples/fradx1.nml --speed-mph 16 --track " + bad.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.output, "frate: " + bad.string() +
                          ":3:7: variable alignment_in: 'nan' is not a finite number: fill or cut the dropout\n");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace frate

// Track geometry files: the format of docs/track.md, its units and its errors.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include <fmt/format.h>

#include "frate/errors.hpp"
#include "frate/track_geometry.hpp"
#include "support/errors.hpp"

namespace frate {
namespace {

using frate::testing::error_of;

std::string parse_error(const std::string& text) {
  return error_of([&] { parse_track_geometry(text, "t.csv"); });
}

const std::string per_rail_header = "distance_ft,left_vertical_in,right_vertical_in,left_alignment_in,right_alignment_in\n";

TEST(TrackReader, ReadsPerRailInInchesAndFeet) {
  const TrackGeometry g = parse_track_geometry(per_rail_header +
                                                   "0,0.1,0.2,0.3,0.5\n"
                                                   "1,0.1,0.2,0.3,0.5\n"
                                                   "2.5,0.1,0.2,0.3,0.5\n"
                                                   "3,-0.1,0.2,0.3,0.5\n",
                                               "t.csv");
  EXPECT_EQ(g.layout, TrackGeometry::Layout::per_rail);
  ASSERT_EQ(g.s_in.size(), 4u);
  EXPECT_DOUBLE_EQ(g.s_in[2], 30.0);
  EXPECT_DOUBLE_EQ(g.length_in(), 36.0);
  EXPECT_DOUBLE_EQ(g.columns[0][3], -0.1);
  const auto r = g.rail_channels();
  EXPECT_DOUBLE_EQ(r[0][0], 0.1);  // left vertical
  EXPECT_DOUBLE_EQ(r[1][0], 0.4);  // lateral: mean of the alignments
  EXPECT_DOUBLE_EQ(r[2][0], 0.2);  // right vertical
}

TEST(TrackReader, ConvertsMetresAndMillimetresAnyColumnOrderAndComments) {
  const TrackGeometry g = parse_track_geometry(
      "# a geometry car file\n"
      "Gauge_mm, surface_mm, distance_m, crosslevel_mm, alignment_mm\n"
      "0, 25.4, 0, 50.8, -2.54\n"
      "\n"
      "0, 25.4, 0.3048, 50.8, -2.54\n"
      "# a comment between samples\n"
      "0, 25.4, 0.6096, 50.8, -2.54\n"
      "12.7, 25.4, 0.9144, 50.8, -2.54\r\n",
      "t.csv");
  EXPECT_EQ(g.layout, TrackGeometry::Layout::surface_crosslevel);
  EXPECT_NEAR(g.s_in[1], 12.0, 1e-12);  // 0.3048 m = 1 ft
  EXPECT_NEAR(g.columns[0][0], 1.0, 1e-12);   // surface 25.4 mm
  EXPECT_NEAR(g.columns[1][0], 2.0, 1e-12);   // crosslevel
  EXPECT_NEAR(g.columns[2][0], -0.1, 1e-12);  // alignment
  EXPECT_NEAR(g.columns[3][3], 0.5, 1e-12);   // gauge
  const auto r = g.rail_channels();
  EXPECT_NEAR(r[0][0], 2.0, 1e-12);  // left = surface + crosslevel/2
  EXPECT_NEAR(r[2][0], 0.0, 1e-12);  // right = surface - crosslevel/2
  EXPECT_NEAR(r[1][0], -0.1, 1e-12);
  EXPECT_EQ(g.names[0], "surface_mm");
}

TEST(TrackReader, IrregularSpacingWithinTheGapLimit) {
  const TrackGeometry g = parse_track_geometry(per_rail_header +
                                                   "0,0,0,0,0\n1,0,0,0,0\n1.5,0,0,0,0\n3,0,0,0,0\n12,0,0,0,0\n",
                                               "t.csv");
  EXPECT_EQ(g.s_in.size(), 5u);  // 9 ft is within 10 x the median 1.25 ft
}

TEST(TrackReader, AGapNamesItsLine) {
  EXPECT_EQ(parse_error(per_rail_header + "0,0,0,0,0\n1,0,0,0,0\n2,0,0,0,0\n3,0,0,0,0\n40,0,0,0,0\n41,0,0,0,0\n"),
            "t.csv:6: variable distance_ft: gap: 37 ft from the sample before (line 5) is more than 10 x the median "
            "spacing 1 ft (10 ft); fill the gap or split the file");
  TrackReadOptions opt;
  opt.max_gap_in = 6.0;
  EXPECT_EQ(error_of([&] {
              parse_track_geometry("distance_m,surface_in,crosslevel_in,alignment_in,gauge_in\n"
                                   "0,0,0,0,0\n0.1,0,0,0,0\n0.3,0,0,0,0\n0.4,0,0,0,0\n",
                                   "t.csv", opt);
            }),
            "t.csv:4: variable distance_m: gap: 0.2 m from the sample before (line 3) is more than the limit "
            "0.1524 m; fill the gap or split the file");
}

TEST(TrackReader, NanAndInfinityAreRefused) {
  EXPECT_EQ(parse_error(per_rail_header + "0,0,0,0,0\n1,0,nan,0,0\n"),
            "t.csv:3:5: variable right_vertical_in: 'nan' is not a finite number: fill or cut the dropout");
  EXPECT_EQ(parse_error(per_rail_header + "0,0,0,0,0\n1,0,0,0,-inf\n"),
            "t.csv:3:9: variable right_alignment_in: '-inf' is not a finite number: fill or cut the dropout");
  EXPECT_EQ(parse_error(per_rail_header + "0,0,0,0,0\n1,0,0,1e999,0\n"),
            "t.csv:3:7: variable left_alignment_in: '1e999' is not a finite number: fill or cut the dropout");
}

TEST(TrackReader, DistanceMustIncrease) {
  EXPECT_EQ(parse_error(per_rail_header + "0,0,0,0,0\n2,0,0,0,0\n1.5,0,0,0,0\n"),
            "t.csv:4:1: variable distance_ft: the distance 1.5 ft does not increase (the sample before, line 3, is "
            "at 2 ft)");
  EXPECT_EQ(parse_error(per_rail_header + "0,0,0,0,0\n0,0,0,0,0\n"),
            "t.csv:3:1: variable distance_ft: the distance 0 ft does not increase (the sample before, line 2, is at "
            "0 ft)");
}

TEST(TrackReader, UnknownUnitsAndColumns) {
  EXPECT_EQ(parse_error("distance_ft,left_vertical_cm,right_vertical_in,left_alignment_in,right_alignment_in\n"),
            "t.csv:1:13: variable left_vertical_cm: unknown unit 'cm' in column 'left_vertical_cm': geometry is in in "
            "or mm");
  EXPECT_EQ(parse_error("distance_km,surface_in,crosslevel_in,alignment_in,gauge_in\n"),
            "t.csv:1:1: variable distance_km: unknown unit 'km' in column 'distance_km': distance is in ft or m");
  EXPECT_EQ(parse_error("distance,surface_in,crosslevel_in,alignment_in,gauge_in\n"),
            "t.csv:1:1: variable distance: column 'distance' has no unit: write distance_ft or _m");
  EXPECT_EQ(parse_error("distance_ft,profile_in\n"),
            "t.csv:1:13: variable profile_in: unknown column 'profile_in': the columns are distance_ft|m and either "
            "left_vertical, right_vertical, left_alignment, right_alignment or surface, crosslevel, alignment, "
            "gauge, each _in|mm (docs/track.md)");
  EXPECT_EQ(parse_error("distance_ft,surface_in,left_vertical_in\n"),
            "t.csv:1:24: variable left_vertical_in: column 'left_vertical_in' mixes the two layouts: the columns are "
            "distance_ft|m and either left_vertical, right_vertical, left_alignment, right_alignment or surface, "
            "crosslevel, alignment, gauge, each _in|mm (docs/track.md)");
  EXPECT_EQ(parse_error("distance_ft,surface_in,crosslevel_in\n0,0,0\n"),
            "t.csv:1:1: the header lacks alignment, gauge: the columns are distance_ft|m and either left_vertical, "
            "right_vertical, left_alignment, right_alignment or surface, crosslevel, alignment, gauge, each _in|mm "
            "(docs/track.md)");
}

TEST(TrackReader, BadFieldsAndColumnCounts) {
  EXPECT_EQ(parse_error(per_rail_header + "0,0,0,0,0\n1,0,0.2x,0,0\n"),
            "t.csv:3:5: variable right_vertical_in: '0.2x' is not a number");
  EXPECT_EQ(parse_error(per_rail_header + "0,0,0,0,0\n1,0,,0,0\n"),
            "t.csv:3:5: variable right_vertical_in: empty field: every sample needs every column");
  EXPECT_EQ(parse_error(per_rail_header + "0,0,0,0,0\n1,0,0,0\n"), "t.csv:3:8: 4 fields, the header has 5 columns");
  EXPECT_EQ(parse_error(per_rail_header + "0,0,0,0,0,7\n"), "t.csv:2:11: 6 fields, the header has 5 columns");
  EXPECT_EQ(parse_error(per_rail_header + "0,0,0,0,0\n1,0,0,0,0\n"), "t.csv:3: 2 samples: a geometry file needs at least 4");
  EXPECT_EQ(parse_error("# only a comment\n"),
            "t.csv: no header row and no samples: the columns are distance_ft|m and either left_vertical, "
            "right_vertical, left_alignment, right_alignment or surface, crosslevel, alignment, gauge, each _in|mm "
            "(docs/track.md)");
  EXPECT_EQ(parse_error(per_rail_header + std::string("0,0,0,\x01,0\n", 10)),
            "t.csv:2:7: control byte 0x01: not a text file");
}

TEST(TrackReader, FilesAreBoundedAndRegular) {
  const auto dir = std::filesystem::temp_directory_path() / "frate_track_reader_test";
  std::filesystem::create_directories(dir);
  EXPECT_EQ(error_of([&] { read_track_geometry(dir.string()); }),
            "cannot read track file '" + dir.string() + "': not a regular file");
  EXPECT_EQ(error_of([&] { read_track_geometry((dir / "none.csv").string()); }),
            "cannot read track file '" + (dir / "none.csv").string() + "': no such file");
  const auto f = dir / "big.csv";
  std::ofstream(f) << per_rail_header << "0,0,0,0,0\n1,0,0,0,0\n2,0,0,0,0\n3,0,0,0,0\n";
  TrackReadOptions opt;
  opt.max_bytes = 100;
  EXPECT_EQ(error_of([&] { read_track_geometry(f.string(), opt); }),
            "track file '" + f.string() + "' is 124 bytes, more than the limit of 100 bytes");
  EXPECT_EQ(read_track_geometry(f.string()).s_in.size(), 4u);
  std::filesystem::remove_all(dir);
}

// the streaming scan gives the messages of the whole-file parse, with the same lines, and
// the statistics of the geometry it would have read
TEST(TrackReader, TheScanFindsWhatTheParseFinds) {
  const auto dir = std::filesystem::temp_directory_path() / "frate_track_scan_test";
  std::filesystem::create_directories(dir);
  const auto f = dir / "t.csv";
  const auto both = [&](const std::string& text) {
    std::ofstream(f, std::ios::binary) << text;
    const std::string a = error_of([&] { scan_track_geometry(f.string()); });
    const std::string b = error_of([&] { parse_track_geometry(text, f.string()); });
    EXPECT_EQ(a, b);
    return a;
  };
  const std::string rows = "0,0,0,0,0\n1,0,0,0,0\n2,0,0,0,0\n";
  EXPECT_EQ(both(per_rail_header + rows + "39,0,0,0,0\n40,0,0,0,0\n41,0,0,0,0\n"),
            f.string() + ":5: variable distance_ft: gap: 37 ft from the sample before (line 4) is more than 10 x the "
                         "median spacing 1 ft (10 ft); fill the gap or split the file");
  EXPECT_EQ(both(per_rail_header + rows + "3,0,nan,0,0\n"),
            f.string() + ":5:5: variable right_vertical_in: 'nan' is not a finite number: fill or cut the dropout");
  EXPECT_EQ(both(per_rail_header + rows + "1.5,0,0,0,0\n"),
            f.string() + ":5:1: variable distance_ft: the distance 1.5 ft does not increase (the sample before, line "
                         "4, is at 2 ft)");
  EXPECT_EQ(both("distance_ft,left_vertical_cm,right_vertical_in,left_alignment_in,right_alignment_in\n"),
            f.string() + ":1:13: variable left_vertical_cm: unknown unit 'cm' in column 'left_vertical_cm': geometry is "
                         "in in or mm");

  // many distinct spacings (a measured file): the median and the first gap in file order
  std::string text = "# measured\n" + per_rail_header;
  double s = 0.0;
  for (int i = 0; i < 3000; ++i) {
    text += fmt::format("{:.6f},{:.4f},0,0,0\n", s, 0.01 * (i % 17));
    s += 0.9 + 0.2 * ((i * 7919) % 1000) / 1000.0;  // 0.9 .. 1.1 ft, 1000 distinct values
    if (i == 2000) s += 30.0;                          // a gap after line 2003
  }
  EXPECT_EQ(both(text), f.string() + ":2004: variable distance_ft: gap: 30.9 ft from the sample before (line 2003) "
                                     "is more than 10 x the median spacing 1 ft (10 ft); fill the gap or split the "
                                     "file");
  text = "# measured\n" + per_rail_header;
  s = 0.0;
  for (int i = 0; i < 3000; ++i) {
    text += fmt::format("{:.6f},{:.4f},0,{:.4f},0\n", s, 0.01 * (i % 17), -0.02 * (i % 5));
    s += 0.9 + 0.2 * ((i * 7919) % 1000) / 1000.0;
  }
  std::ofstream(f, std::ios::binary) << text;
  const TrackSummary scan = scan_track_geometry(f.string());
  const TrackSummary mem = summarize(parse_track_geometry(text, f.string()));
  EXPECT_EQ(scan.samples, 3000u);
  EXPECT_EQ(scan.spacing_median_in, mem.spacing_median_in);
  // the histogram's median is the spacing of rank n/2, to the 24 bits of its bin
  const TrackGeometry g = parse_track_geometry(text, f.string());
  std::vector<double> d;
  for (std::size_t i = 0; i + 1 < g.s_in.size(); ++i) d.push_back(g.s_in[i + 1] - g.s_in[i]);
  std::nth_element(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(d.size() / 2), d.end());
  EXPECT_NEAR(scan.spacing_median_in, d[d.size() / 2], 1e-7 * d[d.size() / 2]);
  EXPECT_EQ(scan.spacing_min_in, mem.spacing_min_in);
  EXPECT_EQ(scan.spacing_max_in, mem.spacing_max_in);
  EXPECT_EQ(track_listing(scan), track_listing(mem));
  EXPECT_EQ(scan.checkpoints.size(), 3u);  // samples 0, 1024, 2048
  EXPECT_EQ(scan.checkpoints[1].line, 1024 + 3);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace frate

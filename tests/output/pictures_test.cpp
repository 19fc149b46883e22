// The picture writer produces real PNG and SVG files of the requested size.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

#include "frate/pictures.hpp"

namespace {

std::vector<unsigned char> read_bytes(const std::string& p) {
  std::ifstream f(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(f), {}};
}

std::uint32_t be32(const std::vector<unsigned char>& b, std::size_t at) {
  return (std::uint32_t{b[at]} << 24) | (std::uint32_t{b[at + 1]} << 16) |
         (std::uint32_t{b[at + 2]} << 8) | std::uint32_t{b[at + 3]};
}

TEST(OutputPictures, WritesValidPngAndSvgOfTheRequestedSize) {
  if (!frate::have_pictures()) GTEST_SKIP() << "built without PLplot";
  const auto dir = std::filesystem::temp_directory_path() / "frate_pictures_test";
  std::filesystem::remove_all(dir);
  frate::PlotSpec spec;
  spec.title = "test plot";
  spec.x_label = "time, s";
  spec.y_label = "in";
  spec.width_px = 640;
  spec.height_px = 480;
  frate::Curve c{"sine", {}, {}};
  for (int i = 0; i < 100; ++i) {
    c.x.push_back(0.01 * i);
    c.y.push_back(std::sin(0.1 * i));
  }
  spec.curves = {c};
  const std::string base = (dir / "plot").string();
  frate::write_plot(spec, base);

  const auto png = read_bytes(base + ".png");
  ASSERT_GT(png.size(), 24u);
  const unsigned char sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  EXPECT_TRUE(std::equal(sig, sig + 8, png.begin()));
  EXPECT_EQ(std::string(png.begin() + 12, png.begin() + 16), "IHDR");
  EXPECT_EQ(be32(png, 16), 640u);
  EXPECT_EQ(be32(png, 20), 480u);

  const auto svg = read_bytes(base + ".svg");
  const std::string text(svg.begin(), svg.end());
  EXPECT_NE(text.find("<svg"), std::string::npos);
  EXPECT_NE(text.find("</svg>"), std::string::npos);
  std::filesystem::remove_all(dir);
}

}  // namespace

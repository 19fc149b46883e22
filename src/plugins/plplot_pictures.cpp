// The PLplot picture plugin: frate_plplot.so, loaded by src/output/pictures.cpp
// with dlopen only when a picture is written, so that the frate command does
// not map PLplot, cairo and their dependencies at every start. It draws one
// PlotSpec through PLplot's cairo drivers (pngcairo, svgcairo).
//
// The one entry point has C linkage; the PlotSpec crosses the boundary as a
// C++ object, which is safe because the plugin is built from the same tree
// by the same compiler (frate_plplot_abi() guards against a stale plugin).

#include <algorithm>
#include <cmath>
#include <cstring>
#include <exception>
#include <limits>
#include <string>

#include <fmt/format.h>
#include <plstream.h>

#include "frate/pictures.hpp"
#include "plugins/plplot_abi.hpp"

namespace frate {

namespace {

// a little padding so that curves do not sit on the frame
void padded_range(double& lo, double& hi) {
  if (!std::isfinite(lo) || !std::isfinite(hi)) {
    lo = -1.0;
    hi = 1.0;
    return;
  }
  if (hi - lo < 1e-12 * std::max(1.0, std::abs(hi))) {
    const double d = std::max(1e-6, 0.1 * std::abs(hi));
    lo -= d;
    hi += d;
    return;
  }
  const double pad = 0.05 * (hi - lo);
  lo -= pad;
  hi += pad;
}

void render(const PlotSpec& spec, const char* device, const std::string& file) {
  plstream pls;
  pls.sdev(device);
  pls.sfnam(file.c_str());
  pls.spage(0, 0, spec.width_px, spec.height_px, 0, 0);
  pls.scolbg(255, 255, 255);  // white page
  pls.init();
  pls.fontld(1);

  double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin;
  double ymin = xmin, ymax = -xmin;
  for (const Curve& c : spec.curves) {
    for (double v : c.x)
      if (std::isfinite(v)) xmin = std::min(xmin, v), xmax = std::max(xmax, v);
    for (double v : c.y)
      if (std::isfinite(v)) ymin = std::min(ymin, v), ymax = std::max(ymax, v);
  }
  if (!std::isfinite(xmin)) xmin = 0.0, xmax = 1.0;
  padded_range(ymin, ymax);
  if (xmax <= xmin) xmax = xmin + 1.0;

  pls.col0(15);  // black axes on the white page
  pls.scol0(15, 0, 0, 0);
  pls.adv(0);
  pls.vpor(0.10, 0.97, 0.10, 0.76);
  pls.wind(xmin, xmax, ymin, ymax);
  pls.col0(15);
  pls.box("bcnstg", 0.0, 0, "bcnstvg", 0.0, 0);
  pls.lab(spec.x_label.c_str(), spec.y_label.c_str(), "");
  // a long title gets smaller letters rather than running off the page
  const double title_scale = std::min(1.2, 1.2 * 56.0 / std::max<double>(56.0, spec.title.size()));
  pls.schr(0.0, title_scale);
  pls.mtex("t", 6.2 * 1.2 / title_scale, 0.5, 0.5, spec.title.c_str());
  pls.schr(0.0, 1.0);

  // four distinguishable colours, as the four plot symbols of the listing
  static const int rgb[][3] = {{31, 119, 180}, {214, 39, 40}, {44, 160, 44}, {148, 103, 189},
                               {255, 127, 14}, {140, 86, 75}};
  const int ncol = static_cast<int>(sizeof(rgb) / sizeof(rgb[0]));
  for (std::size_t i = 0; i < spec.curves.size(); ++i) {
    const Curve& c = spec.curves[i];
    const int* col = rgb[i % ncol];
    pls.scol0(1 + static_cast<int>(i % ncol), col[0], col[1], col[2]);
    pls.col0(1 + static_cast<int>(i % ncol));
    pls.width(2.0);
    const int n = static_cast<int>(std::min(c.x.size(), c.y.size()));
    if (n > 1) pls.line(n, c.x.data(), c.y.data());
    else if (n == 1) pls.poin(1, c.x.data(), c.y.data(), 17);
    pls.width(1.0);
    // legend line above the frame, one row per curve
    const double row = 4.6 - 1.15 * static_cast<double>(i);
    pls.mtex("t", row, 0.0, 0.0, fmt::format("  {} = {}", i + 1, c.label).c_str());
  }
  pls.col0(15);
}

}  // namespace

}  // namespace frate

extern "C" {

__attribute__((visibility("default"))) int frate_plplot_abi() { return frate::k_plplot_plugin_abi; }

__attribute__((visibility("default"))) int frate_plplot_render(const frate::PlotSpec* spec, const char* device,
                                                               const char* file, char* error, std::size_t error_size) {
  try {
    frate::render(*spec, device, file);
    return 0;
  } catch (const std::exception& e) {
    if (error && error_size) {
      std::strncpy(error, e.what(), error_size - 1);
      error[error_size - 1] = '\0';
    }
    return 1;
  }
}

}  // extern "C"

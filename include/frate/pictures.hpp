#pragma once
// Picture plots (PNG and SVG) drawn with PLplot, through the plugin
// frate_plplot.so that the first picture loads (dlopen); nothing else loads PLplot.

#include <string>
#include <vector>

namespace frate {

struct Curve {
  std::string label;          // legend text
  std::vector<double> x, y;
};

struct PlotSpec {
  std::string title;
  std::string x_label;        // with unit, e.g. "time, s"
  std::string y_label;        // with unit
  std::vector<Curve> curves;
  int width_px = 1200, height_px = 800;
};

/// Writes `path_base`.png and `path_base`.svg. Throws IoError when PLplot is
/// not available or a file cannot be written.
void write_plot(const PlotSpec& spec, const std::string& path_base);

/// True when the PLplot plugin loads (the first call loads it; thread-safe).
/// $FRATE_PLPLOT_PLUGIN, when set, is the one path tried.
bool have_pictures();

/// Why have_pictures() is false (which files were tried, or the dlopen error);
/// empty when it is true.
std::string pictures_unavailable_reason();

}  // namespace frate

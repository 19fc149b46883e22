#pragma once
// Track geometry files (docs/track.md) and the rail input that follows them.
//
// A geometry file is a CSV table: a header row naming the columns with their units,
// then one row per sample along the track. Two layouts (docs/track.md §1):
//   per rail:            distance, left_vertical, right_vertical, left_alignment, right_alignment
//   surface/crosslevel:  distance, surface, crosslevel, alignment, gauge
// Distances in ft or m, the rest in in or mm ("distance_ft", "surface_mm"); everything is
// converted to inches on reading. Signs: vertical positive up; alignment positive toward
// the right rail (the car's +x side, elements/truck.hpp); crosslevel = left − right rail
// height; gauge positive when wider than nominal.

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "frate/input.hpp"
#include "frate/rail_input.hpp"

namespace frate {

/// One geometry file, in inches.
struct TrackGeometry {
  enum class Layout { per_rail, surface_crosslevel };
  std::string source;                   // file name as given, for messages and the listing
  Layout layout = Layout::per_rail;
  std::string distance_name;            // header of the distance column, e.g. "distance_ft"
  std::vector<double> s_in;             // distance along the track, in, strictly increasing
  // in layout order: per rail {left_vertical, right_vertical, left_alignment, right_alignment};
  // surface/crosslevel {surface, crosslevel, alignment, gauge}; in
  std::array<std::vector<double>, 4> columns;
  std::array<std::string, 4> names;     // their headers as written, in layout order

  /// The three rail inputs of a truck, per sample: left rail vertical, lateral (the track
  /// centre line's alignment), right rail vertical, in. Per rail: lateral = (left + right
  /// alignment)/2. Surface/crosslevel: left = surface + crosslevel/2, right = surface −
  /// crosslevel/2, lateral = alignment. Gauge does not enter the 1981 models.
  std::array<std::vector<double>, 3> rail_channels() const;
  double length_in() const { return s_in.empty() ? 0.0 : s_in.back() - s_in.front(); }
};

/// Limits on reading a geometry file.
struct TrackReadOptions {
  std::uintmax_t max_bytes = 256ull << 20;  // a larger file is refused (IoError)
  double gap_factor = 10.0;                 // a spacing > gap_factor × the median spacing is a gap
  double max_gap_in = 0.0;                  // > 0: this explicit limit instead, in
};

/// Parses the text of a geometry file. Throws InputError naming file, line, column and the
/// column's header for: no header, an unknown or repeated column, an unknown unit, a layout
/// that is neither complete set, a row with the wrong number of fields, a field that is not
/// a number, NaN or infinity, a distance that does not increase, a gap (spacing above the
/// limit of `opt`), fewer than 4 samples.
TrackGeometry parse_track_geometry(std::string_view text, const std::string& file,
                                   const TrackReadOptions& opt = {});

/// Reads a geometry file: a regular file of at most opt.max_bytes, then
/// parse_track_geometry(). Throws IoError when it cannot be read, InputError as above.
TrackGeometry read_track_geometry(const std::string& path, const TrackReadOptions& opt = {});

/// A C1 piecewise cubic through (x_i, y_i) of several channels sharing the abscissae: the
/// cubic spline (C2) whose end slopes are those of the cubic through the first (last) four
/// points, so that it reproduces any cubic exactly. Evaluation finds the interval by
/// index arithmetic on a uniform grid, else by bisection; it allocates nothing. Outside
/// [x_0, x_n-1] it holds the end value with slope 0.
class CubicSpline {
 public:
  CubicSpline() = default;
  /// x strictly increasing, at least 2 points, each channel the size of x. Throws
  /// frate::Error otherwise.
  CubicSpline(std::vector<double> x, const std::vector<std::vector<double>>& channels);
  std::size_t channels() const { return y_.size(); }
  std::size_t size() const { return x_.size(); }
  double front() const { return x_.front(); }
  double back() const { return x_.back(); }
  /// Value and slope dy/dx of channel c at xq.
  void evaluate(std::size_t c, double xq, double& value, double& slope) const;
  /// Values and slopes of every channel at xq, into value[0..channels()), slope[...].
  void evaluate_all(double xq, double* value, double* slope) const;

 private:
  std::size_t interval(double xq) const;
  std::vector<double> x_;
  std::vector<std::vector<double>> y_, m_;  // values and slopes at the knots
  bool uniform_ = false;
  double h_ = 0.0;  // spacing when uniform
};

/// How the car runs over the geometry.
struct TrackRun {
  double speed_in_per_s = 0.0;   // V0 = TSPEED, in/s (> 0)
  double accel_in_per_s2 = 0.0;  // a = TACCEL, in/s²: V(t) = V0 + a·t
  double start_in = 0.0;         // file distance of the leading truck's centre at t = 0, in
  double truck_spacing_in = 0.0; // L (VEHIC L), in: the trailing truck is L behind
  double wheelbase_in = 0.0;     // TWBASE, in; 0: a truck sees the point at its centre
  bool b_leads = false;          // BFRONT: .TRUE. the B truck leads, else the A truck
};

/// The rail input of a geometry: the leading truck's centre at s(t) = s0 + V0·t + a·t²/2,
/// the trailing truck L behind; each truck sees the mean of its two axles at ±w/2 (or its
/// centre), ZI(3b+1) left vertical, ZI(3b+2) lateral, ZI(3b+3) right vertical, in, and
/// ZID = dZ/ds · V(t), in/s (b = 0 truck B, 1 truck A). No creep force.
class GeometryRailInput : public RailInput {
 public:
  /// Throws InputError (variable TSPEED, TACCEL or TRACK) when V0 ≤ 0 or the spacing or
  /// wheelbase is negative.
  GeometryRailInput(const TrackGeometry& geometry, const TrackRun& run);
  void evaluate(double t, RailSample& out) const override;
  std::string describe() const override;

  /// File distance interval [first, last], in, that a run of `duration_s` seconds needs:
  /// the trailing truck's rear axle at t = 0 to the leading truck's front axle at the end.
  std::array<double, 2> needed_in(double duration_s) const;
  /// Speed at t, in/s.
  double speed(double t) const { return run_.speed_in_per_s + run_.accel_in_per_s2 * t; }
  const CubicSpline& spline() const { return spline_; }

 private:
  CubicSpline spline_;  // channels: left vertical, lateral, right vertical
  TrackRun run_;
  std::string source_;
  double length_in_ = 0.0;
};

/// The EXCIT track variables resolved against a deck: the file path (TRACK relative to the
/// deck's folder) and the run. `in.excit.track` must not be empty.
struct TrackSetup {
  std::string path;
  TrackRun run;
};

/// Resolves TRACK, TSPEED, TACCEL, TSTART, TWBASE, BFRONT and VEHIC L of a deck whose
/// TRACK is set: the leading truck starts at first sample + TSTART + L + TWBASE/2.
/// Throws InputError (group EXCIT, the variable named) when TSPEED is not > 0.
TrackSetup track_setup(const Input& in, const TrackGeometry& geometry);

/// The rail input the model factory uses when EXCIT TRACK is set: reads the file, builds the
/// GeometryRailInput and checks up front that the route covers the whole run (0 to STOPTM),
/// and that the speed stays > 0 to STOPTM. Throws InputError naming the deck, EXCIT and
/// TRACK (or TSPEED / TACCEL / TSTART) with the file's and the run's lengths; IoError when
/// the file cannot be read.
std::shared_ptr<const RailInput> make_track_rail_input(const Input& in);

/// The track file's path as the deck names it, resolved against the deck's folder.
std::string resolve_track_path(const Input& in);

/// Lines for the input listing: the file, its layout, length, sample count, spacing
/// (median, min, max) and the RMS and peak of each column, in inches and feet.
std::string track_listing(const TrackGeometry& geometry);

}  // namespace frate

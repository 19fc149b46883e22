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
#include <mutex>
#include <span>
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
  /// The optional designed-curve columns (docs/track.md §1): curvature_deg, the degree of
  /// curve by the 100-ft chord, + right-hand; superelevation_in|mm, in, signed as crosslevel.
  /// Empty when the file has no such column.
  std::vector<double> curvature_deg, superelevation_in;

  /// The three rail inputs of a truck, per sample: left rail vertical, lateral (the track
  /// centre line's alignment), right rail vertical, in. Per rail: lateral = (left + right
  /// alignment)/2. Surface/crosslevel: left = surface + crosslevel/2, right = surface −
  /// crosslevel/2, lateral = alignment. Gauge does not enter the 1981 models.
  std::array<std::vector<double>, 3> rail_channels() const;
  double length_in() const { return s_in.empty() ? 0.0 : s_in.back() - s_in.front(); }
};

/// Limits on reading a geometry file.
struct TrackReadOptions {
  std::uintmax_t max_bytes = 256ull << 20;  // read_track_geometry (whole file in memory): a larger file is refused
                                            // (IoError); scan_track_geometry and the rail input have no limit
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

/// Where each column of a file goes: per file column (at most 7) its slot (-1 the
/// distance, 0..3 layout order, 4 curvature, 5 superelevation) and its factor to inches
/// (degrees for the curvature).
inline constexpr int k_curvature_slot = 4, k_superelevation_slot = 5;
struct TrackColumnMap {
  int count = 0;
  std::array<int, 7> slot{};
  std::array<double, 7> factor{};
  std::array<std::string, 7> header;  // as written
  bool has_slot(int s) const {
    for (int i = 0; i < count; ++i)
      if (slot[static_cast<std::size_t>(i)] == s) return true;
    return false;
  }
  std::string distance_unit;          // "ft" or "m"
};

/// Running statistics of one column, in.
struct TrackColumnStats {
  double sum_sq = 0.0, min = 0.0, max = 0.0;
};

/// A place in the file to restart reading from: the line of sample `sample`.
struct TrackCheckpoint {
  std::uint64_t offset = 0;  // byte offset of the line's first byte
  int line = 0;              // its line number, 1-based
  std::size_t sample = 0;    // its sample index, 0-based
  double s_in = 0.0;         // its distance, in
};

/// What one streaming pass over a geometry file keeps: the validation's verdict (it
/// throws otherwise), the listing's statistics and a checkpoint every
/// k_track_checkpoint_every samples. Memory: 32 bytes per checkpoint plus the spacing
/// histogram (distinct spacings, at most 65,536 bins), whatever the file's length.
struct TrackSummary {
  static constexpr std::size_t k_track_checkpoint_every = 1024;
  std::string source;
  TrackGeometry::Layout layout = TrackGeometry::Layout::per_rail;
  TrackColumnMap map;
  std::string distance_name;
  std::array<std::string, 4> names;
  std::size_t samples = 0;
  double first_in = 0.0, last_in = 0.0;
  double spacing_median_in = 0.0, spacing_min_in = 0.0, spacing_max_in = 0.0;
  std::array<TrackColumnStats, 4> columns{};  // layout order
  std::vector<TrackCheckpoint> checkpoints;   // samples 0, 1024, 2048, ...
  double length_in() const { return last_in - first_in; }
};

/// One forward pass over a geometry file (a buffered reader, std::from_chars, no
/// allocation per line): every check of parse_track_geometry(), with the same messages,
/// and the summary. Throws IoError when it cannot be read, InputError as above.
TrackSummary scan_track_geometry(const std::string& path, const TrackReadOptions& opt = {});

/// The summary of a geometry already in memory (the same statistics as a scan).
TrackSummary summarize(const TrackGeometry& geometry);

/// The local piecewise cubic of the geometry (docs/track.md §2), through samples (x_i, y_i)
/// of three channels sharing the abscissae. Each interval's cubic depends on the samples at
/// most 6 on either side (support), so a window of the file gives the same cubic, to the
/// last bit, as the whole file does:
///   - smooth data: the cubic Hermite with knot slopes from the quartic through the five
///     samples i-2..i+2 (C1; exact on quartic slopes, so exact on cubics; error O(h^4));
///   - next to a slope jump (a rail joint's cusp: the third divided difference across a
///     knot is more than k_kink = 10 times the one-sided ones), the ENO cubic through the
///     four samples with the smallest third divided difference (Harten, Engquist, Osher and
///     Chakravarthy 1987), and, where the jump falls between two samples, the two one-sided
///     cubics extended to where they cross (Harten 1989, subcell resolution): the kink is
///     kept at its place instead of rounded over a sample or two.
/// Outside [x_0, x_n-1] of the file it holds the end value with slope 0.
class TrackInterpolant {
 public:
  static constexpr int support = 6;
  static constexpr double k_kink = 10.0;
  TrackInterpolant() = default;
  /// Whole data: x strictly increasing, at least 4 points, three channels the size of x
  /// (a channel may be left empty: zero). Throws frate::Error otherwise.
  TrackInterpolant(std::vector<double> x, const std::vector<std::vector<double>>& channels);
  /// Fits a window: samples x[0..n) with values y[c][0..n). `file_start`/`file_end`: the
  /// window holds the file's first/last sample (the end intervals are fitted from one side);
  /// otherwise the `support` intervals at that end are not valid. Allocates only when the
  /// window is larger than reserve() made room for.
  void fit(std::span<const double> x, const std::array<std::span<const double>, 3>& y, bool file_start,
           bool file_end);
  /// Room for windows of n samples, so that fitting one allocates nothing.
  void reserve(std::size_t n);
  /// True when every xq in [lo, hi] lies in a valid interval (or beyond a file end).
  bool covers(double lo, double hi) const;
  /// Values and slopes dy/dx of the three channels at xq; `hint` an interval index to
  /// start the search from (updated).
  void evaluate(double xq, std::size_t& hint, double* value, double* slope) const;
  /// Value and slope of channel c at xq (the tests' view).
  void evaluate(std::size_t c, double xq, double& value, double& slope) const;

 private:
  struct Piece {
    double xi = 0.0;            // the crossing of the two cubics, from x_i; >= h: one cubic
    std::array<double, 4> a{};  // a0 + a1 u + a2 u^2 + a3 u^3, u = x - x_i
    std::array<double, 4> b{};  // beyond xi
  };
  std::size_t find(double xq, std::size_t hint) const;
  std::vector<double> x_;
  std::vector<std::array<Piece, 3>> piece_;  // per interval
  std::vector<double> d3_;                   // scratch: third divided differences
  std::array<double, 3> first_{}, last_{};   // end values of the file (when held)
  std::size_t lo_ = 0, hi_ = 0;              // valid intervals [lo_, hi_)
  bool file_start_ = false, file_end_ = false;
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
///
/// From a file it holds a window of the samples around the trucks (docs/track.md §2): a
/// forward refill, every k_chunk samples, from a buffered reader; a jump back (a rerun
/// from t = 0) restarts from the nearest checkpoint of the scan. Its memory does not grow
/// with the file. evaluate() stays a function of t alone (the interpolant is local, so
/// the window does not change the answer) and is safe from several threads (a mutex).
class GeometryRailInput : public RailInput {
 public:
  static constexpr std::size_t k_chunk = 4096;  // samples read ahead at each refill
  /// The whole geometry in memory. Throws InputError (variable TSPEED, TACCEL or TRACK)
  /// when V0 ≤ 0 or the spacing or wheelbase is negative.
  GeometryRailInput(const TrackGeometry& geometry, const TrackRun& run);
  /// A file already scanned (scan_track_geometry): read through a window. Throws as above,
  /// and IoError when the file cannot be opened.
  GeometryRailInput(const std::string& path, TrackSummary summary, const TrackRun& run);
  ~GeometryRailInput() override;
  /// Throws IoError when the file changed since it was scanned.
  void evaluate(double t, RailSample& out) const override;
  std::string describe() const override;

  /// File distance interval [first, last], in, that a run of `duration_s` seconds needs:
  /// the trailing truck's rear axle at t = 0 to the leading truck's front axle at the end.
  std::array<double, 2> needed_in(double duration_s) const;
  /// Speed at t, in/s.
  double speed(double t) const { return run_.speed_in_per_s + run_.accel_in_per_s2 * t; }
  const TrackSummary& summary() const { return summary_; }
  /// Samples in the window now (for the tests of its bound).
  std::size_t window_samples() const;

 private:
  struct Window;
  void check(const TrackRun& run) const;
  void ensure(double lo, double hi) const;  // the window covers [lo, hi]; mutex held
  TrackSummary summary_;
  TrackRun run_;
  std::string source_;
  mutable std::mutex mutex_;
  std::unique_ptr<Window> w_;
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
/// The same from the file's first distance, in.
TrackSetup track_setup(const Input& in, double first_in);

/// The rail input the model factory uses when EXCIT TRACK is set: reads the file, builds the
/// GeometryRailInput and checks up front that the route covers the whole run (0 to STOPTM),
/// and that the speed stays > 0 to STOPTM. Throws InputError naming the deck, EXCIT and
/// TRACK (or TSPEED / TACCEL / TSTART) with the file's and the run's lengths; IoError when
/// the file cannot be read.
std::shared_ptr<const RailInput> make_track_rail_input(const Input& in);
/// The same, typed: its summary() is the listing's.
std::shared_ptr<const GeometryRailInput> make_geometry_rail_input(const Input& in);

/// The track file's path as the deck names it, resolved against the deck's folder.
std::string resolve_track_path(const Input& in);

/// Lines for the input listing: the file, its layout, length, sample count, spacing
/// (median, min, max) and the RMS and peak of each column, in inches and feet.
std::string track_listing(const TrackSummary& summary);
std::string track_listing(const TrackGeometry& geometry);

}  // namespace frate

// GeometryRailInput and its setup from a deck's EXCIT track variables.

#include <algorithm>
#include <cmath>
#include <filesystem>

#include <fmt/format.h>

#include "frate/errors.hpp"
#include "frate/track.hpp"
#include "frate/track_geometry.hpp"

namespace frate {

namespace {

constexpr double in_per_s_per_mph = 5280.0 * 12.0 / 3600.0;  // 17.6

// an EXCIT variable's location in the deck
SourceLocation excit_at(const Input& in, std::string_view variable) {
  int line = 0;
  if (auto it = in.lines.find(std::string(variable)); it != in.lines.end()) line = it->second;
  else if (auto g = in.lines.find("$EXCIT"); g != in.lines.end()) line = g->second;
  return SourceLocation{in.source, line, 0, "EXCIT", std::string(variable)};
}

double rms(const std::vector<double>& v) {
  double s = 0.0;
  for (double x : v) s += x * x;
  return v.empty() ? 0.0 : std::sqrt(s / static_cast<double>(v.size()));
}

}  // namespace

GeometryRailInput::GeometryRailInput(const TrackGeometry& geometry, const TrackRun& run)
    : run_(run), source_(geometry.source), length_in_(geometry.length_in()) {
  const SourceLocation at{geometry.source, 0, 0, "", ""};
  if (!(run.speed_in_per_s > 0.0) || !std::isfinite(run.speed_in_per_s))
    throw InputError({geometry.source, 0, 0, "", "TSPEED"},
                     fmt::format("the speed on the track must be > 0, not {:g} in/s", run.speed_in_per_s));
  if (!std::isfinite(run.accel_in_per_s2))
    throw InputError({geometry.source, 0, 0, "", "TACCEL"}, "the acceleration is not a finite number");
  if (!(run.truck_spacing_in >= 0.0) || !(run.wheelbase_in >= 0.0) || !std::isfinite(run.start_in))
    throw InputError(at, "the truck spacing and wheelbase must not be negative");
  auto ch = geometry.rail_channels();
  std::vector<std::vector<double>> channels{std::move(ch[0]), std::move(ch[1]), std::move(ch[2])};
  spline_ = CubicSpline(geometry.s_in, channels);
}

void GeometryRailInput::evaluate(double t, RailSample& out) const {
  const double v = speed(t);
  const double s_lead = run_.start_in + run_.speed_in_per_s * t + 0.5 * run_.accel_in_per_s2 * t * t;
  const double half_w = 0.5 * run_.wheelbase_in;
  for (int k = 0; k < 2; ++k) {
    // k = 0 the leading truck, 1 the trailing one
    const double centre = s_lead - (k == 0 ? 0.0 : run_.truck_spacing_in);
    const int b = (k == 0) == run_.b_leads ? 0 : 1;  // 0 truck B, 1 truck A
    double z[3], dz[3];
    if (half_w > 0.0) {
      double z1[3], dz1[3], z2[3], dz2[3];
      spline_.evaluate_all(centre + half_w, z1, dz1);
      spline_.evaluate_all(centre - half_w, z2, dz2);
      for (int j = 0; j < 3; ++j) {
        z[j] = 0.5 * (z1[j] + z2[j]);
        dz[j] = 0.5 * (dz1[j] + dz2[j]);
      }
    } else {
      spline_.evaluate_all(centre, z, dz);
    }
    for (int j = 0; j < 3; ++j) {
      out.zi[static_cast<std::size_t>(3 * b + j)] = z[j];
      out.zid[static_cast<std::size_t>(3 * b + j)] = dz[j] * v;
    }
  }
  out.creep = {0.0, 0.0};
}

std::string GeometryRailInput::describe() const {
  return fmt::format("TRACK {} ({:.1f} ft), {:g} mph{}, {} truck leading", source_, length_in_ / 12.0,
                     run_.speed_in_per_s / in_per_s_per_mph,
                     run_.accel_in_per_s2 != 0.0
                         ? fmt::format(" {:+g} mph/s", run_.accel_in_per_s2 / in_per_s_per_mph)
                         : std::string(),
                     run_.b_leads ? "B" : "A");
}

std::array<double, 2> GeometryRailInput::needed_in(double duration_s) const {
  const double half_w = 0.5 * run_.wheelbase_in;
  const double end = run_.start_in + run_.speed_in_per_s * duration_s +
                     0.5 * run_.accel_in_per_s2 * duration_s * duration_s;
  return {run_.start_in - run_.truck_spacing_in - half_w, end + half_w};
}

std::string resolve_track_path(const Input& in) {
  namespace fs = std::filesystem;
  const fs::path p(in.excit.track);
  if (p.is_absolute() || in.source.empty()) return p.string();
  return (fs::path(in.source).parent_path() / p).lexically_normal().string();
}

TrackSetup track_setup(const Input& in, const TrackGeometry& geometry) {
  const Excit& e = in.excit;
  if (!(e.tspeed > 0.0)) throw InputError(excit_at(in, "TSPEED"), "TRACK needs TSPEED > 0 (mph)");
  TrackSetup s;
  s.path = resolve_track_path(in);
  s.run.speed_in_per_s = e.tspeed * in_per_s_per_mph;
  s.run.accel_in_per_s2 = e.taccel * in_per_s_per_mph;
  s.run.truck_spacing_in = in.vehic.l;
  s.run.wheelbase_in = e.twbase;
  s.run.b_leads = e.bfront;
  s.run.start_in = geometry.s_in.front() + 12.0 * e.tstart + in.vehic.l + 0.5 * e.twbase;
  return s;
}

std::shared_ptr<const RailInput> make_track_rail_input(const Input& in) {
  if (in.excit.track.empty()) throw InputError(excit_at(in, "TRACK"), "no TRACK file is named");
  const std::string path = resolve_track_path(in);
  const TrackGeometry g = read_track_geometry(path);
  const TrackSetup s = track_setup(in, g);
  auto input = std::make_shared<const GeometryRailInput>(g, s.run);

  // the speed stays positive and the route covers the run, 0 to STOPTM
  const double t_end = in.contrl.stoptm;
  if (!(input->speed(t_end) > 0.0)) {
    const double t_stop = -s.run.speed_in_per_s / s.run.accel_in_per_s2;
    throw InputError(excit_at(in, "TACCEL"),
                     fmt::format("the speed TSPEED + TACCEL t = {:g} {:+g} t mph reaches 0 at t = {:.3f} s, "
                                 "before STOPTM = {:g} s",
                                 in.excit.tspeed, in.excit.taccel, t_stop, t_end));
  }
  const auto need = input->needed_in(t_end);
  const double first = g.s_in.front(), last = g.s_in.back();
  if (need[0] < first - 1e-9 * std::fabs(first) || need[1] > last + 1e-9 * std::fabs(last)) {
    throw InputError(excit_at(in, need[0] < first ? "TSTART" : "TRACK"),
                     fmt::format("the track file '{}' covers {:.3f} to {:.3f} ft ({:.3f} ft); the run needs {:.3f} "
                                 "to {:.3f} ft ({:.3f} ft: the car, L = {:g} in and TWBASE = {:g} in, from TSTART = "
                                 "{:g} ft, at {:g} mph{} to STOPTM = {:g} s)",
                                 path, first / 12.0, last / 12.0, (last - first) / 12.0, need[0] / 12.0,
                                 need[1] / 12.0, (need[1] - need[0]) / 12.0, in.vehic.l, in.excit.twbase,
                                 in.excit.tstart, in.excit.tspeed,
                                 in.excit.taccel != 0.0 ? fmt::format(" {:+g} mph/s", in.excit.taccel) : "", t_end));
  }
  return input;
}

std::string track_listing(const TrackGeometry& g) {
  std::string s;
  const std::size_t n = g.s_in.size();
  std::vector<double> d(n > 1 ? n - 1 : 0);
  for (std::size_t i = 0; i + 1 < n; ++i) d[i] = g.s_in[i + 1] - g.s_in[i];
  double dmin = 0.0, dmax = 0.0, dmed = 0.0;
  if (!d.empty()) {
    dmin = *std::min_element(d.begin(), d.end());
    dmax = *std::max_element(d.begin(), d.end());
    std::nth_element(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(d.size() / 2), d.end());
    dmed = d[d.size() / 2];
  }
  s += fmt::format("TRACK GEOMETRY FILE {}\n", g.source);
  s += fmt::format("LAYOUT = {}   SAMPLES = {}   FROM {:.3f} TO {:.3f} FT, LENGTH = {:.3f} FT\n",
                   g.layout == TrackGeometry::Layout::per_rail ? "PER RAIL" : "SURFACE/CROSSLEVEL", n,
                   g.s_in.front() / 12.0, g.s_in.back() / 12.0, g.length_in() / 12.0);
  s += fmt::format("SPACING (FT): MEDIAN = {:.4f}   MIN = {:.4f}   MAX = {:.4f}\n", dmed / 12.0, dmin / 12.0,
                   dmax / 12.0);
  for (std::size_t c = 0; c < 4; ++c) {
    const auto& v = g.columns[c];
    const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
    s += fmt::format("{:<20} RMS = {:.4f} IN   MIN = {:.4f} IN   MAX = {:.4f} IN\n", g.names[c], rms(v), *lo, *hi);
  }
  return s;
}

}  // namespace frate

// Curve paths and the cant rail input (frate/track_curves.hpp, docs/curving.md §4).

#include "frate/track_curves.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>

#include <fmt/format.h>

#include "frate/errors.hpp"

namespace frate {

namespace {

// κ of a signed degree of curve (100-ft chord), 1/ft
double kappa_of_degree(double d) {
  if (d == 0.0) return 0.0;
  return std::copysign(1.0 / curving::radius_from_degree_ft(std::abs(d)), d);
}

std::string curve_line(int n, double from_ft, double to_ft, double kappa_max, double cant_max) {
  return fmt::format("  CURVE {}: {:.1f} TO {:.1f} FT, {}-HAND, R = {:.0f} FT ({:.3f} DEG), SUPERELEVATION {:.3f} IN\n", n,
                     from_ft, to_ft, kappa_max > 0 ? "RIGHT" : "LEFT", 1.0 / std::abs(kappa_max),
                     curving::degree_from_radius(1.0 / std::abs(kappa_max)), std::abs(cant_max));
}

}  // namespace

void AlignmentPath::at(double s_ft, double& k, double& e, double& de) const noexcept {
  const AlignmentPoint p = a_.at(s_ft);
  k = p.curvature_per_ft;
  e = p.cant_in;
  de = p.cant_rate_in_per_ft;
}

std::string AlignmentPath::describe() const {
  std::string s = fmt::format(" DESIGNED ALIGNMENT {} ({} ELEMENTS, {:.1f} FT, G = {:g} IN)\n", a_.source(),
                              a_.elements().size(), a_.length_ft(), a_.rail_centres_in());
  int n = 0;
  for (std::size_t i = 0; i < a_.elements().size(); ++i) {
    const AlignmentElement& e = a_.elements()[i];
    const double s0 = a_.element_start_ft(i);
    if (e.kind == AlignmentElement::Kind::spiral)
      s += fmt::format("  SPIRAL: {:.1f} TO {:.1f} FT\n", s0, s0 + e.length_ft);
    else if (e.kind == AlignmentElement::Kind::curve)
      s += curve_line(++n, s0, s0 + e.length_ft, (e.hand == AlignmentElement::Hand::right ? 1.0 : -1.0) / e.radius_ft,
                      e.cant_in);
  }
  return s + "\n";
}

ProfilePath::ProfilePath(std::vector<double> s_ft, std::vector<double> curvature_deg,
                         std::vector<double> superelevation_in, std::string source)
    : s_(std::move(s_ft)), source_(std::move(source)) {
  const std::size_t n = s_.size();
  if (n < 2 || (!curvature_deg.empty() && curvature_deg.size() != n) ||
      (!superelevation_in.empty() && superelevation_in.size() != n))
    throw Error("a curve profile needs at least 2 samples and columns of their size");
  for (std::size_t i = 1; i < n; ++i)
    if (!(s_[i] > s_[i - 1])) throw Error("a curve profile's distances must increase");
  kappa_.assign(n, 0.0);
  cant_.assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    if (!curvature_deg.empty()) kappa_[i] = kappa_of_degree(curvature_deg[i]);
    if (!superelevation_in.empty()) cant_[i] = superelevation_in[i];
  }
}

void ProfilePath::at(double s_ft, double& k, double& e, double& de) const noexcept {
  if (s_ft <= s_.front() || s_ft >= s_.back()) {
    const std::size_t i = s_ft <= s_.front() ? 0 : s_.size() - 1;
    k = kappa_[i], e = cant_[i], de = 0.0;
    return;
  }
  const std::size_t i = static_cast<std::size_t>(std::upper_bound(s_.begin(), s_.end(), s_ft) - s_.begin()) - 1;
  const double h = s_[i + 1] - s_[i], u = (s_ft - s_[i]) / h;
  k = kappa_[i] + u * (kappa_[i + 1] - kappa_[i]);
  de = (cant_[i + 1] - cant_[i]) / h;
  e = cant_[i] + u * (cant_[i + 1] - cant_[i]);
}

std::string ProfilePath::describe() const {
  std::string s = fmt::format(" CURVES IN {} (CURVATURE AND SUPERELEVATION COLUMNS, G = {:g} IN)\n", source_,
                              rail_centres_in());
  int n = 0;
  std::size_t i = 0;
  while (i < s_.size()) {
    if (kappa_[i] == 0.0 && cant_[i] == 0.0) {
      ++i;
      continue;
    }
    const std::size_t b = i;
    double kmax = 0.0, emax = 0.0;
    while (i < s_.size() && (kappa_[i] != 0.0 || cant_[i] != 0.0)) {
      if (std::abs(kappa_[i]) > std::abs(kmax)) kmax = kappa_[i];
      emax = std::max(emax, std::abs(cant_[i]));
      ++i;
    }
    if (kmax != 0.0) s += curve_line(++n, s_[b], s_[i - 1], kmax, emax);
    else s += fmt::format("  SUPERELEVATION ONLY: {:.1f} TO {:.1f} FT, UP TO {:.3f} IN\n", s_[b], s_[i - 1], emax);
  }
  if (n == 0) s += "  NO CURVES (CURVATURE ZERO THROUGHOUT)\n";
  return s + "\n";
}

CantRailInput::CantRailInput(std::shared_ptr<const RailInput> base, std::shared_ptr<const CurvingInput> curving,
                             double half_l_in)
    : base_(std::move(base)), c_(std::move(curving)), half_l_(half_l_in) {}

void CantRailInput::evaluate(double t, RailSample& out) const {
  if (base_) base_->evaluate(t, out);
  else out = RailSample{};
  double k = 0.0, e_ref = 0.0, de_ref = 0.0;
  c_->path->at(c_->distance_ft(t, 0.0), k, e_ref, de_ref);
  const double v_ft = c_->speed(t) / 12.0;  // ds/dt, ft/s
  for (int b = 0; b < 2; ++b) {
    double e = 0.0, de = 0.0;
    c_->path->at(c_->distance_ft(t, b == 0 ? half_l_ : -half_l_), k, e, de);
    const double half = 0.5 * (e - e_ref), half_rate = 0.5 * v_ft * (de - de_ref);
    out.zi[3 * b] += half;
    out.zi[3 * b + 2] -= half;
    out.zid[3 * b] += half_rate;
    out.zid[3 * b + 2] -= half_rate;
  }
}

std::string CantRailInput::describe() const {
  return (base_ ? base_->describe() : std::string("no irregularities")) + ", with the superelevation's cross-level";
}

void put_on_curves(Model& m, std::shared_ptr<const CurvePath> path, double start_ft, bool b_leads) {
  if (!(m.speed_ft_per_s > 0.0))
    throw InputError({m.input.source, 0, 0, "EXCIT", "TSPEED"}, "a run on curves needs the train speed TSPEED > 0");
  auto c = std::make_shared<CurvingInput>();
  c->speed_in_per_s = 12.0 * m.speed_ft_per_s;
  c->accel_in_per_s2 = 12.0 * m.accel_ft_per_s2;
  c->path = std::move(path);
  c->start_ft = start_ft;
  c->b_ahead = b_leads ? 1.0 : -1.0;
  m.curving = c;
  m.rail = std::make_shared<CantRailInput>(m.rail, c, 0.5 * m.input.vehic.l);
}

bool is_alignment_track(const Input& in) {
  const std::string& t = in.excit.track;
  return t.size() > 5 && t.compare(t.size() - 5, 5, ".toml") == 0;
}

std::shared_ptr<const CurvePath> track_file_curves(const Input& in) {
  if (in.excit.track.empty()) return nullptr;
  const std::string path = resolve_track_path(in);
  if (is_alignment_track(in)) return std::make_shared<AlignmentPath>(read_alignment(path));
  {
    // the header alone: the first line that is not blank or a comment
    std::ifstream f(path);
    std::string line;
    while (std::getline(f, line)) {
      const std::size_t a = line.find_first_not_of(" \t\r");
      if (a == std::string::npos || line[a] == '#') continue;
      break;
    }
    std::string lower = line;
    for (char& ch : lower) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
    if (lower.find("curvature") == std::string::npos && lower.find("superelevation") == std::string::npos)
      return nullptr;
  }
  const TrackGeometry g = read_track_geometry(path);
  std::vector<double> s_ft(g.s_in.size());
  for (std::size_t i = 0; i < s_ft.size(); ++i) s_ft[i] = g.s_in[i] / 12.0;
  return std::make_shared<ProfilePath>(std::move(s_ft), g.curvature_deg, g.superelevation_in, in.excit.track);
}

void put_on_track_file_curves(Model& m) {
  std::shared_ptr<const CurvePath> path = track_file_curves(m.input);
  if (!path) return;
  double first_in = 0.0;  // an alignment starts at s = 0
  if (!is_alignment_track(m.input)) first_in = scan_track_geometry(resolve_track_path(m.input)).first_in;
  const TrackSetup setup = track_setup(m.input, first_in);
  put_on_curves(m, std::move(path), (setup.run.start_in - 0.5 * m.input.vehic.l) / 12.0, setup.run.b_leads);
}

}  // namespace frate

#pragma once
// Time-domain runs on curves (docs/curving.md §4): the curve paths (a designed alignment, a
// geometry file's curvature and superelevation columns), the rail input that adds each
// truck's cross-level from the superelevation at its own position, and the model that
// carries both.

#include <memory>
#include <string>
#include <vector>

#include "frate/alignment.hpp"
#include "frate/curving_load.hpp"
#include "frate/model.hpp"
#include "frate/rail_input.hpp"
#include "frate/track_geometry.hpp"

namespace frate {

/// A designed alignment as a curve path.
class AlignmentPath final : public CurvePath {
 public:
  explicit AlignmentPath(Alignment a) : a_(std::move(a)) {}
  void at(double s_ft, double& curvature_per_ft, double& cant_in, double& cant_rate_in_per_ft) const noexcept override;
  std::string describe() const override;
  double rail_centres_in() const noexcept override { return a_.rail_centres_in(); }
  const Alignment& alignment() const { return a_; }

 private:
  Alignment a_;
};

/// Sampled curvature (degree of curve, + right-hand) and superelevation (in, signed as
/// crosslevel) against distance (ft), linear between samples and held beyond the ends.
class ProfilePath final : public CurvePath {
 public:
  /// s_ft strictly increasing, at least 2 samples, the three the same size (a column may be
  /// empty: zero). Throws frate::Error otherwise.
  ProfilePath(std::vector<double> s_ft, std::vector<double> curvature_deg, std::vector<double> superelevation_in,
              std::string source);
  void at(double s_ft, double& curvature_per_ft, double& cant_in, double& cant_rate_in_per_ft) const noexcept override;
  std::string describe() const override;
  double rail_centres_in() const noexcept override { return curving::rail_centres_in; }

 private:
  std::vector<double> s_, kappa_, cant_;
  std::string source_;
};

/// The rail input of a curved track: the base input (the irregularities, or none) plus each
/// truck's cross-level relative to the frame's (the cant at the carbody c.g.): ZI left
/// += ΔE/2, ZI right −= ΔE/2, ΔE = E(s_truck) − E(s_cg), with rates V·dE/ds/2 (a spiral's
/// twist). The rails turn about the track centre line.
class CantRailInput final : public RailInput {
 public:
  CantRailInput(std::shared_ptr<const RailInput> base, std::shared_ptr<const CurvingInput> curving, double half_l_in);
  void evaluate(double t, RailSample& out) const override;
  std::string describe() const override;

 private:
  std::shared_ptr<const RailInput> base_;
  std::shared_ptr<const CurvingInput> c_;
  double half_l_ = 0.0;
};

/// Puts a model (built on straight track) on a curve path: the car's c.g. at `start_ft` at
/// t = 0, at the model's speed (Model::speed_ft_per_s, accel_ft_per_s2), truck B leading
/// when `b_leads`. Sets Model::curving and wraps Model::rail in a CantRailInput.
/// Throws InputError (variable TSPEED) when the model has no speed.
void put_on_curves(Model& m, std::shared_ptr<const CurvePath> path, double start_ft, bool b_leads);

/// True when the deck's track file (EXCIT TRACK) is a designed alignment (`*.toml`, the
/// `[[alignment]]` list of docs/track.md §6): curves without irregularities.
bool is_alignment_track(const Input& in);

/// The curve path of a deck's track file (EXCIT TRACK): an alignment file's elements, a
/// geometry file's curvature and superelevation columns, or null when it has neither (only
/// the header is read then). The model factory
/// puts every model whose track file has them on its curves (build_model(), factory.cpp),
/// the car's c.g. L/2 behind where the track run puts the leading truck.
std::shared_ptr<const CurvePath> track_file_curves(const Input& in);

/// Puts a model built on a deck with a track file on that file's curves, when it has any
/// (put_on_curves, the car's c.g. L/2 behind the leading truck of track_setup()). Nothing
/// when the deck has no track file or the file no curve column.
void put_on_track_file_curves(Model& m);

}  // namespace frate

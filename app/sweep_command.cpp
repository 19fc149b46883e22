// frate sweep: a study over one base deck, on every core and over MPI ranks.
// frate track: the RECSIN inputs of jointed track at a speed.

#include "sweep_command.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <thread>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "frate/errors.hpp"
#include "frate/input.hpp"
#include "frate/pictures.hpp"
#include "frate/sweep.hpp"
#include "frate/track.hpp"
#include "track_command.hpp"

namespace fs = std::filesystem;

namespace {

enum Exit { ok = 0, other = 1, input_error = 2, numerical = 3 };

struct SweepArgs {
  std::string deck;
  std::string study;
  std::string out = "sweep-out";
  std::string program;
  int jobs = 0;
  bool quiet = false;
  bool no_progress = false;
  bool strict = false;
};

struct TrackArgs {
  double speed_mph = 0.0;
  double rail_length_ft = 39.0;
  std::string joints = "staggered";
  std::string deck;
  std::optional<double> truck_spacing_in;
};

std::optional<frate::Program> parse_program(const std::string& s) {
  if (s.empty()) return std::nullopt;
  return s == "FRATF1" ? frate::Program::FRATF1 : frate::Program::FRATX1;
}

std::string upper(std::string s) {
  for (char& ch : s) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  return s;
}

// every frate error to a message and an exit code
template <typename F>
int guarded(bool speak, F&& body) {
  try {
    return body();
  } catch (const frate::InputError& e) {
    if (speak) std::cerr << "frate: " << e.what() << '\n';
    return input_error;
  } catch (const frate::NumericalError& e) {
    if (speak) std::cerr << "frate: " << e.what() << '\n';
    return numerical;
  } catch (const frate::Error& e) {
    if (speak) std::cerr << "frate: " << e.what() << '\n';
    return other;
  } catch (const std::exception& e) {
    if (speak) std::cerr << "frate: internal error: " << e.what() << '\n';
    return other;
  }
}

std::ofstream open_out(const fs::path& p) {
  std::ofstream f(p);
  if (!f) throw frate::IoError(fmt::format("cannot write {}", p.string()));
  return f;
}

std::string case_values(const frate::Study& study, const frate::Case& c) {
  std::string s;
  for (std::size_t j = 0; j < study.variables.size() && j < c.values.size(); ++j)
    s += fmt::format("{}{}={}", j ? ", " : "", study.variables[j].name, c.values[j]);
  return s;
}

int cmd_sweep(const SweepArgs& a) {
  // MPI only when mpirun started us; rank 0 speaks and writes
  std::unique_ptr<frate::MpiSession> mpi;
  const int rc = guarded(true, [&]() -> int {
    if (frate::have_mpi() && frate::mpi_launched()) mpi = std::make_unique<frate::MpiSession>();
    return ok;
  });
  if (rc != ok) return rc;
  const bool root = !mpi || mpi->rank() == 0;

  return guarded(root, [&]() -> int {
    const frate::Input base = frate::read_input(a.deck, parse_program(a.program));
    const frate::Study study = frate::read_study(a.study);
    const std::vector<frate::Case> cases = frate::expand_cases(study);
    const std::vector<frate::MetricInfo> infos = frate::describe_metrics(study, base.program);
    const frate::CaseRunner runner = frate::make_case_runner(base, study);

    int jobs = a.jobs;
    if (jobs <= 0) {
      const int hw = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
      jobs = std::max(1, hw / (mpi ? mpi->local_size() : 1));
    }
    const int ranks = mpi ? mpi->size() : 1;
    if (root && !a.quiet)
      std::cerr << fmt::format("frate sweep: {} cases of {} ({} design), {} rank{} x {} worker{}\n", cases.size(),
                               a.study, frate::design_name(study.design), ranks, ranks == 1 ? "" : "s", jobs,
                               jobs == 1 ? "" : "s");

    // progress on standard error, rank 0 only
    const bool show = root && !a.quiet && !a.no_progress;
    frate::ProgressMeter meter(std::cerr, isatty(fileno(stderr)) != 0, static_cast<int>(cases.size()));
    const auto start = std::chrono::steady_clock::now();
    auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
    frate::ProgressTick tick;
    if (show) tick = [&](int done) { meter.update(done, elapsed()); };

    const std::vector<frate::CaseResult> results =
        mpi ? mpi->run_cases(cases, runner, jobs, tick) : frate::run_cases(cases, runner, jobs, tick);
    if (show) meter.finish(static_cast<int>(cases.size()), elapsed());
    if (!root) return ok;

    // outputs
    std::error_code ec;
    fs::create_directories(a.out, ec);
    if (ec) throw frate::IoError(fmt::format("cannot create {}: {}", a.out, ec.message()));
    {
      auto csv = open_out(fs::path(a.out) / "study.csv");
      frate::write_study_csv(study, cases, results, csv);
    }
    {
      auto js = open_out(fs::path(a.out) / "study.json");
      js << frate::study_json(study, a.deck, infos, cases, results).dump(2) << '\n';
    }
    std::vector<std::string> plots;
    if (frate::is_one_dimensional(study)) {
      if (frate::have_pictures()) plots = frate::write_metric_plots(study, infos, cases, results, a.out);
      else if (!a.quiet) std::cerr << "frate sweep: built without PLplot, no plots\n";
    }

    // the failed cases
    int failed = 0;
    for (std::size_t i = 0; i < results.size(); ++i) {
      const frate::CaseResult& r = results[i];
      if (r.status == frate::CaseStatus::ok) continue;
      if (++failed <= 20 && !a.quiet)
        std::cerr << fmt::format("frate sweep: case {} ({}) {}: {}\n", r.id, case_values(study, cases[i]),
                                 frate::case_status_name(r.status), r.message);
    }
    if (failed > 20 && !a.quiet) std::cerr << fmt::format("frate sweep: ... and {} more failed cases\n", failed - 20);
    if (!a.quiet)
      std::cout << fmt::format("{} cases: {} ok, {} failed; wrote {}/study.csv, study.json{}\n", results.size(),
                               results.size() - static_cast<std::size_t>(failed), failed, a.out,
                               plots.empty() ? std::string()
                               : fmt::format(", {} plot{} (PNG + SVG)", plots.size(), plots.size() == 1 ? "" : "s"));
    return a.strict && failed > 0 ? numerical : ok;
  });
}

int cmd_track(const TrackArgs& a) {
  if (a.deck.empty() && !a.truck_spacing_in) {
    std::cerr << "frate track: the truck spacing is needed: give --deck DECK or --truck-spacing-in L\n";
    return input_error;
  }
  return guarded(true, [&]() -> int {
    frate::JointedTrack track;
    track.speed_mph = a.speed_mph;
    track.rail_length_ft = a.rail_length_ft;
    track.joints = frate::parse_joints(a.joints);
    std::optional<frate::Input> deck;
    double spacing_in = 0.0;
    if (!a.deck.empty()) {
      deck = frate::read_input(a.deck);
      spacing_in = deck->vehic.l;
    }
    if (a.truck_spacing_in) spacing_in = *a.truck_spacing_in;
    const frate::RecsinInputs r = frate::jointed_track_excitation(track, spacing_in);
    const double p2 = deck ? deck->excit.phas[1] : 0.0;
    const double p5 = deck ? deck->excit.phas[4] : 0.0;
    std::cout << fmt::format("! jointed track: {} mph = {:.4f} ft/s, {} ft rail, {} joints, L = {} in ({:.4f} ft)\n",
                             track.speed_mph, frate::mph_to_ft_per_s(track.speed_mph), track.rail_length_ft,
                             frate::joints_name(track.joints), spacing_in, spacing_in / 12.0);
    std::cout << "SINEIN=.F., RECSIN=.T.,\n";
    std::cout << fmt::format("FQ={:.4f}, FQDOT=0., BETA=0.,\n", r.fq_Hz);
    std::cout << fmt::format("PHAS= {:.1f}, {:.1f}, {:.1f}, {:.1f}, {:.1f}, {:.1f},\n", r.phas_deg[0], p2,
                             r.phas_deg[2], r.phas_deg[3], p5, r.phas_deg[5]);
    return ok;
  });
}

}  // namespace

void add_sweep_command(CLI::App& app, int& exit_code) {
  auto sweep_args = std::make_shared<SweepArgs>();
  auto* sweep = app.add_subcommand(
      "sweep", "run a study: the base deck with the study's variables varied, metrics per case in study.csv");
  sweep->add_option("deck", sweep_args->deck, "base namelist deck")->required()->check(CLI::ExistingFile);
  sweep->add_option("study", sweep_args->study, "study file (TOML, see docs/sweep.md)")
      ->required()
      ->check(CLI::ExistingFile);
  sweep->add_option("--out", sweep_args->out, "folder for study.csv, study.json and the plots")
      ->capture_default_str();
  sweep->add_option("--jobs,-j", sweep_args->jobs,
                    "worker threads (per MPI rank); default: the hardware concurrency, shared among the node's ranks")
      ->check(CLI::NonNegativeNumber);
  sweep->add_option("--program", sweep_args->program, "FRATX1 or FRATF1; default: inferred from the deck")
      ->check(CLI::IsMember({"FRATX1", "FRATF1"}, CLI::ignore_case))
      ->transform([](std::string s) { return upper(std::move(s)); });
  sweep->add_flag("--quiet", sweep_args->quiet, "print nothing but errors");
  sweep->add_flag("--no-progress", sweep_args->no_progress, "no progress line on standard error");
  sweep->add_flag("--strict", sweep_args->strict, "exit with 3 when any case failed (default: 0)");
  sweep->callback([sweep_args, &exit_code] { exit_code = cmd_sweep(*sweep_args); });

  auto track_args = std::make_shared<TrackArgs>();
  auto* track = app.add_subcommand(
      "track", "print the EXCIT (RECSIN) inputs of jointed track at a speed; `track random` writes a random track");
  auto* speed = track->add_option("--speed-mph", track_args->speed_mph, "train speed, mph");
  track->add_option("--rail-length-ft", track_args->rail_length_ft, "rail length, ft")->capture_default_str();
  track->add_option("--joints", track_args->joints, "staggered or square")
      ->check(CLI::IsMember({"staggered", "square"}, CLI::ignore_case))
      ->capture_default_str();
  track->add_option("--deck", track_args->deck, "deck whose truck spacing L to use")->check(CLI::ExistingFile);
  track->add_option("--truck-spacing-in", track_args->truck_spacing_in, "truck spacing L, in (instead of --deck)");
  auto* random = add_track_random_command(*track, exit_code);
  track->callback([track_args, speed, random, &exit_code] {
    if (random->parsed()) return;  // `frate track random` ran its own callback
    if (speed->count() == 0) {
      std::cerr << "frate track: --speed-mph is required (or use `frate track random`)\n";
      exit_code = input_error;
      return;
    }
    exit_code = cmd_track(*track_args);
  });
}

// The frate command. Only this layer turns frate::Error into messages and exit
// codes: 0 success, 2 input error, 3 numerical failure, 1 anything else.

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include "frate/compat.hpp"
#include "frate/errors.hpp"
#include "frate/input.hpp"
#include "frate/listing.hpp"
#include "frate/model.hpp"
#include "frate/output.hpp"
#include "frate/pictures.hpp"
#include "frate/run.hpp"
#include "frate/run_options.hpp"
#include "frate/track_geometry.hpp"
#include "criteria_command.hpp"
#include "sweep_command.hpp"

namespace fs = std::filesystem;

namespace {

enum Exit { ok = 0, other = 1, input_error = 2, numerical = 3 };

struct Common {
  std::string deck;
  std::string program;  // empty: inferred
  std::string compat;   // empty or "1981"
};

std::optional<frate::Program> parse_program(const std::string& s) {
  if (s.empty()) return std::nullopt;
  return s == "FRATF1" ? frate::Program::FRATF1 : frate::Program::FRATX1;
}

frate::Fidelity parse_fidelity(const std::string& s) {
  return s == "1981" ? frate::Fidelity::compat1981 : frate::Fidelity::documented;
}

std::string mode_line(frate::Fidelity f) {
  return f == frate::Fidelity::compat1981
             ? "FIDELITY: COMPAT 1981 (REPRODUCES THE 1981 PRINTOUT, QUIRKS INCLUDED)"
             : "FIDELITY: DOCUMENTED MODEL (FRATE " FRATE_VERSION ")";
}

void add_common(CLI::App* cmd, Common& c) {
  cmd->add_option("deck", c.deck, "namelist deck (CDC $GROUP ... $ or Fortran 90 &GROUP ... /)")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--program", c.program,
                  "FRATX1 (boxcar) or FRATF1 (trailer on flatcar); default: inferred from the deck")
      ->check(CLI::IsMember({"FRATX1", "FRATF1"}, CLI::ignore_case))
      ->transform([](std::string s) {
        for (char& ch : s) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
        return s;
      });
  cmd->add_option("--compat", c.compat,
                  "1981: reproduce the 1981 printout, quirks included (default: the documented model)")
      ->check(CLI::IsMember({"1981"}));
}

std::ofstream open_out(const fs::path& p) {
  std::ofstream f(p);
  if (!f) throw frate::IoError(fmt::format("cannot write {}", p.string()));
  return f;
}

// frate run --track FILE --speed-mph V: the deck's EXCIT track variables (docs/track.md)
struct TrackOptions {
  std::string file;
  std::optional<double> speed_mph;
  bool every_step = false;
};

void apply_track_options(frate::Input& input, const TrackOptions& t) {
  if (!t.file.empty()) {
    // relative to where the command runs: made absolute, since TRACK resolves against the deck
    input.excit.track = fs::absolute(t.file).lexically_normal().string();
    input.lines["TRACK"] = 0;
  }
  if (t.speed_mph) {
    input.excit.tspeed = *t.speed_mph;
    input.lines["TSPEED"] = 0;
  }
}

// the input listing, with the track file's statistics when the deck names one
std::string listing_head(const frate::Input& input, frate::Fidelity fid) {
  std::string head = frate::input_listing(input, mode_line(fid));
  if (!input.excit.track.empty()) {
    (void)frate::make_track_rail_input(input);  // the file reads and covers the run
    head += frate::track_listing(frate::read_track_geometry(frate::resolve_track_path(input))) + "\n";
  }
  return head;
}

int cmd_check(const Common& c) {
  const frate::Fidelity fid = parse_fidelity(c.compat);
  const frate::Input input = frate::read_input(c.deck, parse_program(c.program));
  std::cout << listing_head(input, fid);
  return ok;
}

int cmd_run(const Common& c, const std::string& out_dir, bool quiet, const TrackOptions& track,
            const CriteriaOptions& crit) {
  const frate::Fidelity fid = parse_fidelity(c.compat);
  frate::Input input = frate::read_input(c.deck, parse_program(c.program));
  apply_track_options(input, track);
  const frate::CompatProfile profile = frate::compat_profile(fid, input.program);
  const std::string head = listing_head(input, fid);

  // the listing file gets the input echo before the run starts, so that a run
  // that fails keeps what was already written
  std::ofstream listing_file;
  if (!out_dir.empty()) {
    std::error_code ec;
    fs::create_directories(out_dir, ec);
    if (ec) throw frate::IoError(fmt::format("cannot create {}: {}", out_dir, ec.message()));
    listing_file = open_out(fs::path(out_dir) / "listing.txt");
    listing_file << head << std::flush;
  } else if (!quiet) {
    std::cout << head << std::flush;
  }

  const frate::Model model = frate::build_model(input, profile);
  const auto criteria_set = load_criteria_option(crit);  // a bad criteria file stops before the run
  frate::RunOptions options = frate::run_options(input);
  if (track.every_step) {
    options.print_every_steps = 1;
    // a run is held in memory: the same bound on stored frames as run_options()'s
    const frate::StoredFrames n = frate::stored_frames(model.n_steps, model.deltat, options);
    if (n.history + n.debug > frate::max_stored_frames)
      throw frate::InputError({input.source, 0, 0, "CONTRL", "STOPTM"},
                              fmt::format("--every-step would store {} frames, more than {}: shorten "
                                          "STOPTM - STARTM or drop --every-step",
                                          n.history + n.debug, frate::max_stored_frames));
  }
  const frate::Results results = frate::run(model, options);

  const auto channels = frate::selected_channels(input);
  const frate::TimeHistory th = frate::tabulate(model, results, channels);
  std::string body = frate::run_listing(model, results);
  if (!results.failure) body += frate::printer_plots(input, th);
  int criteria_failures = 0;
  if (criteria_set && !results.failure) body += run_criteria(*criteria_set, crit, model, out_dir, criteria_failures);

  if (!out_dir.empty()) {
    listing_file << body << std::flush;
    {
      auto csv = open_out(fs::path(out_dir) / "timehistory.csv");
      frate::write_csv(th, csv);
    }
    {
      auto js = open_out(fs::path(out_dir) / "summary.json");
      js << frate::summary_json(input, profile, results, th).dump(2) << '\n';
    }
    std::vector<std::string> pics;
    if (frate::have_pictures() && !th.t.empty())
      pics = frate::write_group_pictures(input, th, (fs::path(out_dir) / "plots").string());
    if (!quiet) {
      std::cout << fmt::format("wrote {}/listing.txt, timehistory.csv ({} rows, {} channels), summary.json",
                               out_dir, th.t.size(), th.series.size());
      if (!pics.empty()) std::cout << fmt::format(", plots/ ({} PNG + SVG)", pics.size());
      std::cout << '\n';
    }
  } else if (!quiet) {
    std::cout << body;
  }

  if (results.failure) {
    std::cerr << fmt::format("frate: {} (the outputs hold the run up to then)\n", results.failure->message);
    return numerical;
  }
  if (crit.strict && criteria_failures > 0) return k_exit_criteria_failed;
  return ok;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"frate: freight car response analysis (FRATX1 boxcar, FRATF1 trailer on flatcar)"};
  app.set_version_flag("--version", std::string("frate ") + FRATE_VERSION);
  app.require_subcommand(1);
  app.footer(
      "Exit status: 0 success, 2 input error (file, line, group and variable named), "
      "3 numerical failure (time and DOF named; outputs so far kept), 4 a safety criterion failed "
      "(run --criteria --strict), 1 anything else.");

  Common check_opts;
  auto* check = app.add_subcommand("check", "validate a deck and print its input listing");
  add_common(check, check_opts);

  Common run_opts;
  std::string out_dir;
  bool quiet = false;
  auto* run = app.add_subcommand("run", "run a deck: listing, DEBUG blocks, time histories");
  add_common(run, run_opts);
  run->add_option("--out", out_dir,
                  "write listing.txt, timehistory.csv, summary.json and plots/ into this folder");
  run->add_flag("--quiet", quiet, "print nothing on standard output");
  TrackOptions track_opts;
  run->add_option("--track", track_opts.file, "run on this track geometry file (EXCIT TRACK, docs/track.md)")
      ->check(CLI::ExistingFile);
  run->add_option("--speed-mph", track_opts.speed_mph, "train speed on the track, mph (EXCIT TSPEED)");
  run->add_flag("--every-step", track_opts.every_step,
                "store and write every integration step (timehistory.csv at the integration rate), not IPRINT's");
  CriteriaOptions criteria_opts;
  add_criteria_options(run, criteria_opts);

  int sweep_exit = ok;
  add_sweep_command(app, sweep_exit);
  add_regime_command(app, sweep_exit);  // one subcommand runs: they share the exit code

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? ok : input_error;
  }

  try {
    if (*check) return cmd_check(check_opts);
    if (*run) return cmd_run(run_opts, out_dir, quiet, track_opts, criteria_opts);
    return sweep_exit;
  } catch (const frate::InputError& e) {
    std::cerr << "frate: " << e.what() << '\n';
    return input_error;
  } catch (const frate::ModelError& e) {
    // a deck that reads but cannot make a model is an input error too
    std::cerr << "frate: cannot build the model: " << e.what() << '\n';
    return input_error;
  } catch (const frate::NumericalError& e) {
    std::cerr << "frate: " << e.what() << '\n';
    return numerical;
  } catch (const frate::Error& e) {
    std::cerr << "frate: " << e.what() << '\n';
    return other;
  } catch (const std::exception& e) {
    std::cerr << "frate: internal error: " << e.what() << '\n';
    return other;
  }
  return other;
}

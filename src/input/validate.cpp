// validate(): what the model cannot accept (Section 3.4 and the fatal defaults).

#include <algorithm>
#include <cmath>
#include <fmt/format.h>

#include "frate/errors.hpp"
#include "frate/output.hpp"
#include "frate/variables.hpp"
#include "input/variables.hpp"

namespace frate {

namespace {

using detail::VariableInfo;

class Checker {
 public:
  explicit Checker(const Input& in) : in_(in), p_(in.program) {}

  const VariableInfo& var(std::string_view name) const { return *detail::find_variable(name); }

  // 1-based element i of a vector, or a scalar
  double value(std::string_view name, std::size_t i = 1) const {
    return detail::element_value(var(name), in_, i - 1);
  }

  // throws for element index (0-based) of v, naming its deck line
  [[noreturn]] void fail(const VariableInfo& v, std::size_t index, const std::string& problem_tail) const {
    const std::string element = detail::element_name(v, p_, index);
    int line = 0;
    bool assigned = false;
    if (auto it = in_.lines.find(element); it != in_.lines.end()) {
      line = it->second;  // 0 after set_variable()
      assigned = true;
    } else if (auto g = in_.lines.find("$" + std::string(v.group)); g != in_.lines.end()) {
      line = g->second;
    }
    const std::string text = detail::value_text(v, in_, index);
    throw InputError({in_.source, line, 0, std::string(v.group), element},
                     fmt::format("value {}{} {}", text, assigned ? "" : " (the default)", problem_tail));
  }
  [[noreturn]] void fail(std::string_view name, std::size_t i, const std::string& tail) const {
    fail(var(name), i - 1, tail);
  }

  // element i (1-based) must be > 0
  void need_positive(std::string_view name, std::size_t i, const std::string& why) const {
    if (!(value(name, i) > 0.0)) fail(name, i, "must be > 0: " + why);
  }

  void run() const {
    const bool x1 = p_ == Program::FRATX1;
    const std::string prog(program_name(p_));

    // configuration
    const int nmas = in_.vehic.nmas;
    if (x1 && nmas != 3) fail("NMAS", 1, "is not accepted: FRATX1 takes only NMAS = 3");
    if (!x1 && nmas != 3 && nmas != 5 && nmas != 7) {
      fail("NMAS", 1, "is not accepted: FRATF1 takes NMAS = 3, 5 or 7");
    }

    // time stepping
    if (!(in_.contrl.deltat > 0.0)) fail("DELTAT", 1, "must be > 0 (the integration step, s)");
    if (!(in_.contrl.stoptm > 0.0)) fail("STOPTM", 1, "must be > 0 (the simulation stop time, s)");
    // a run is held in memory: bound its length (10^8 steps is about a minute of CPU)
    constexpr double max_steps = 1e8;
    if (in_.contrl.deltat > 0.0 && in_.contrl.stoptm / in_.contrl.deltat > max_steps) {
      fail("STOPTM", 1,
           fmt::format("is too long for DELTAT = {}: the run would take {:.3g} steps, more than "
                       "the 1E8 frate accepts",
                       detail::value_text(var("DELTAT"), in_, 0), in_.contrl.stoptm / in_.contrl.deltat));
    }
    // every real of the time stepping is finite (the table bounds below check the rest)
    for (std::string_view name : {"DELTAT", "STOPTM", "STARTM", "STARDB", "STOPDB"}) {
      if (!std::isfinite(value(name))) fail(name, 1, "is not a finite number");
    }
    if (in_.contrl.debug && in_.contrl.deltat > 0.0 &&
        (std::min(in_.contrl.stopdb, in_.contrl.stoptm) - in_.contrl.stardb) / in_.contrl.deltat > 1e6) {
      // the variable at fault: STARDB when it alone (from 0) makes the window long
      const bool stardb_at_fault =
          in_.contrl.stardb < 0.0 || (std::min(in_.contrl.stopdb, in_.contrl.stoptm) - std::max(in_.contrl.stardb, 0.0)) /
                                             in_.contrl.deltat <= 1e6;
      fail(stardb_at_fault ? "STARDB" : "STOPDB", 1,
           "makes the DEBUG window longer than 1E6 steps: every step in it is listed "
           "(Section 3.3.6 recommends DEBUG be used sparingly)");
    }
    if (in_.contrl.startm > in_.contrl.stoptm) {
      fail("STARTM", 1,
           fmt::format("must not be after STOPTM = {}: no plot data would be stored",
                       detail::value_text(var("STOPTM"), in_, 0)));
    }
    // a run of no whole step stores nothing and says nothing
    const double window = in_.contrl.stoptm - in_.contrl.startm;
    if (in_.contrl.deltat > 0.0 && in_.contrl.deltat >= window) {
      fail("DELTAT", 1,
           fmt::format("must be smaller than STOPTM - STARTM = {:g} s: the run would store no frame "
                       "between STARTM and STOPTM",
                       window));
    }
    // the print schedule (Table 3-2) stores a frame every NPRINT steps: one must fall in the window
    if (in_.contrl.deltat > 0.0 && window > 0.0) {
      const int nprint = print_interval_steps(in_);
      const double h = nprint * in_.contrl.deltat;
      const double eps = 1e-9 * std::max(1.0, std::fabs(in_.contrl.stoptm));
      const double k = std::ceil((in_.contrl.startm - eps) / h);
      if (k * h > in_.contrl.stoptm + eps) {
        fail("IPRINT", 1,
             fmt::format("gives a print interval NPRINT = {} steps = {:g} s (Table 3-2) longer than "
                         "STARTM..STOPTM: no frame would be stored; lower IPRINT or widen the window",
                         nprint, h));
      }
    }

    // body modes
    const int nmodes = in_.modal.nmodes;
    if (x1 && (nmodes < 0 || nmodes > 1)) {
      fail("NMODES", 1, "is out of range: FRATX1 takes NMODES = 0 or 1 (the torsion mode)");
    }
    if (!x1 && (nmodes < 0 || nmodes > 4)) fail("NMODES", 1, "is out of range: FRATF1 takes NMODES = 0..4");

    // table bounds, every element
    for (const VariableInfo& v : detail::variable_table()) {
      if (!v.in(p_)) continue;
      const std::size_t n = static_cast<std::size_t>(v.extent(p_).size());
      for (std::size_t i = 0; i < n; ++i) {
        const double x = detail::element_value(v, in_, i);
        const bool low = v.bound.min_exclusive ? !(x > v.bound.min) : !(x >= v.bound.min);
        if (!std::isfinite(x)) fail(v, i, "is not a finite number");
        if (low || x > v.bound.max) {
          fail(v, i, "must be " + detail::bound_text(v.bound, v.type));
        }
      }
    }

    // masses and inertias the configuration needs
    const std::size_t bodies = x1 ? 3 : static_cast<std::size_t>(nmas);
    const std::size_t inertias = x1 ? 5 : (nmas == 3 ? 5 : nmas == 5 ? 9 : 13);
    const std::string mass_why =
        fmt::format("{}{} needs the masses M(1..{})", prog,
                    x1 ? "" : fmt::format(" with NMAS = {}", nmas), bodies);
    for (std::size_t i = 1; i <= bodies; ++i) need_positive("M", i, mass_why);
    const std::string inert_why =
        fmt::format("{}{} needs the inertias INERT(1..{})", prog,
                    x1 ? "" : fmt::format(" with NMAS = {}", nmas), inertias);
    for (std::size_t i = 1; i <= inertias; ++i) need_positive("INERT", i, inert_why);

    // springs the static deflections divide by
    const std::string k_why = "the static deflections divide by the vertical springs "
                              "K(1), K(3), K(4), K(7), K(9) and K(10)";
    for (std::size_t i : {1, 3, 4, 7, 9, 10}) need_positive("K", i, k_why);
    if (!x1 && nmas >= 5) {
      for (std::size_t i : {13, 15, 18}) {
        need_positive("K", i, "the B trailer (NMAS >= 5) rests on its hitch, tandem and suspension "
                              "springs K(13), K(15) and K(18)");
      }
    }
    if (!x1 && nmas == 7) {
      for (std::size_t i : {21, 23, 26}) {
        need_positive("K", i, "the A trailer (NMAS = 7) rests on its hitch, tandem and suspension "
                              "springs K(21), K(23) and K(26)");
      }
    }
    for (std::size_t i : {1, 3}) {
      need_positive("R", i, "the wheel/rail input roll divides by the wheel spacings R(1) and R(3)");
    }
    if (!x1 && nmas >= 5 && in_.vehic.vl3 + in_.vehic.vl4 == 0.0) {
      fail("VL3", 1, "gives VL3 + VL4 = 0: the B trailer hitch load divides by VL3 + VL4");
    }
    if (!x1 && nmas == 7 && in_.vehic.vl3r + in_.vehic.vl4r == 0.0) {
      fail("VL3R", 1, "gives VL3R + VL4R = 0: the A trailer hitch load divides by VL3R + VL4R");
    }

    // modes in use
    for (std::size_t j = 1; j <= static_cast<std::size_t>(std::max(nmodes, 0)) && j <= 4; ++j) {
      need_positive("RF", j, fmt::format("mode {} is in use (NMODES = {})", j, nmodes));
    }
    if (x1 && nmodes == 1 && in_.vehic.or_[0] == 0.0) {
      fail("OR", 1, "must not be 0: the torsion mode (NMODES = 1) divides by OR(1)");
    }
    if (!x1) {
      const VariableInfo& coef = var("COEF");
      for (std::size_t j = 0; j < static_cast<std::size_t>(std::max(nmodes, 0)) && j < 4; ++j) {
        bool any = false;
        for (std::size_t i = 0; i < 46; ++i) any = any || detail::element_value(coef, in_, j * 46 + i) != 0.0;
        if (!any) {
          fail(coef, j * 46,
               fmt::format("and all of COEF(1..46,{}) are 0: FRATF1 needs a mode shape for each of "
                           "the NMODES = {} modes",
                           j + 1, nmodes));
        }
      }
    }

    // ladings: three springs and dampers each (Z, X, roll)
    for (std::size_t i = 1; i <= 4; ++i) {
      // FRATF1: ladings 1-2 ride in the B trailer, 3-4 in the A trailer
      if (!x1 && (nmas < 5 || (i > 2 && nmas < 7))) {
        if (value("MLAD", i) != 0.0) {
          fail("MLAD", i,
               fmt::format("is a lading in the {} trailer, which NMAS = {} leaves out (Section 5.1): "
                           "set MLAD({}) = 0 or NMAS = {}",
                           i <= 2 ? "B" : "A", nmas, i, i <= 2 ? 5 : 7));
        }
        continue;
      }
      bool springs = false;
      for (std::size_t k = 3 * i - 2; k <= 3 * i; ++k) {
        springs = springs || value("KLAD", k) != 0.0 || value("CLAD", k) != 0.0;
      }
      const bool mass = value("MLAD", i) != 0.0;
      if (!springs && !mass) continue;
      if (springs) {
        need_positive("MLAD", i,
                      fmt::format("lading {} has springs or dampers KLAD/CLAD({}..{})", i, 3 * i - 2, 3 * i));
      }
      need_positive("INLAD", i, fmt::format("lading {} has a mass MLAD({}) > 0", i, i));
      need_positive("KLAD", 3 * i - 2,
                    fmt::format("lading {} (MLAD({}) > 0) rests on its vertical spring KLAD({})", i, i,
                                3 * i - 2));
    }

    // the model numbers its ladings from 1: no gap before a lading that has a mass
    for (std::size_t i = 1; i <= 4; ++i) {
      if (value("MLAD", i) != 0.0) continue;
      for (std::size_t j = i + 1; j <= 4; ++j) {
        if (value("MLAD", j) != 0.0) {
          fail("MLAD", i,
               fmt::format("leaves a gap: lading {} has a mass, and ladings are numbered from 1 "
                           "(MLAD(1..n) > 0): move it to number {}",
                           j, i));
        }
      }
    }

    // excitation
    const bool sine = in_.excit.sinein || in_.excit.recsin || in_.excit.hunt;
    if (sine && !(in_.excit.fq > 0.0)) {
      fail("FQ", 1, "must be > 0 with SINEIN, RECSIN or HUNT (the input frequency)");
    }
    if (in_.excit.pulse) {
      if (!(in_.excit.pl > 0.0)) fail("PL", 1, "must be > 0 with PULSE = .TRUE. (the pulse length)");
      if (!(in_.excit.speed > 0.0)) fail("SPEED", 1, "must be > 0 with PULSE = .TRUE. (the track speed)");
    }
  }

 private:
  const Input& in_;
  Program p_;
};

}  // namespace

void validate(const Input& input) { Checker(input).run(); }

}  // namespace frate

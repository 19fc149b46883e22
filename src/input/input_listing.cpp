// The input listing of Figures 4.6 (FRATX1) and 5.6 (FRATF1).

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fmt/compile.h>
#include <fmt/format.h>
#include <initializer_list>
#include <vector>

#include "frate/listing.hpp"

namespace frate {

namespace {

// F format as the CDC printed it: ".297", "-.500", "19.000", "0.000". When
// `decimals` would lose the value (fewer than about 4 significant digits),
// the E format is printed instead, so that every deck value shows.
std::string fortran_f(double v, int decimals) {
  if (!std::isfinite(v)) return fortran_e(v);
  if (v == 0.0) return fmt::format("{:.{}f}", 0.0, decimals);
  if (std::fabs(v) >= 1e7) return fortran_e(v);  // wider than the CDC's F fields
  std::string s = fmt::format("{:.{}f}", v, decimals);
  const double back = std::strtod(s.c_str(), nullptr);
  if (std::fabs(back - v) > 5e-5 * std::fabs(v)) return fortran_e(v);
  if (s.rfind("0.", 0) == 0) s.erase(0, 1);
  else if (s.rfind("-0.", 0) == 0) s.erase(1, 1);
  return s;
}

std::string logical(bool b) { return b ? "T" : "F"; }

class Listing {
 public:
  void line(std::string_view t = {}) {
    // no trailing blanks
    std::size_t e = t.size();
    while (e > 0 && t[e - 1] == ' ') --e;
    text_.append(t.substr(0, e));
    text_ += '\n';
  }

  // NAME = value
  void item(std::string_view label, const std::string& value) { line(fmt::format("{} = {}", label, value)); }

  // NAME = v1 v2 ... in rows of the given lengths (the last length repeats)
  void row(std::string_view label, const std::vector<std::string>& values, std::initializer_list<std::size_t> per_line,
           std::size_t width = 11) {
    std::vector<std::size_t> lens(per_line);
    std::size_t k = 0, chunk = 0;
    bool first = true;
    while (k < values.size() || first) {
      const std::size_t n = lens[std::min(chunk, lens.size() - 1)];
      std::string s = first ? fmt::format("{:<7}=", label) : std::string(8, ' ');
      for (std::size_t i = 0; i < n && k < values.size(); ++i, ++k) s += fmt::format("{:>{}}", values[k], width);
      line(s);
      first = false;
      ++chunk;
    }
  }

  // NAME1 = v1     NAME2 = v2 [    NAME3 = v3]
  void pairs(std::initializer_list<std::pair<std::string_view, std::string>> items) {
    std::string s;
    for (const auto& [label, value] : items) {
      if (!s.empty()) s += "     ";
      s += fmt::format("{:<7}= {:>11}", label, value);
    }
    line(s);
  }

  std::string take() { return std::move(text_); }

 private:
  std::string text_;
};

template <class Range, class F>
std::vector<std::string> texts(const Range& r, F f) {
  std::vector<std::string> out;
  for (const auto& x : r) out.push_back(f(x));
  return out;
}

std::vector<std::string> e_texts(const auto& r) {
  return texts(r, [](double x) { return fortran_e(x); });
}
std::vector<std::string> f_texts(const auto& r, int decimals) {
  return texts(r, [decimals](double x) { return fortran_f(x, decimals); });
}

void contrl_section(Listing& out, const Input& in) {
  const bool x1 = in.program == Program::FRATX1;
  const Contrl& c = in.contrl;
  out.line("TIME HISTORY RUN PARAMETERS (Namelist CONTRL)");
  out.line();
  out.item("START TIME", fortran_f(c.startm, 3));
  out.item(x1 ? "DELTA T" : "DELTAT", fortran_f(c.deltat, 3));
  out.item(x1 ? "STOP TIME" : "STOPTM", fortran_f(c.stoptm, 3));
  out.item("IPRINT", fmt::format("{}", c.iprint));
  std::string plots;
  for (int p : c.iplot) plots += fmt::format("{}{}", plots.empty() ? "" : " ", p);
  out.item("IPLOT", plots);
  out.item("DEBUG", logical(c.debug));
  out.item("STARDB", fortran_f(c.stardb, 3));
  out.item("STOPDB", fortran_f(c.stopdb, 3));
  out.line();
}

void excit_section(Listing& out, const Input& in) {
  const bool x1 = in.program == Program::FRATX1;
  const int d = x1 ? 3 : 4;  // Fig. 4.6 prints 3 decimals, Fig. 5.6 prints 4
  const Excit& e = in.excit;
  out.line("EXCITATION PARAMETERS (Namelist EXCIT)");
  out.line();
  out.item("SINEIN", logical(e.sinein));
  out.item("RECSIN", logical(e.recsin));
  std::string amp, phas;
  for (double a : e.amp) amp += " " + fortran_f(a, d);
  for (double p : e.phas) phas += " " + fortran_f(p, d);
  out.line("AMP(I) =" + amp);
  out.line("PHAS(I) =" + phas);
  out.item("FQ", fortran_f(e.fq, d));
  out.item("FQDOT", fortran_f(e.fqdot, d));
  out.item("BETA", fortran_f(e.beta, d));
  out.item("DIN", fortran_f(e.din, d));
  out.item("VIN", fortran_f(e.vin, d));
  out.item("GIN", fortran_f(e.gin, d));
  out.item("NDECAY", fmt::format("{}", e.ndecay));
  out.line();
  out.line("SHAPE = S1 + (1 - COS(OMEGA*T/S2))/2 + (1 - EXP(-3.*FQ*T/S3))");
  out.line();
  out.item("S1", fortran_f(e.s1, 4));
  out.line(fmt::format("S2 = {} WHERE S2 = LENGTH OF 1-COS IN CYCLES OF FQ", fortran_f(e.s2, 4)));
  out.line(fmt::format("S3 = {} WHERE S3 = CYCLES OF FQ FOR SHAPE TO REACH .95", fortran_f(e.s3, 4)));
  out.line();
  out.line(fmt::format("PULSE = {}   BFRONT = {}   PL = {}FT   SPEED = {}FT/SEC", logical(e.pulse),
                       logical(e.bfront), fortran_f(e.pl, 4), fortran_f(e.speed, 4)));
  out.line("(NOTE: DIN EQUALS 1/2 PULSE HEIGHT)");
  out.line();
  // Fig. 4.6 prints the creep forces in E format, Fig. 5.6 in F format
  const std::string fcrb = x1 ? fortran_e(e.fcrb) : fortran_f(e.fcrb, 4);
  const std::string fcra = x1 ? fortran_e(e.fcra) : fortran_f(e.fcra, 4);
  out.line(fmt::format("HUNT = {}   FCRB = {}   FCRA = {}", logical(e.hunt), fcrb, fcra));
  out.line(fmt::format("PHASB = {}   PHASA = {}", fortran_f(e.phasb, 4), fortran_f(e.phasa, 4)));
  out.line();
  if (!e.track.empty()) {
    // frate extension (docs/track.md): the file's statistics follow the listing
    out.line(fmt::format("TRACK = '{}'", e.track));
    out.line(fmt::format("TSPEED = {}MPH   TACCEL = {}MPH/SEC   TSTART = {}FT   TWBASE = {}IN", fortran_f(e.tspeed, 4),
                         fortran_f(e.taccel, 4), fortran_f(e.tstart, 4), fortran_f(e.twbase, 4)));
    out.line();
  }
}

void vehic_section(Listing& out, const Input& in) {
  const bool x1 = in.program == Program::FRATX1;
  const Vehic& v = in.vehic;
  const auto E = [](double x) { return fortran_e(x); };
  const auto F = [](double x, int d) { return fortran_f(x, d); };
  out.line("MODEL PARAMETERS (Namelist VEHIC)");
  out.line();
  out.pairs({{"NMAS", fmt::format("{}", v.nmas)}});
  out.row("M", e_texts(v.m), {7});
  out.row("INERT", e_texts(v.inert), {7});
  if (x1) {
    out.row("K", e_texts(v.k), {6});
    out.pairs({{"KLSB", E(v.klsb)}, {"KLSA", E(v.klsa)}});
    out.pairs({{"CLSB", E(v.clsb)}, {"CLSA", E(v.clsa)}});
    out.pairs({{"KCP6", E(v.kcp6)}, {"KCP12", E(v.kcp12)}});
    out.pairs({{"KFCB", E(v.kfcb)}, {"KFCA", E(v.kfca)}});
    out.row("C", e_texts(v.c), {6});
    out.pairs({{"CCP6", E(v.ccp6)}, {"CCP12", E(v.ccp12)}});
    out.pairs({{"CHSB", E(v.chsb)}, {"CHSA", E(v.chsa)}});
    out.pairs({{"GAGEB", F(v.gageb, 3)}, {"GAGEA", F(v.gagea, 3)}});
    out.row("R", f_texts(v.r, 3), {7});
    out.row("OR", f_texts(v.or_, 3), {5});
    out.pairs({{"H", F(v.h, 3)}, {"HAXL", F(v.haxl, 3)}});
    out.line(fmt::format("{:20}     {:<7}= {:>11}", "", "HTRK", F(v.htrk, 3)));
    out.pairs({{"L", F(v.l, 3)}});
    out.pairs({{"GAPB", F(v.gapb, 4)}, {"GAPA", F(v.gapa, 4)}});
    out.pairs({{"FFSB", E(v.ffsb)}, {"FFSA", E(v.ffsa)}});
  } else {
    out.row("K", e_texts(v.k), {6, 6, 8});
    out.pairs({{"XZKMOM", E(v.xzkmom)}, {"XRKMOM", E(v.xrkmom)}});
    out.pairs({{"KCP6", E(v.kcp6)}, {"KCP12", E(v.kcp12)}});
    out.pairs({{"KLSB", E(v.klsb)}, {"KLSA", E(v.klsa)}});
    out.pairs({{"CLSB", E(v.clsb)}, {"CLSA", E(v.clsa)}});
    out.pairs({{"KFCB", E(v.kfcb)}, {"KFCA", E(v.kfca)}});
    out.row("C", e_texts(v.c), {6, 6, 8});
    out.pairs({{"XZCMOM", E(v.xzcmom)}, {"XRCMOM", E(v.xrcmom)}});
    out.pairs({{"CCP6", E(v.ccp6)}, {"CCP12", E(v.ccp12)}});
    out.pairs({{"CHSB", E(v.chsb)}, {"CHSA", E(v.chsa)}});
    out.row("R", f_texts(v.r, 3), {7});
    out.row("OR", f_texts(v.or_, 3), {5});
    out.pairs({{"L", F(v.l, 3)}});
    out.pairs({{"H", F(v.h, 3)}, {"HTRK", F(v.htrk, 3)}, {"HAXL", F(v.haxl, 3)}});
    out.pairs({{"VH", F(v.vh, 3)}, {"VHR", F(v.vhr, 3)}});
    out.pairs({{"VH1", F(v.vh1, 3)}, {"VH1R", F(v.vh1r, 3)}});
    out.pairs({{"VL1", F(v.vl1, 3)}, {"VL1R", F(v.vl1r, 3)}});
    out.pairs({{"VL2", F(v.vl2, 3)}, {"VL2R", F(v.vl2r, 3)}});
    out.pairs({{"VL3", F(v.vl3, 3)}, {"VL3R", F(v.vl3r, 3)}});
    out.pairs({{"VL4", F(v.vl4, 3)}, {"VL4R", F(v.vl4r, 3)}});
    out.pairs({{"GAGEB", F(v.gageb, 3)}, {"GAGEA", F(v.gagea, 3)}});
    out.pairs({{"GAPB", F(v.gapb, 4)}, {"GAPA", F(v.gapa, 4)}});
    out.pairs({{"FFSB", E(v.ffsb)}, {"FFSA", E(v.ffsa)}});
  }
  out.line();
}

void lading_section(Listing& out, const Input& in) {
  const bool x1 = in.program == Program::FRATX1;
  const Vehic& v = in.vehic;
  out.line(x1 ? "LOADING PARAMETERS (Namelist VEHIC, concluded)" : "LADING PARAMETERS (Namelist VEHIC, concluded)");
  out.line();
  out.row("MLAD", e_texts(v.mlad), {4});
  out.row("INLAD", e_texts(v.inlad), {4});
  out.row("DLAD", e_texts(v.dlad), {4});
  out.row("RLAD", e_texts(v.rlad), {4});
  out.row("KLAD", e_texts(v.klad), {6});
  out.row("CLAD", e_texts(v.clad), {6});
  out.row("HL", e_texts(v.hl), {4});
  out.pairs({{"BX", fortran_e(v.bx)}, {"BY", fortran_e(v.by)}, {"BZ", fortran_e(v.bz)}});
  out.line();
}

void modal_section(Listing& out, const Input& in) {
  const bool x1 = in.program == Program::FRATX1;
  const Modal& m = in.modal;
  out.line("NORMAL MODE PARAMETERS (Namelist MODAL)");
  out.line();
  out.pairs({{"NMODES", fmt::format("{}", m.nmodes)}});
  out.row("FREQ", f_texts(m.rf, 3), {4});
  out.row("ZETA", f_texts(m.zeta, 3), {4});
  if (!x1) {
    out.pairs({{"NLOC", fmt::format("{}", m.nloc)}});
    out.line();
    out.line("MODE SHAPES FOLLOW");
    out.line();
    // one row per location, one column per mode (COEF is column-major, 46 x 4)
    const std::size_t rows = 46;
    for (std::size_t i = 0; i < rows; ++i) {
      std::string s;
      for (std::size_t j = 0; j < 4; ++j) {
        const std::size_t k = i + j * rows;
        s += fmt::format("{:>14}", k < m.coef.size() ? fortran_e(m.coef[k], 5) : std::string("0."));
      }
      out.line(s);
    }
  }
  out.line();
}

}  // namespace

std::string fortran_e(double v, int digits) {
  if (std::isnan(v)) return "NaN";
  if (std::isinf(v)) return v > 0 ? "Inf" : "-Inf";
  if (v == 0.0) return "0.";
  digits = std::clamp(digits, 1, 15);
  // round the 15-digit decimal form half up, as the deck's decimal text would
  // round (.566905E-1 -> .56691E-01, not the binary .56690E-01)
  const std::string s = fmt::format(FMT_COMPILE("{:.14e}"), std::fabs(v));
  const std::size_t epos = s.find('e');
  std::string all;
  for (std::size_t i = 0; i < epos; ++i) {
    if (s[i] != '.') all += s[i];
  }
  int exponent = std::atoi(s.c_str() + epos + 1) + 1;
  std::string mantissa = all.substr(0, static_cast<std::size_t>(digits));
  if (static_cast<std::size_t>(digits) < all.size() && all[static_cast<std::size_t>(digits)] >= '5') {
    int k = digits - 1;
    while (k >= 0 && mantissa[static_cast<std::size_t>(k)] == '9') mantissa[static_cast<std::size_t>(k--)] = '0';
    if (k >= 0) {
      ++mantissa[static_cast<std::size_t>(k)];
    } else {
      mantissa.insert(mantissa.begin(), '1');
      mantissa.pop_back();
      ++exponent;
    }
  }
  const char sign = exponent < 0 ? '-' : '+';
  const int a = std::abs(exponent);
  // CDC: E+dd, and for three-digit exponents the E is dropped (.1000+100)
  const std::string exp_text = a < 100 ? fmt::format("E{}{:02d}", sign, a) : fmt::format("{}{:03d}", sign, a);
  return fmt::format("{}.{}{}", v < 0 ? "-" : "", mantissa, exp_text);
}

std::string input_listing(const Input& input, std::string_view mode_line) {
  Listing out;
  out.line(fmt::format("INPUT PARAMETERS FOR {}, RUN NO. {}", program_name(input.program),
                       fortran_f(input.contrl.runo, 2)));
  if (!mode_line.empty()) out.line(mode_line);
  out.line();
  contrl_section(out, input);
  excit_section(out, input);
  vehic_section(out, input);
  // Fig. 4.6 lists the ladings before MODAL, Fig. 5.6 after the mode shapes
  if (input.program == Program::FRATX1) {
    lading_section(out, input);
    modal_section(out, input);
  } else {
    modal_section(out, input);
    lading_section(out, input);
  }
  return out.take();
}

}  // namespace frate

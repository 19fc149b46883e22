// The 1981 rail-input sources (Section 6). The formulas are in sources.hpp.

#include "rail/sources.hpp"

#include <fmt/format.h>

namespace frate::rail {

PeriodicInput::PeriodicInput(const Params& p) : p_(p) {
  for (int i = 0; i < 6; ++i) {
    sin_ph_[i] = std::sin(p.ph_rad[i]);
    cos_ph_[i] = std::cos(p.ph_rad[i]);
  }
}

void PeriodicInput::evaluate(double t, RailSample& out) const {
  out = RailSample{};
  double th, om, omd;
  p_.phase.at(t, th, om, omd);
  if (th > p_.phase.th_end) return;
  double sh, shd;
  p_.phase.shape(t, th, om, sh, shd);
  const double sth = std::sin(th), cth = std::cos(th);
  double fin = 0.0, find = 0.0;
  switch (p_.fin_kind) {
    case Amplitude::displacement: fin = p_.din; break;
    case Amplitude::velocity:
      if (om != 0.0) { fin = p_.vin / om; find = -p_.vin * omd / (om * om); }
      break;
    case Amplitude::acceleration:
      if (om != 0.0) { fin = p_.gin_accel / (om * om); find = -2.0 * p_.gin_accel * omd / (om * om * om); }
      break;
    case Amplitude::none: break;
  }
  for (int i = 0; i < 6; ++i) {
    if (p_.amp[i] == 0.0) continue;
    const double sp = sth * cos_ph_[i] + cth * sin_ph_[i];  // sin(TH + PH)
    const double cp = cth * cos_ph_[i] - sth * sin_ph_[i];  // cos(TH + PH)
    double w, wd;
    if (p_.wave == Wave::sine) {
      w = sp;
      wd = cp * om;
    } else {
      w = std::abs(sp) - 0.5;
      wd = (sp < 0.0 ? -cp : cp) * om;
    }
    out.zi[i] = p_.amp[i] * fin * w * sh;
    out.zid[i] = p_.amp[i] * (find * w * sh + fin * wd * sh + fin * w * shd);
  }
}

std::string PeriodicInput::describe() const {
  return fmt::format("{}, FQ = {:g} Hz", p_.wave == Wave::sine ? "SINEIN" : "RECSIN", p_.phase.fq);
}

void PulseInput::evaluate(double t, RailSample& out) const {
  out = RailSample{};
  for (int b = 0; b < 2; ++b) {
    const double tau = t - (b == 0 ? p_.t0_b : p_.t0_a);
    if (tau < 0.0 || tau > p_.duration) continue;
    const double c = std::cos(p_.omega * tau), s = std::sin(p_.omega * tau);
    for (int j = 0; j < 3; ++j) {
      const int i = 3 * b + j;
      out.zi[i] = p_.amp[i] * p_.din * (1.0 - c);
      out.zid[i] = p_.amp[i] * p_.din * p_.omega * s;
    }
  }
}

std::string PulseInput::describe() const { return fmt::format("PULSE, {:g} s per truck", p_.duration); }

HuntInput::HuntInput(const Params& p)
    : p_(p), sin_phb_(std::sin(p.phasb)), cos_phb_(std::cos(p.phasb)), sin_pha_(std::sin(p.phasa)),
      cos_pha_(std::cos(p.phasa)) {}

void HuntInput::evaluate(double t, RailSample& out) const {
  out = RailSample{};
  double th, om, omd;
  p_.phase.at(t, th, om, omd);
  if (th > p_.phase.th_end) return;
  double sh, shd;
  p_.phase.shape(t, th, om, sh, shd);
  const double sth = std::sin(th), cth = std::cos(th);
  out.creep[0] = p_.fcrb * sh * (sth * cos_phb_ + cth * sin_phb_);
  out.creep[1] = p_.fcra * sh * (sth * cos_pha_ + cth * sin_pha_);
}

std::string HuntInput::describe() const {
  return fmt::format("HUNT, FCRB = {:g} lb, FCRA = {:g} lb", p_.fcrb, p_.fcra);
}

void SumOfInputs::evaluate(double t, RailSample& out) const {
  out = RailSample{};
  if (parts_.empty()) return;
  parts_.front()->evaluate(t, out);
  RailSample part;
  auto add = [](auto& to, const auto& from) {
    for (std::size_t i = 0; i < to.size(); ++i)
      if (from[i] != 0.0) to[i] += from[i];
  };
  for (std::size_t k = 1; k < parts_.size(); ++k) {
    parts_[k]->evaluate(t, part);
    add(out.zi, part.zi);
    add(out.zid, part.zid);
    add(out.creep, part.creep);
  }
}

std::string SumOfInputs::describe() const {
  std::string s;
  for (const auto& p : parts_) s += (s.empty() ? "" : " + ") + p->describe();
  return s;
}

}  // namespace frate::rail

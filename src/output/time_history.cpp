// The channel table of a run, and its CSV and JSON forms.

#include <cmath>
#include <ostream>

#include <nlohmann/json.hpp>
#include <fmt/format.h>

#include "frate/numbers.hpp"
#include "frate/output.hpp"
#include "frate/version.hpp"

namespace frate {

TimeHistory tabulate(const Model& model, const Results& results,
                     const std::vector<const Channel*>& channels) {
  TimeHistory th;
  th.t.reserve(results.history.size());
  for (const FrameView f : results.history) th.t.push_back(f.t);
  th.series.reserve(channels.size());
  for (const Channel* ch : channels) {
    ChannelSeries s;
    s.channel = ch;
    s.values.reserve(results.history.size());
    double sum2 = 0.0, peak = -1.0;
    for (const FrameView f : results.history) {
      const double v = ch->value(model, f);
      s.values.push_back(v);
      sum2 += v * v;
      if (std::abs(v) > peak) peak = std::abs(v), s.t_peak = f.t;
    }
    if (!s.values.empty()) {
      s.min = s.max = s.values.front();
      for (double v : s.values) s.min = std::min(s.min, v), s.max = std::max(s.max, v);
      s.rms = std::sqrt(sum2 / static_cast<double>(s.values.size()));
    }
    th.series.push_back(std::move(s));
  }
  return th;
}

std::string csv_column_name(const Channel& ch) { return fmt::format("{}_{}", ch.key, ch.unit); }

void write_csv_head(std::ostream& out, const std::vector<const Channel*>& channels, const std::string& note) {
  if (!note.empty()) out << "# " << note << '\n';
  out << "time_s";
  for (const Channel* ch : channels) out << ',' << csv_column_name(*ch);
  out << '\n';
}

void write_csv(const TimeHistory& th, std::ostream& out, const std::string& note) {
  std::vector<const Channel*> channels;
  for (const ChannelSeries& s : th.series) channels.push_back(s.channel);
  write_csv_head(out, channels, note);
  for (std::size_t i = 0; i < th.t.size(); ++i) {
    out << shortest(step_time(th.t[i]));
    for (const ChannelSeries& s : th.series) out << ',' << shortest(s.values[i]);
    out << '\n';
  }
}

nlohmann::json summary_json(const Input& input, const CompatProfile& profile,
                            const Results& results, const TimeHistory& th,
                            const SummaryStatistics* every_step, const StoredSchedule* stored) {
  using nlohmann::json;
  json j;
  j["frate_version"] = FRATE_VERSION;
  j["program"] = std::string(program_name(input.program));
  j["deck"] = input.source;
  j["fidelity"] = std::string(fidelity_name(profile.fidelity));
  j["run"] = {{"runo", input.contrl.runo},     {"startm_s", input.contrl.startm},
              {"deltat_s", input.contrl.deltat}, {"stoptm_s", input.contrl.stoptm},
              {"iprint", input.contrl.iprint},  {"nprint", print_interval_steps(input)},
              {"steps", results.steps},         {"stored_frames", th.t.size()}};
  const int every = stored ? stored->every_steps : print_interval_steps(input);
  j["run"]["stored_every_steps"] = every;
  j["run"]["stored_interval_s"] = step_time(every * input.contrl.deltat);
  j["run"]["schedule"] = stored ? stored->rule : schedule_rule(input);
  if (every_step)
    j["statistics"] = {{"over", "every_step"}, {"steps", every_step->steps},
                       {"from_s", every_step->from_s}, {"to_s", every_step->to_s}};
  else
    j["statistics"] = {{"over", "stored_frames"}, {"frames", th.t.size()}};
  const Excit& e = input.excit;
  j["excitation"] = {{"sinein", e.sinein}, {"recsin", e.recsin}, {"pulse", e.pulse},
                     {"hunt", e.hunt},     {"fq_hz", e.fq},       {"fqdot_hz_per_s", e.fqdot},
                     {"beta_oct_per_min", e.beta}, {"din_in", e.din}, {"vin_in_per_s", e.vin},
                     {"gin_g", e.gin},     {"amp", e.amp},        {"phas_deg", e.phas},
                     {"ndecay", e.ndecay}};
  json defl = json::object();
  for (const InitialDeflection& d : results.initial_deflections) defl[d.name] = d.value;
  j["initial_deflections"] = defl;
  json seps = json::array();
  for (const Separation& s : results.separations)
    seps.push_back({{"spring", s.spring},
                    {"t_s", step_time(s.t)},
                    {"kind", s.kind == Separation::Kind::spring ? "spring_force_zero" : "centre_plate_lift"}});
  j["separations"] = seps;
  if (results.failure) {
    j["failure"] = {{"t_s", step_time(results.failure->t)}, {"dof", results.failure->dof},
                    {"message", results.failure->message}};
  } else {
    j["failure"] = nullptr;
  }
  json chans = json::array();
  for (const ChannelSeries& s : every_step ? every_step->series : th.series) {
    chans.push_back({{"key", std::string(s.channel->key)},
                     {"group", s.channel->group},
                     {"curve", s.channel->curve},
                     {"title", std::string(s.channel->title)},
                     {"unit", std::string(s.channel->unit)},
                     {"min", s.min},
                     {"max", s.max},
                     {"rms", s.rms},
                     {"t_peak_s", step_time(s.t_peak)}});
  }
  j["channels"] = chans;
  return j;
}

}  // namespace frate

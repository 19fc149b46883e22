// Criteria over a run: a Simulator whose observer feeds the evaluator every accepted
// step (nothing stored but the signals the criteria need), or a stored history.

#include "frate/criteria.hpp"
#include "frate/model.hpp"
#include "frate/run.hpp"
#include "frate/run_criteria.hpp"
#include "frate/run_options.hpp"
#include "frate/simulator.hpp"

namespace frate::criteria {

RunOptions every_step_options(const Model& model) {
  RunOptions o = run_options(model.input);
  o.print_every_steps = 1;
  o.store_from_s = 0.0;
  o.store_to_s = model.input.contrl.stoptm;
  o.debug_frames = false;
  return o;
}

CriteriaReport evaluate_results(const CriteriaSet& set, const Model& model, const Results& every_step,
                                double speed_ft_per_s, const StaticLoads& statics) {
  CriteriaEvaluator ev(set, model, model.deltat, speed_ft_per_s, statics);
  ev.judge_from(model.input.contrl.startm);
  for (const FrameView f : every_step.history) ev.push(f);
  CriteriaReport r = ev.finish();
  r.interrupted = every_step.interrupted || every_step.failure.has_value();
  return r;
}

CriteriaReport evaluate_run(const CriteriaSet& set, const Model& model, double speed_ft_per_s,
                            const std::atomic<bool>* cancel) {
  CriteriaEvaluator ev(set, model, model.deltat, speed_ft_per_s);
  ev.judge_from(model.input.contrl.startm);
  Simulator sim(model);
  CriteriaFeed feed(ev);
  feed.on_frame(0, sim.frame());  // the initial (static) frame, step 0
  const bool done = sim.advance_to(model.n_steps, feed, cancel);
  CriteriaReport r = ev.finish();
  r.interrupted = !done;
  return r;
}

}  // namespace frate::criteria

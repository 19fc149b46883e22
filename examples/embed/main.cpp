// Embedding frate: read a deck's text, build the model, run it, print the peak
// carbody roll. Built against the installed package (find_package(frate)).
//   embed_frate examples/fradx1.nml
#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>

#include <frate/channels.hpp>
#include <frate/errors.hpp>
#include <frate/input.hpp>
#include <frate/model.hpp>
#include <frate/run.hpp>
#include <frate/run_options.hpp>
#include <frate/version.hpp>

int main(int argc, char** argv) {
  if (argc != 2) return std::cerr << "usage: embed_frate DECK\n", 2;
  std::ifstream file(argv[1]);
  std::stringstream text;
  text << file.rdbuf();
  try {
    const frate::Input input = frate::parse_input(text.str(), argv[1]);
    const frate::Model model = frate::build_model(input, frate::compat_profile(frate::Fidelity::documented, input.program));
    const frate::Results results = frate::run(model, frate::run_options(input));
    const frate::Channel* roll = frate::find_channel(input.program, "3.4");  // ROLL RESPONSE, CARBODY CG, deg
    double peak = 0.0, t_peak = 0.0;
    for (const frate::FrameView f : results.history)  // the print schedule
      if (const double v = std::abs(roll->value(model, f)); v > peak) peak = v, t_peak = f.t;
    std::cout << "frate " << frate::version << ": peak carbody roll " << peak << " deg at t = " << t_peak << " s\n";
  } catch (const frate::Error& e) {
    return std::cerr << "embed_frate: " << e.what() << '\n', 1;
  }
}

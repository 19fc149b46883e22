#pragma once
// frate curve (app/curve_command.cpp): steady curving and the 213.57 check (docs/curving.md).

namespace CLI {
class App;
}

/// Adds `curve`; its callback sets exit_code.
void add_curve_command(CLI::App& app, int& exit_code);

#pragma once
// The `frate hunting` subcommand (issue 20): the linear critical speed of a wheelset vehicle
// over a speed grid, and with --nonlinear the speed where its limit cycle dies on a ramp
// (docs/hunting.md). app/main.cpp calls add_hunting_command() before parsing.

namespace CLI {
class App;
}

/// Adds "hunting" to `app`; its exit code goes to `exit_code` (0 ok, 2 input, 3 numerical).
void add_hunting_command(CLI::App& app, int& exit_code);

#pragma once
// The `frate modes`, `frate fresp` and `frate converge` subcommands (issue 14).
// app/main.cpp calls add_linear_commands() before parsing; each subcommand runs from
// its CLI11 callback, catches every frate error itself and leaves the exit code in
// `exit_code` (0 ok, 1 other, 2 input error, 3 numerical).

namespace CLI {
class App;
}

/// Adds "modes", "fresp" and "converge" to `app`. `exit_code` must outlive app.parse().
void add_linear_commands(CLI::App& app, int& exit_code);

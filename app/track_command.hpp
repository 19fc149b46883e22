#pragma once
// frate track random (app/track_command.cpp).

namespace CLI {
class App;
}

/// Adds `random` under the `track` subcommand; its callback sets exit_code. Returns it.
CLI::App* add_track_random_command(CLI::App& track, int& exit_code);

#pragma once
// What the command does before and around writing its outputs: the folder
// rule (another run's files are refused unless --force; an input is never
// overwritten), the interruption flag set by SIGINT / SIGTERM, and a checked
// standard output.

#include <atomic>
#include <filesystem>
#include <string>
#include <vector>

namespace frate::cli {

/// Set by SIGINT / SIGTERM once install_interrupt_handlers() ran; given to
/// RunOptions::cancel and to the sweep.
const std::atomic<bool>* interrupt_flag();

/// Installs the handlers (idempotent). A second signal while stopping kills at once.
void install_interrupt_handlers();

/// The signal that set the flag (SIGINT or SIGTERM), 0 when none.
int interrupt_signal();

/// 130 after SIGINT, 143 after SIGTERM (128 + the signal), as a shell reports it.
int interrupted_exit_code();

/// Prepares `dir` for a command's outputs:
///  - refuses (InputError naming the path) an output that resolves to one of
///    `inputs` (the deck, the study), always, even with --force;
///  - refuses a folder holding another run's outputs (any of `names`, or any
///    file under plots/) unless `force`; with `force` those are removed first,
///    so none of them can look current;
///  - creates the folder. Throws IoError when it cannot.
/// `names` are the file names the command writes there.
void prepare_output_dir(const std::filesystem::path& dir, const std::vector<std::string>& names,
                        const std::vector<std::string>& inputs, bool force);

/// Flushes standard output; IoError "cannot write standard output: REASON" on failure.
void flush_stdout();

}  // namespace frate::cli

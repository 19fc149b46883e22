#pragma once
// Where this process's copy of the frate library lives, so that the parts an
// install puts beside it (the shipped criteria sets, the picture plugin and
// helper) are found from an installed command, the Python module or the build tree.

#include <filesystem>
#include <vector>

namespace frate::detail {

/// The file that holds the library's code: the program, or the shared object (the
/// Python module) it is linked into; for a statically linked program, the program
/// (/proc/self/exe). Empty when neither can be told.
std::filesystem::path code_file();

/// The folder of `file` (its links resolved) and its parents up to 4 levels: where
/// bin/../share/frate, bin/../lib/frate and the like are looked for.
std::vector<std::filesystem::path> folders_up_from(const std::filesystem::path& file);

}  // namespace frate::detail

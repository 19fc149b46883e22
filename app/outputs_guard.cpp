#include "outputs_guard.hpp"

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <iostream>

#include <fmt/format.h>

#include "frate/errors.hpp"

namespace fs = std::filesystem;

namespace frate::cli {

namespace {

std::atomic<bool> g_interrupted{false};
volatile std::sig_atomic_t g_signal = 0;

extern "C" void on_signal(int sig) {
  if (g_interrupted.load()) {
    // the second ^C: stop now, the default way
    std::signal(sig, SIG_DFL);
    std::raise(sig);
    return;
  }
  g_signal = sig;
  g_interrupted.store(true);
}

bool same_file(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec)) return fs::equivalent(a, b, ec);
  return fs::weakly_canonical(a, ec) == fs::weakly_canonical(b, ec);
}

}  // namespace

static_assert(std::atomic<bool>::is_always_lock_free, "the signal handler needs a lock-free flag");

const std::atomic<bool>* interrupt_flag() { return &g_interrupted; }

void install_interrupt_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART: a blocked write returns
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  // a file over the size limit (ulimit -f) is a write error to report, not a kill
  std::signal(SIGXFSZ, SIG_IGN);
}

int interrupt_signal() { return static_cast<int>(g_signal); }

int interrupted_exit_code() { return 128 + (g_signal ? static_cast<int>(g_signal) : SIGINT); }

void prepare_output_dir(const fs::path& dir, const std::vector<std::string>& names,
                        const std::vector<std::string>& inputs, bool force) {
  // an input is never an output, whatever --force says
  std::vector<fs::path> outputs{dir};
  for (const std::string& n : names) outputs.push_back(dir / n);
  for (const std::string& in : inputs) {
    for (const fs::path& out : outputs) {
      if (same_file(out, in))
        throw InputError({in, 0, 0, "", ""},
                         fmt::format("the output {} is this input file: frate never overwrites an input "
                                     "(choose another --out folder)",
                                     out.string()));
    }
  }

  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw IoError(fmt::format("cannot write into {}: it is not a folder", dir.string()));
  // another run's outputs
  std::vector<fs::path> found;
  for (const std::string& n : names)
    if (fs::exists(fs::symlink_status(dir / n, ec))) found.push_back(dir / n);
  if (!found.empty() && !force) {
    std::string list;
    for (std::size_t i = 0; i < found.size() && i < 4; ++i) list += (i ? ", " : "") + found[i].filename().string();
    if (found.size() > 4) list += ", ...";
    throw InputError({dir.string(), 0, 0, "", ""},
                     fmt::format("the folder holds another run's outputs ({}); give --force to replace them, "
                                 "or choose another --out folder",
                                 list));
  }
  for (const fs::path& p : found) {
    fs::remove_all(p, ec);
    if (ec) throw IoError(fmt::format("cannot remove {}: {}", p.string(), ec.message()));
  }
  fs::create_directories(dir, ec);
  if (ec) throw IoError(fmt::format("cannot create {}: {}", dir.string(), ec.message()));
}

void flush_stdout() {
  errno = 0;
  std::cout.flush();
  if (!std::cout || std::fflush(stdout) != 0 || std::ferror(stdout)) {
    const int err = errno;
    std::cout.clear();
    throw IoError(fmt::format("cannot write standard output: {}", err ? std::strerror(err) : "write error"));
  }
}

}  // namespace frate::cli

// Picture plots: PNG and SVG through the PLplot plugin (frate_plplot.so),
// loaded with dlopen the first time a picture is asked for. The library and
// the frate command never link PLplot themselves, so a start maps no PLplot,
// cairo, pango or X libraries (README, "Start-up").

#include "frate/pictures.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <unistd.h>

#include <fmt/format.h>

#include "frate/errors.hpp"
#include "plugins/plplot_abi.hpp"

#ifndef FRATE_PLUGIN_BUILD_DIR
#define FRATE_PLUGIN_BUILD_DIR ""
#endif
#ifndef FRATE_PLUGIN_LIBDIR
#define FRATE_PLUGIN_LIBDIR "lib"
#endif
#ifndef FRATE_PLUGIN_INSTALL_DIR
#define FRATE_PLUGIN_INSTALL_DIR ""
#endif

namespace frate {

namespace {

struct Plugin {
  PlplotRenderFn render = nullptr;
  std::string error;  // why it could not be loaded
};

// where the plugin may be: $FRATE_PLPLOT_PLUGIN alone when set; else beside
// the file that holds this code (the program, or the Python module) and in
// LIBDIR/frate/ of it and of its parents up to 4 levels (bin/../lib/frate for
// an installed command, lib/python3/dist-packages/frate/../../../frate for the
// installed Python module, build/ for the module in build/python/frate); then
// the install and build folders this library was configured with
std::vector<std::filesystem::path> candidates() {
  namespace fs = std::filesystem;
  std::vector<fs::path> out;
  if (const char* p = std::getenv("FRATE_PLPLOT_PLUGIN"); p && *p) {
    out.emplace_back(p);
    return out;
  }
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&have_pictures), &info) && info.dli_fname && *info.dli_fname) {
    std::error_code ec;
    fs::path self = fs::canonical(fs::path(info.dli_fname), ec);
    if (ec) self = fs::path(info.dli_fname);
    fs::path dir = self.parent_path();
    for (int up = 0; up <= 4 && !dir.empty(); ++up, dir = dir.parent_path()) {
      out.push_back(dir / k_plplot_plugin_file);
      out.push_back(dir / FRATE_PLUGIN_LIBDIR / "frate" / k_plplot_plugin_file);
      if (std::string_view(FRATE_PLUGIN_LIBDIR) != "lib") out.push_back(dir / "lib" / "frate" / k_plplot_plugin_file);
      if (dir == dir.root_path()) break;
    }
  }
  for (const char* d : {FRATE_PLUGIN_INSTALL_DIR, FRATE_PLUGIN_BUILD_DIR})
    if (*d) out.push_back(fs::path(d) / k_plplot_plugin_file);
  return out;
}

Plugin load() {
  Plugin p;
  const auto paths = candidates();
  for (const auto& path : paths) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) continue;
    void* h = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!h) {
      const char* e = dlerror();
      p.error = fmt::format("cannot load {}: {}", path.string(), e ? e : "unknown error");
      return p;
    }
    auto abi = reinterpret_cast<PlplotAbiFn>(dlsym(h, "frate_plplot_abi"));
    auto render = reinterpret_cast<PlplotRenderFn>(dlsym(h, "frate_plplot_render"));
    if (!abi || !render || abi() != k_plplot_plugin_abi) {
      p.error = fmt::format("{} is not a frate picture plugin of interface {} (rebuild it)", path.string(),
                            k_plplot_plugin_abi);
      dlclose(h);
      return p;
    }
    p.render = render;  // kept loaded for the life of the process
    return p;
  }
  if (const char* env = std::getenv("FRATE_PLPLOT_PLUGIN"); env && *env)
    p.error = fmt::format("FRATE_PLPLOT_PLUGIN names {}, which does not exist", env);
  else
    p.error = fmt::format("no {} (frate was built without PLplot, or the plugin is not installed); "
                          "looked beside {} and in {} other places; set FRATE_PLPLOT_PLUGIN to its path",
                          k_plplot_plugin_file, paths.empty() ? std::string("?") : paths.front().parent_path().string(),
                          paths.empty() ? 0 : paths.size() - 1);
  return p;
}

const Plugin& plugin() {
  static const Plugin p = load();  // thread-safe, once
  return p;
}

}  // namespace

bool have_pictures() { return plugin().render != nullptr; }

std::string pictures_unavailable_reason() { return plugin().render ? std::string() : plugin().error; }

void write_plot(const PlotSpec& spec, const std::string& path_base) {
  const Plugin& p = plugin();
  if (!p.render) throw IoError(fmt::format("cannot write {}.png: {}", path_base, p.error));
  const std::filesystem::path base(path_base);
  if (base.has_parent_path()) {
    std::error_code ec;
    std::filesystem::create_directories(base.parent_path(), ec);
    if (ec) throw IoError(fmt::format("cannot create {}: {}", base.parent_path().string(), ec.message()));
  }
  // each picture to a temporary beside it, renamed once PLplot has closed it:
  // a picture that exists is whole (PLplot reports no write errors, so an empty
  // file is taken for one)
  const std::string tmp = fmt::format(".tmp.{}", static_cast<long>(::getpid()));
  auto drop = [&] {
    std::error_code ec;
    for (const char* ext : {".png", ".svg"}) std::filesystem::remove(path_base + ext + tmp, ec);
  };
  // PLplot keeps global state: one picture at a time in a process
  static std::mutex one_at_a_time;
  const std::lock_guard<std::mutex> lock(one_at_a_time);
  for (const auto& [device, ext] : {std::pair{"pngcairo", ".png"}, std::pair{"svgcairo", ".svg"}}) {
    char error[512] = {0};
    const std::string file = path_base + ext + tmp;
    if (p.render(&spec, device, file.c_str(), error, sizeof error) != 0) {
      drop();
      throw IoError(fmt::format("cannot write {}{}: PLplot: {}", path_base, ext, error));
    }
  }
  for (const char* ext : {".png", ".svg"}) {
    std::error_code ec;
    if (std::filesystem::file_size(path_base + ext + tmp, ec) == 0 || ec) {
      drop();
      throw IoError(fmt::format("cannot write {}{}: PLplot wrote nothing (is the disk full?)", path_base, ext));
    }
  }
  for (const char* ext : {".png", ".svg"}) {
    std::error_code ec;
    std::filesystem::rename(path_base + ext + tmp, path_base + ext, ec);
    if (ec) {
      drop();
      throw IoError(fmt::format("cannot write {}{}: {}", path_base, ext, ec.message()));
    }
  }
}

}  // namespace frate

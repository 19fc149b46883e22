#include "core/code_location.hpp"

#include <dlfcn.h>

#include <system_error>

namespace frate::detail {

std::filesystem::path code_file() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&code_file), &info) && info.dli_fname && *info.dli_fname)
    return info.dli_fname;
  std::error_code ec;  // a static program: dladdr knows no objects
  std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::path() : self;
}

std::vector<std::filesystem::path> folders_up_from(const std::filesystem::path& file) {
  std::vector<std::filesystem::path> out;
  if (file.empty()) return out;
  std::error_code ec;
  std::filesystem::path resolved = std::filesystem::canonical(file, ec);
  if (ec) resolved = file;
  std::filesystem::path dir = resolved.parent_path();
  for (int up = 0; up <= 4 && !dir.empty(); ++up, dir = dir.parent_path()) {
    out.push_back(dir);
    if (dir == dir.root_path()) break;
  }
  return out;
}

}  // namespace frate::detail

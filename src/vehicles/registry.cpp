// The vehicle registry (frate/vehicle_registry.hpp). The kinds frate is built with are the
// one list below; a kind of a program's own is added at run time.

#include "frate/vehicle_registry.hpp"

#include <array>
#include <atomic>
#include <mutex>

#include <fmt/format.h>

#include "frate/errors.hpp"

namespace frate {

// Each built-in kind's entry, defined in its folder (src/vehicles/<name>/kind.cpp).
namespace vehicles {
const VehicleKind& fratx1_kind();
const VehicleKind& fratf1_kind();
const VehicleKind& vehicle_file_kind();
const VehicleKind& wheelset_kind();
}  // namespace vehicles

namespace {

constexpr std::size_t max_kinds = 64;

bool same_name(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const auto up = [](char c) { return c >= 'a' && c <= 'z' ? static_cast<char>(c - 'a' + 'A') : c; };
    if (up(a[i]) != up(b[i])) return false;
  }
  return true;
}

/// Entries are written once, before the count that publishes them: lookups take no lock.
struct Table {
  std::array<std::atomic<const VehicleKind*>, max_kinds> kinds{};
  std::atomic<std::size_t> count{0};
  std::mutex writers;

  void add(const VehicleKind& k) {
    const std::size_t n = count.load(std::memory_order_relaxed);
    kinds[n].store(&k, std::memory_order_relaxed);
    count.store(n + 1, std::memory_order_release);
  }

  Table() {
    // the built-in kinds, in the order of the Program ids of input.hpp; then the vehicle file
    // (docs/vehicle.md), id 2, which reads into FRATX1's variables and builds its vehicle
    add(vehicles::fratx1_kind());
    add(vehicles::fratf1_kind());
    add(vehicles::vehicle_file_kind());
    add(vehicles::wheelset_kind());  // id 3: a wheelset file (docs/hunting.md)
  }
};

Table& table() {
  static Table t;
  return t;
}

}  // namespace

Program register_vehicle_kind(const VehicleKind& kind) {
  Table& t = table();
  if (kind.name.empty() || kind.build == nullptr || kind.channels == nullptr || kind.group_titles == nullptr ||
      (kind.deck == nullptr && kind.file == nullptr))
    throw Error(fmt::format("vehicle kind '{}' is incomplete: it needs a name, a builder, its channels and group "
                            "titles, and a reader (a deck format or a file format)",
                            kind.name));
  const std::lock_guard<std::mutex> lock(t.writers);
  const std::size_t n = t.count.load(std::memory_order_acquire);
  for (std::size_t i = 0; i < n; ++i) {
    if (same_name(t.kinds[i].load(std::memory_order_relaxed)->name, kind.name))
      throw Error(fmt::format("vehicle kind '{}' is registered already", kind.name));
  }
  if (n == max_kinds) throw Error(fmt::format("vehicle kind '{}': no room for more than {} kinds", kind.name, max_kinds));
  t.add(kind);
  return static_cast<Program>(n);
}

const VehicleKind& vehicle_kind(Program id) {
  Table& t = table();
  const auto i = static_cast<std::size_t>(id);
  if (static_cast<int>(id) < 0 || i >= t.count.load(std::memory_order_acquire))
    throw Error(fmt::format("no vehicle kind has the id {}", static_cast<int>(id)));
  return *t.kinds[i].load(std::memory_order_relaxed);
}

std::optional<Program> find_vehicle_kind(std::string_view name) {
  Table& t = table();
  const std::size_t n = t.count.load(std::memory_order_acquire);
  for (std::size_t i = 0; i < n; ++i) {
    if (same_name(t.kinds[i].load(std::memory_order_relaxed)->name, name)) return static_cast<Program>(i);
  }
  return std::nullopt;
}

Program vehicle_kind_id(std::string_view name) {
  if (const auto id = find_vehicle_kind(name)) return *id;
  std::string names;
  for (const std::string& n : vehicle_kind_names()) names += (names.empty() ? "" : ", ") + n;
  throw Error(fmt::format("no vehicle kind is named '{}'; the kinds are {}", name, names));
}

std::vector<Program> vehicle_kinds() {
  const std::size_t n = table().count.load(std::memory_order_acquire);
  std::vector<Program> out;
  for (std::size_t i = 0; i < n; ++i) out.push_back(static_cast<Program>(i));
  return out;
}

std::vector<std::string> vehicle_kind_names() {
  std::vector<std::string> out;
  for (Program p : vehicle_kinds()) out.emplace_back(vehicle_kind(p).name);
  return out;
}

std::string_view program_name(Program p) { return vehicle_kind(p).name; }

}  // namespace frate

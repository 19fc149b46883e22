// The time history as HDF5, written as the run goes (frate/hdf5_output.hpp).

#include "frate/hdf5_output.hpp"

#include <hdf5.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <span>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include <fmt/format.h>

#include "frate/channels.hpp"
#include "frate/compat.hpp"
#include "frate/errors.hpp"
#include "frate/track_geometry.hpp"
#include "frate/version.hpp"

namespace fs = std::filesystem;

namespace frate {

namespace {

// the most specific and the outermost message of HDF5's error stack
herr_t collect(unsigned n, const H5E_error2_t* e, void* data) {
  auto* out = static_cast<std::pair<std::string, std::string>*>(data);
  if (n == 0) out->first = e->desc ? e->desc : "";
  out->second = e->desc ? e->desc : "";
  return 0;
}

std::string hdf5_reason() {
  std::pair<std::string, std::string> m;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_UPWARD, collect, &m);
  H5Eclear2(H5E_DEFAULT);
  if (m.first.empty()) return "HDF5 error";
  if (m.second.empty() || m.second == m.first) return "HDF5: " + m.first;
  return "HDF5: " + m.second + ": " + m.first;
}

// an id closed when it goes out of scope (H5Idec_ref closes any kind)
struct Id {
  hid_t id = H5I_INVALID_HID;
  Id() = default;
  explicit Id(hid_t i) : id(i) {}
  Id(const Id&) = delete;
  Id& operator=(const Id&) = delete;
  Id(Id&& o) noexcept : id(o.id) { o.id = H5I_INVALID_HID; }
  Id& operator=(Id&& o) noexcept {
    if (this != &o) {
      if (id >= 0) H5Idec_ref(id);
      id = o.id;
      o.id = H5I_INVALID_HID;
    }
    return *this;
  }
  ~Id() {
    if (id >= 0) H5Idec_ref(id);
  }
};

std::string utc_now() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

}  // namespace

// deflate's fastest level: on shuffled doubles it keeps nearly all of level 4's gain
constexpr unsigned deflate_level = 1;

struct Hdf5History::Impl {
  const Model& m;
  RunOptions window;
  std::span<const Channel> channels;
  fs::path target, temp;
  Id file;
  std::vector<Id> sets;        // time_s, then one per channel
  std::vector<double> buffer;  // per dataset, chunk_rows values
  std::size_t filled = 0, rows = 0;
  double t_first = 0.0, t_last = 0.0;
  std::string error;           // the first failure; later writes are skipped
  bool committed = false;

  Impl(const Model& model, const RunOptions& w, fs::path t)
      : m(model), window(w), channels(all_channels(model.input)), target(std::move(t)) {}

  [[noreturn]] void fail(const std::string& why) const {
    throw IoError(fmt::format("cannot write {}: {}", target.string(), why));
  }
  void check(herr_t r) const {
    if (r < 0) fail(hdf5_reason());
  }
  hid_t checked(hid_t id) const {
    if (id < 0) fail(hdf5_reason());
    return id;
  }

  void text_attribute(hid_t on, const char* name, const std::string& value) const {
    if (H5Aexists(on, name) > 0) check(H5Adelete(on, name));
    Id type(checked(H5Tcopy(H5T_C_S1)));
    check(H5Tset_size(type.id, H5T_VARIABLE));
    check(H5Tset_cset(type.id, H5T_CSET_UTF8));
    Id space(checked(H5Screate(H5S_SCALAR)));
    Id attr(checked(H5Acreate2(on, name, type.id, space.id, H5P_DEFAULT, H5P_DEFAULT)));
    const char* p = value.c_str();
    check(H5Awrite(attr.id, type.id, &p));
  }
  void number_attribute(hid_t on, const char* name, double value) const {
    if (H5Aexists(on, name) > 0) check(H5Adelete(on, name));
    Id space(checked(H5Screate(H5S_SCALAR)));
    Id attr(checked(H5Acreate2(on, name, H5T_IEEE_F64LE, space.id, H5P_DEFAULT, H5P_DEFAULT)));
    check(H5Awrite(attr.id, H5T_NATIVE_DOUBLE, &value));
  }
  void integer_attribute(hid_t on, const char* name, long long value) const {
    if (H5Aexists(on, name) > 0) check(H5Adelete(on, name));
    Id space(checked(H5Screate(H5S_SCALAR)));
    Id attr(checked(H5Acreate2(on, name, H5T_STD_I64LE, space.id, H5P_DEFAULT, H5P_DEFAULT)));
    check(H5Awrite(attr.id, H5T_NATIVE_LLONG, &value));
  }

  Id dataset(hid_t where, const std::string& name) const {
    const hsize_t zero = 0, unlimited = H5S_UNLIMITED, chunk = chunk_rows;
    Id space(checked(H5Screate_simple(1, &zero, &unlimited)));
    Id dcpl(checked(H5Pcreate(H5P_DATASET_CREATE)));
    check(H5Pset_chunk(dcpl.id, 1, &chunk));
    check(H5Pset_shuffle(dcpl.id));
    check(H5Pset_deflate(dcpl.id, deflate_level));
    // whole chunks are written once: no chunk cache
    Id dapl(checked(H5Pcreate(H5P_DATASET_ACCESS)));
    check(H5Pset_chunk_cache(dapl.id, 0, 0, 1.0));
    return Id(checked(H5Dcreate2(where, name.c_str(), H5T_IEEE_F64LE, space.id, H5P_DEFAULT, dcpl.id, dapl.id)));
  }

  void create() {
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors are thrown, not printed
    // HDF5's free lists (memory it keeps for reuse) held to 256 KB each kind, 1.5 MB in all
    check(H5set_free_list_limits(1 << 18, 1 << 16, 1 << 18, 1 << 16, 1 << 18, 1 << 16));
    if (H5Zfilter_avail(H5Z_FILTER_DEFLATE) <= 0) fail("this libhdf5 has no deflate filter");
    temp = target;
    temp += fmt::format(".tmp.{}", static_cast<long>(::getpid()));
    std::error_code ec;
    fs::remove(temp, ec);  // a temporary left by a killed process of the same id
    // the metadata cache (chunk indexes) held to a fixed size, so that memory does not grow with
    // the run's chunks (HDF5's adaptive default grows to 32 MB)
    Id fapl(checked(H5Pcreate(H5P_FILE_ACCESS)));
    H5AC_cache_config_t mdc{};
    mdc.version = H5AC__CURR_CACHE_CONFIG_VERSION;
    check(H5Pget_mdc_config(fapl.id, &mdc));
    mdc.set_initial_size = true;
    mdc.initial_size = 1u << 20;
    mdc.min_size = 1u << 18;
    mdc.max_size = 1u << 20;
    check(H5Pset_mdc_config(fapl.id, &mdc));
    // the 1.10 format: a chunk index made for appending (extensible array), not a B-tree
    check(H5Pset_libver_bounds(fapl.id, H5F_LIBVER_V110, H5F_LIBVER_V110));
    file = Id(checked(H5Fcreate(temp.c_str(), H5F_ACC_EXCL, H5P_DEFAULT, fapl.id)));
    const hid_t root = file.id;
    text_attribute(root, "format", "frate-timehistory");
    integer_attribute(root, "format_version", 1);
    text_attribute(root, "frate_version", FRATE_VERSION);
    text_attribute(root, "program", std::string(program_name(m.program)));
    text_attribute(root, "fidelity", std::string(fidelity_name(m.compat.fidelity)));
    text_attribute(root, "deck", m.input.source);
    number_attribute(root, "deltat_s", m.deltat);
    number_attribute(root, "startm_s", window.store_from_s);
    number_attribute(root, "stoptm_s", window.store_to_s);
    integer_attribute(root, "every_steps", 1);
    text_attribute(root, "track", m.input.excit.track.empty() ? std::string() : resolve_track_path(m.input));
    number_attribute(root, "tspeed_mph", m.input.excit.track.empty() ? 0.0 : m.input.excit.tspeed);
    text_attribute(root, "created_utc", utc_now());
    text_attribute(root, "status", "running");

    sets.push_back(dataset(root, "time_s"));
    text_attribute(sets.back().id, "unit", "s");
    Id group(checked(H5Gcreate2(root, "channels", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT)));
    for (const Channel& c : channels) {
      sets.push_back(dataset(group.id, std::string(c.key)));
      const hid_t d = sets.back().id;
      text_attribute(d, "unit", std::string(c.unit));
      text_attribute(d, "title", std::string(c.title));
      text_attribute(d, "key", std::string(c.key));
      integer_attribute(d, "group", c.group);
      integer_attribute(d, "curve", c.curve);
    }
    buffer.assign(sets.size() * chunk_rows, 0.0);
  }

  // a fixed-length byte-string dataset (numpy 'S'), as pandas writes an index of str
  void string_dataset(hid_t where, const char* name, const std::vector<std::string_view>& items) const {
    std::size_t width = 1;
    for (std::string_view k : items) width = std::max(width, k.size());
    std::string bytes(items.size() * width, '\0');
    for (std::size_t i = 0; i < items.size(); ++i) bytes.replace(i * width, items[i].size(), items[i]);
    Id type(checked(H5Tcopy(H5T_C_S1)));
    check(H5Tset_size(type.id, width));
    check(H5Tset_strpad(type.id, H5T_STR_NULLPAD));
    const hsize_t n = items.size();
    Id space(checked(H5Screate_simple(1, &n, nullptr)));
    Id d(checked(H5Dcreate2(where, name, type.id, space.id, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT)));
    if (n > 0) check(H5Dwrite(d.id, type.id, H5S_ALL, H5S_ALL, H5P_DEFAULT, bytes.data()));
    text_attribute(d.id, "kind", "string");
  }

  // /timehistory: pandas' "fixed" frame layout (pandas/io/pytables.py, FrameFixed), whose
  // data are hard links to /time_s (the index, axis1) and /channels/<key> (one block of one
  // column each), so that pandas.read_hdf(path) reads the file and nothing is stored twice
  void pandas_frame() const {
    const hid_t root = file.id;
    Id g(checked(H5Gcreate2(root, "timehistory", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT)));
    text_attribute(g.id, "pandas_type", "frame");
    text_attribute(g.id, "pandas_version", "0.15.2");
    text_attribute(g.id, "encoding", "UTF-8");
    text_attribute(g.id, "errors", "strict");
    integer_attribute(g.id, "ndim", 2);
    integer_attribute(g.id, "nblocks", static_cast<long long>(channels.size()));
    text_attribute(g.id, "axis0_variety", "regular");
    text_attribute(g.id, "axis1_variety", "regular");
    std::vector<std::string_view> keys;
    for (const Channel& c : channels) keys.push_back(c.key);
    string_dataset(g.id, "axis0", keys);
    text_attribute(sets.front().id, "kind", "float");
    text_attribute(sets.front().id, "name", "time_s");
    check(H5Lcreate_hard(root, "time_s", g.id, "axis1", H5P_DEFAULT, H5P_DEFAULT));
    for (std::size_t i = 0; i < channels.size(); ++i) {
      const std::string block = fmt::format("block{}", i);
      text_attribute(g.id, (block + "_items_variety").c_str(), "regular");
      string_dataset(g.id, (block + "_items").c_str(), {keys[i]});
      check(H5Lcreate_hard(root, fmt::format("channels/{}", keys[i]).c_str(), g.id, (block + "_values").c_str(),
                           H5P_DEFAULT, H5P_DEFAULT));
    }
  }

  void flush() {
    if (filled == 0) return;
    const hsize_t start = rows, count = filled, size = rows + filled;
    Id memory(checked(H5Screate_simple(1, &count, nullptr)));
    for (std::size_t k = 0; k < sets.size(); ++k) {
      const hid_t d = sets[k].id;
      check(H5Dset_extent(d, &size));
      Id space(checked(H5Dget_space(d)));
      check(H5Sselect_hyperslab(space.id, H5S_SELECT_SET, &start, nullptr, &count, nullptr));
      check(H5Dwrite(d, H5T_NATIVE_DOUBLE, memory.id, space.id, H5P_DEFAULT, buffer.data() + k * chunk_rows));
    }
    rows += filled;
    filled = 0;
  }
};

Hdf5History::Hdf5History(const Model& m, const RunOptions& window, fs::path target)
    : impl_(std::make_unique<Impl>(m, window, std::move(target))) {
  try {
    impl_->create();
  } catch (...) {
    impl_->sets.clear();
    impl_->file = Id();
    std::error_code ec;
    fs::remove(impl_->temp, ec);
    throw;
  }
}

Hdf5History::~Hdf5History() {
  if (impl_->committed) return;
  impl_->sets.clear();
  impl_->file = Id();
  std::error_code ec;
  fs::remove(impl_->temp, ec);
}

void Hdf5History::on_frame(long, const FrameView& f) {
  Impl& s = *impl_;
  if (!s.error.empty() || !in_window(f.t, s.window.store_from_s, s.window.store_to_s)) return;
  if (s.rows + s.filled == 0) s.t_first = f.t;
  s.t_last = f.t;
  double* column = s.buffer.data() + s.filled;
  column[0] = f.t;
  for (std::size_t c = 0; c < s.channels.size(); ++c)
    column[(c + 1) * chunk_rows] = s.channels[c].value(s.m, f);
  if (++s.filled < chunk_rows) return;
  try {  // an observer does not throw into the run: the error waits for commit()
    s.flush();
  } catch (const IoError& e) {
    s.error = e.what();
  }
}

void Hdf5History::commit(std::string_view status) {
  Impl& s = *impl_;
  if (!s.error.empty()) throw IoError(s.error);
  s.flush();
  const hid_t root = s.file.id;
  s.integer_attribute(root, "rows", static_cast<long long>(s.rows));
  s.number_attribute(root, "t_first_s", s.t_first);
  s.number_attribute(root, "t_last_s", s.t_last);
  s.text_attribute(root, "status", std::string(status));
  s.pandas_frame();
  s.sets.clear();
  s.check(H5Fclose(s.file.id));
  s.file.id = H5I_INVALID_HID;
  std::error_code ec;
  fs::rename(s.temp, s.target, ec);
  if (ec) s.fail(ec.message());
  s.committed = true;
}

std::size_t Hdf5History::rows() const { return impl_->rows + impl_->filled; }
std::size_t Hdf5History::buffer_bytes() const { return impl_->buffer.size() * sizeof(double); }
const fs::path& Hdf5History::target() const { return impl_->target; }

}  // namespace frate

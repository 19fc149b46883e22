// parse_track_geometry / scan_track_geometry / read_track_geometry: the CSV format of
// docs/track.md, one line at a time (track_csv.hpp).

#include <algorithm>
#include <bit>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>

#include <fcntl.h>
#include <unistd.h>

#include <fmt/format.h>

#include "frate/errors.hpp"
#include "frate/track_geometry.hpp"
#include "track/track_csv.hpp"

namespace frate {

namespace {
// a rail offset or gauge value beyond 1000 in (25 m), or a distance beyond 10^12 in
// (15.8 million miles), is no track (docs/reliability.md, Bounded inputs)
constexpr double k_max_track_value_in = 1000.0;
constexpr double k_max_track_distance_in = 1e12;
}  // namespace

namespace track {

namespace {

constexpr double in_per_ft = 12.0;
constexpr double in_per_m = 1.0 / 0.0254;  // exact: 1 in = 25.4 mm
constexpr double in_per_mm = 1.0 / 25.4;
constexpr std::size_t k_buffer = 1u << 20;

// one field of a row: its text and 1-based column of its first character
struct Field {
  std::string_view text;
  int column = 0;
};

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

// the fields of one line, split at commas, blanks around each trimmed: the first
// out.size() of them into out; returns how many there are
template <std::size_t N>
std::size_t split(std::string_view line, std::array<Field, N>& out) {
  std::size_t start = 0, n = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    const std::string_view raw = line.substr(start, comma == std::string_view::npos ? line.size() - start : comma - start);
    std::size_t lead = 0;
    while (lead < raw.size() && (raw[lead] == ' ' || raw[lead] == '\t')) ++lead;
    if (n < N) out[n] = {trim(raw), static_cast<int>(start + lead + 1)};
    ++n;
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return n;
}

std::string lower(std::string_view s) {
  std::string r(s);
  for (char& c : r) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return r;
}

// the columns a header may name
struct Known {
  std::string_view name;
  TrackGeometry::Layout layout;
  int slot;  // place in layout order; -1: the distance
};
constexpr std::array<Known, 11> known{{
    {"distance", TrackGeometry::Layout::per_rail, -1},
    {"left_vertical", TrackGeometry::Layout::per_rail, 0},
    {"right_vertical", TrackGeometry::Layout::per_rail, 1},
    {"left_alignment", TrackGeometry::Layout::per_rail, 2},
    {"right_alignment", TrackGeometry::Layout::per_rail, 3},
    {"surface", TrackGeometry::Layout::surface_crosslevel, 0},
    {"crosslevel", TrackGeometry::Layout::surface_crosslevel, 1},
    {"alignment", TrackGeometry::Layout::surface_crosslevel, 2},
    {"gauge", TrackGeometry::Layout::surface_crosslevel, 3},
    // the designed curve, beside either layout
    {"curvature", TrackGeometry::Layout::per_rail, k_curvature_slot},
    {"superelevation", TrackGeometry::Layout::per_rail, k_superelevation_slot},
}};

constexpr std::string_view layouts_text =
    "the columns are distance_ft|m and either left_vertical, right_vertical, left_alignment, right_alignment "
    "or surface, crosslevel, alignment, gauge, each _in|mm (docs/track.md)";

// a number as the C locale writes it; nullopt when the field is not one
std::optional<double> number(std::string_view s) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  double x = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), x);
  if (s.empty() || end != s.data() + s.size()) return std::nullopt;
  if (ec == std::errc::result_out_of_range) return std::numeric_limits<double>::infinity();
  if (ec != std::errc()) return std::nullopt;
  return x;
}

InputError fail(const std::string& file, int line, int column, std::string_view variable, const std::string& problem) {
  return InputError(SourceLocation{file, line, column, "", std::string(variable)}, problem);
}

}  // namespace

bool skip_line(std::string_view line, const std::string& file, int line_no) {
  const std::string_view body = trim(line);
  if (body.empty() || body.front() == '#') return true;  // blank lines and comments
  for (std::size_t i = 0; i < line.size(); ++i) {
    const auto c = static_cast<unsigned char>(line[i]);
    if (c == 0 || (c < 0x20 && c != '\t' && c != '\r'))
      throw fail(file, line_no, static_cast<int>(i + 1), "", fmt::format("control byte 0x{:02X}: not a text file", c));
  }
  return false;
}

void parse_header(std::string_view line, const std::string& file, int line_no, TrackColumnMap& map,
                  std::string& distance_name, std::array<std::string, 4>& names, TrackGeometry::Layout& layout_out) {
  std::array<Field, 8> fields;
  const std::size_t n = split(line, fields);
  std::optional<TrackGeometry::Layout> layout;
  std::array<bool, 6> filled{};
  bool distance = false;
  map = TrackColumnMap{};
  for (std::size_t c = 0; c < std::min<std::size_t>(n, fields.size()); ++c) {
    const Field& f = fields[c];
    const std::string cell = lower(f.text);
    const std::size_t us = cell.rfind('_');
    const std::string name = us == std::string::npos ? cell : cell.substr(0, us);
    const std::string unit = us == std::string::npos ? std::string() : cell.substr(us + 1);
    // a known name without a unit
    if (std::any_of(known.begin(), known.end(), [&](const Known& x) { return x.name == cell; }))
      throw fail(file, line_no, f.column, f.text,
                 fmt::format("column '{}' has no unit: write {}_{}", f.text, cell,
                             cell == "distance" ? "ft or _m" : cell == "curvature" ? "deg" : "in or _mm"));
    const auto k = std::find_if(known.begin(), known.end(), [&](const Known& x) { return x.name == name; });
    if (k == known.end())
      throw fail(file, line_no, f.column, f.text, fmt::format("unknown column '{}': {}", f.text, layouts_text));
    double factor = 0.0;
    if (k->slot < 0) {
      if (unit == "ft") factor = in_per_ft;
      else if (unit == "m") factor = in_per_m;
      else
        throw fail(file, line_no, f.column, f.text,
                   fmt::format("unknown unit '{}' in column '{}': distance is in ft or m", unit, f.text));
      if (distance) throw fail(file, line_no, f.column, f.text, "the distance column appears twice");
      distance = true;
      map.distance_unit = unit;
      distance_name = std::string(f.text);
    } else if (k->slot == k_curvature_slot) {
      if (unit != "deg")
        throw fail(file, line_no, f.column, f.text,
                   fmt::format("unknown unit '{}' in column '{}': curvature is in deg (the degree of curve, "
                               "100-ft chord)", unit, f.text));
      factor = 1.0;
      if (filled[k_curvature_slot]) throw fail(file, line_no, f.column, f.text, "column 'curvature' appears twice");
      filled[k_curvature_slot] = true;
    } else {
      if (unit == "in") factor = 1.0;
      else if (unit == "mm") factor = in_per_mm;
      else
        throw fail(file, line_no, f.column, f.text,
                   fmt::format("unknown unit '{}' in column '{}': geometry is in in or mm", unit, f.text));
      if (k->slot < 4) {
        if (layout && *layout != k->layout)
          throw fail(file, line_no, f.column, f.text, fmt::format("column '{}' mixes the two layouts: {}", f.text, layouts_text));
        layout = k->layout;
      }
      auto& done = filled[static_cast<std::size_t>(k->slot)];
      if (done) throw fail(file, line_no, f.column, f.text, fmt::format("column '{}' appears twice", name));
      done = true;
      if (k->slot < 4) names[static_cast<std::size_t>(k->slot)] = std::string(f.text);
    }
    // seven known, distinct columns at most: an eighth has been refused above as a repeat
    const auto i = static_cast<std::size_t>(map.count++);
    map.slot[i] = k->slot;
    map.factor[i] = factor;
    map.header[i] = std::string(f.text);
  }
  if (!distance) throw fail(file, line_no, 1, "", fmt::format("the header has no distance column: {}", layouts_text));
  if (!layout || std::find(filled.begin(), filled.begin() + 4, false) != filled.begin() + 4) {
    std::string missing;
    for (const Known& k : known) {
      if (k.slot < 0 || k.slot >= 4 || (layout && k.layout != *layout) || (!layout && k.layout != TrackGeometry::Layout::per_rail)) continue;
      if (!filled[static_cast<std::size_t>(k.slot)]) missing += fmt::format("{}{}", missing.empty() ? "" : ", ", k.name);
    }
    throw fail(file, line_no, 1, "", fmt::format("the header lacks {}: {}", missing, layouts_text));
  }
  layout_out = *layout;
}

void parse_row(std::string_view line, const std::string& file, int line_no, const TrackColumnMap& map,
               double prev_s_in, int prev_line, Row& row) {
  std::array<Field, 8> fields;
  const std::size_t n = split(line, fields);
  const auto cols = static_cast<std::size_t>(map.count);
  if (n != cols)
    throw fail(file, line_no, n > cols ? fields[cols].column : static_cast<int>(line.size()) + 1, "",
               fmt::format("{} fields, the header has {} columns", n, cols));
  for (std::size_t c = 0; c < cols; ++c) {
    const Field& f = fields[c];
    const std::optional<double> x = number(f.text);
    if (!x)
      throw fail(file, line_no, f.column, map.header[c],
                 f.text.empty() ? std::string("empty field: every sample needs every column")
                                : fmt::format("'{}' is not a number", f.text));
    if (!std::isfinite(*x))
      throw fail(file, line_no, f.column, map.header[c], fmt::format("'{}' is not a finite number: fill or cut the dropout", f.text));
    const double v = *x * map.factor[c];
    // bounds no track comes near, so that sums of squares over any route stay finite
    if (std::fabs(v) > (map.slot[c] < 0 ? k_max_track_distance_in : k_max_track_value_in))
      throw fail(file, line_no, f.column, map.header[c],
                 fmt::format("'{}' is out of range: a track file's {} are at most {:g} {} in magnitude", f.text,
                             map.slot[c] < 0 ? "distances" : "offsets",
                             (map.slot[c] < 0 ? k_max_track_distance_in : k_max_track_value_in) / map.factor[c],
                             map.slot[c] < 0 ? map.distance_unit : (map.factor[c] == 1.0 ? "in" : "mm")));
    if (map.slot[c] == k_curvature_slot && !(std::fabs(v) < 180.0))
      throw fail(file, line_no, f.column, map.header[c],
                 fmt::format("'{}' is not a degree of curve (|D| < 180 deg)", f.text));
    if (map.slot[c] < 0) {
      if (prev_line >= 0 && !(v > prev_s_in))
        throw fail(file, line_no, f.column, map.header[c],
                   fmt::format("the distance {} {} does not increase (the sample before, line {}, is at {:g} {})", f.text,
                               map.distance_unit, prev_line, prev_s_in / map.factor[c], map.distance_unit));
      row.s_in = v;
    } else {
      row.v[static_cast<std::size_t>(map.slot[c])] = v;
    }
  }
}

LineReader::LineReader(const std::string& path) : path_(path), buf_(k_buffer) {
  fd_ = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd_ < 0) throw IoError(fmt::format("cannot read track file '{}': {}", path, std::strerror(errno)));
}

LineReader::~LineReader() {
  if (fd_ >= 0) ::close(fd_);
}

void LineReader::seek(std::uint64_t offset, int line_no) {
  begin_ = end_ = 0;
  file_pos_ = offset;
  eof_ = false;
  line_no_ = line_no - 1;
  line_offset_ = offset;
}

void LineReader::fill() {
  // keep the unread bytes, read behind them
  if (begin_ > 0) {
    std::memmove(buf_.data(), buf_.data() + begin_, end_ - begin_);
    end_ -= begin_;
    begin_ = 0;
  }
  while (end_ < buf_.size()) {
    const ssize_t r = ::pread(fd_, buf_.data() + end_, buf_.size() - end_, static_cast<off_t>(file_pos_));
    if (r < 0) {
      if (errno == EINTR) continue;
      throw IoError(fmt::format("cannot read track file '{}': {}", path_, std::strerror(errno)));
    }
    if (r == 0) {
      eof_ = true;
      return;
    }
    end_ += static_cast<std::size_t>(r);
    file_pos_ += static_cast<std::uint64_t>(r);
    return;
  }
}

bool LineReader::next(std::string_view& line) {
  while (true) {
    const char* b = buf_.data() + begin_;
    const void* nl = std::memchr(b, '\n', end_ - begin_);
    if (nl != nullptr || (eof_ && end_ > begin_)) {
      const std::size_t len = nl ? static_cast<std::size_t>(static_cast<const char*>(nl) - b) : end_ - begin_;
      line = std::string_view(b, len);
      line_offset_ = file_pos_ - (end_ - begin_);
      begin_ += nl ? len + 1 : len;
      ++line_no_;
      return true;
    }
    if (eof_) return false;
    if (begin_ == 0 && end_ == buf_.size())
      throw InputError(SourceLocation{path_, line_no_ + 1, 0, "", ""},
                       fmt::format("a line longer than {} bytes: not a geometry file", buf_.size()));
    fill();
  }
}

namespace {

// The spacings of a file in bins of equal value (to 24 bits, coarser past 65,536 bins):
// the median, and the first gap, with bounded memory.
class SpacingHistogram {
 public:
  void add(double d, std::size_t order, int line, int line_before) {
    Bin& b = bins_[key(d)];
    if (b.count == 0) b.first = {d, order, line, line_before};
    if (b.count == 0 || d > b.max.d) b.max = {d, order, line, line_before};
    ++b.count;
    ++total_;
    if (bins_.size() > 65536) coarsen();
  }
  std::size_t total() const { return total_; }
  // the spacing of rank total/2 in ascending order
  double median() const {
    std::size_t seen = 0;
    for (const auto& [k, b] : bins_) {
      seen += b.count;
      if (seen > total_ / 2) return b.first.d;
    }
    return 0.0;
  }
  struct Occurrence {
    double d = 0.0;
    std::size_t order = 0;
    int line = 0, line_before = 0;
  };
  // the first spacing above limit (in file order, exact unless the bins were coarsened)
  std::optional<Occurrence> first_above(double limit) const {
    std::optional<Occurrence> r;
    for (const auto& [k, b] : bins_) {
      const Occurrence* o = b.first.d > limit ? &b.first : b.max.d > limit ? &b.max : nullptr;
      if (o && (!r || o->order < r->order)) r = *o;
    }
    return r;
  }

 private:
  struct Bin {
    std::size_t count = 0;
    Occurrence first, max;
  };
  std::uint32_t key(double d) const {
    std::uint32_t bits = std::bit_cast<std::uint32_t>(static_cast<float>(d));
    if (drop_ > 0) bits = (bits >> drop_) << drop_;
    return bits;  // positive floats sort as their bits
  }
  void coarsen() {
    drop_ += 4;
    std::map<std::uint32_t, Bin> merged;
    for (const auto& [k, b] : bins_) {
      Bin& m = merged[key(b.first.d)];
      if (m.count == 0 || b.first.order < m.first.order) m.first = b.first;
      if (m.count == 0 || b.max.d > m.max.d) m.max = b.max;
      m.count += b.count;
    }
    bins_.swap(merged);
  }
  std::map<std::uint32_t, Bin> bins_;
  std::size_t total_ = 0;
  int drop_ = 0;
};

// the statistics and checks of one pass, row by row
class SummaryBuilder {
 public:
  SummaryBuilder(TrackSummary& s, const TrackReadOptions& opt) : s_(s), opt_(opt) {}
  void add(const Row& r, int line, std::uint64_t offset) {
    const std::size_t i = s_.samples;
    if (i % TrackSummary::k_track_checkpoint_every == 0) s_.checkpoints.push_back({offset, line, i, r.s_in});
    if (i == 0) {
      s_.first_in = r.s_in;
      for (std::size_t c = 0; c < 4; ++c) s_.columns[c].min = s_.columns[c].max = r.v[c];
    } else {
      const double d = r.s_in - s_.last_in;
      if (opt_.max_gap_in > 0.0 && d > opt_.max_gap_in) gap(d, line, prev_line_, opt_.max_gap_in);
      s_.spacing_min_in = i == 1 ? d : std::min(s_.spacing_min_in, d);
      s_.spacing_max_in = i == 1 ? d : std::max(s_.spacing_max_in, d);
      spacings_.add(d, i, line, prev_line_);
    }
    for (std::size_t c = 0; c < 4; ++c) {
      TrackColumnStats& st = s_.columns[c];
      st.sum_sq += r.v[c] * r.v[c];
      st.min = std::min(st.min, r.v[c]);
      st.max = std::max(st.max, r.v[c]);
    }
    s_.last_in = r.s_in;
    prev_line_ = line;
    ++s_.samples;
  }
  // the checks that need the whole file
  void finish(int last_line) {
    if (s_.samples < 4)
      throw fail(s_.source, last_line, 0, "",
                 fmt::format("{} sample{}: a geometry file needs at least 4", s_.samples, s_.samples == 1 ? "" : "s"));
    s_.spacing_median_in = spacings_.median();
    const double limit = opt_.max_gap_in > 0.0 ? opt_.max_gap_in : opt_.gap_factor * s_.spacing_median_in;
    if (const auto g = spacings_.first_above(limit)) gap(g->d, g->line, g->line_before, limit);
  }
  int prev_line() const { return prev_line_; }

 private:
  [[noreturn]] void gap(double d, int line, int line_before, double limit) const {
    std::size_t dcol = 0;
    while (s_.map.slot[dcol] >= 0) ++dcol;
    const double to_unit = s_.map.factor[dcol];
    const std::string& dunit = s_.map.distance_unit;
    const std::string rule = opt_.max_gap_in > 0.0
                                 ? fmt::format("the limit {:g} {}", limit / to_unit, dunit)
                                 : fmt::format("{:g} x the median spacing {:g} {} ({:g} {})", opt_.gap_factor,
                                               s_.spacing_median_in / to_unit, dunit, limit / to_unit, dunit);
    throw fail(s_.source, line, 0, s_.map.header[dcol],
               fmt::format("gap: {:g} {} from the sample before (line {}) is more than {}; fill the gap or split the file",
                           d / to_unit, dunit, line_before, rule));
  }
  TrackSummary& s_;
  const TrackReadOptions& opt_;
  SpacingHistogram spacings_;
  int prev_line_ = -1;
};

// one pass over lines from `next(line, offset)`: the header, then rows to `sink(row, line)`
template <class Next, class Sink>
TrackSummary pass(const std::string& file, const TrackReadOptions& opt, Next&& next, Sink&& sink) {
  TrackSummary s;
  s.source = file;
  SummaryBuilder b(s, opt);
  bool have_header = false;
  int line_no = 0;
  std::uint64_t offset = 0;
  std::string_view line;
  Row row;
  while (next(line, line_no, offset)) {
    if (line_no == 1 && line.substr(0, 3) == "\xEF\xBB\xBF") line.remove_prefix(3);  // UTF-8 byte order mark
    if (skip_line(line, file, line_no)) continue;
    if (!have_header) {
      parse_header(line, file, line_no, s.map, s.distance_name, s.names, s.layout);
      have_header = true;
      continue;
    }
    parse_row(line, file, line_no, s.map, s.last_in, b.prev_line(), row);
    b.add(row, line_no, offset);
    sink(row, line_no);
  }
  if (!have_header) throw fail(file, 0, 0, "", fmt::format("no header row and no samples: {}", layouts_text));
  b.finish(line_no);
  return s;
}

void check_regular(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) throw IoError(fmt::format("cannot read track file '{}': no such file", path));
  if (!fs::is_regular_file(st)) throw IoError(fmt::format("cannot read track file '{}': not a regular file", path));
}

}  // namespace

}  // namespace track

std::array<std::vector<double>, 3> TrackGeometry::rail_channels() const {
  const std::size_t n = s_in.size();
  std::array<std::vector<double>, 3> r;
  for (auto& v : r) v.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (layout == Layout::per_rail) {
      r[0][i] = columns[0][i];
      r[1][i] = 0.5 * (columns[2][i] + columns[3][i]);
      r[2][i] = columns[1][i];
    } else {
      r[0][i] = columns[0][i] + 0.5 * columns[1][i];
      r[1][i] = columns[2][i];
      r[2][i] = columns[0][i] - 0.5 * columns[1][i];
    }
  }
  return r;
}

namespace {

TrackGeometry geometry_of(const TrackSummary& s) {
  TrackGeometry g;
  g.source = s.source;
  g.layout = s.layout;
  g.distance_name = s.distance_name;
  g.names = s.names;
  return g;
}

// the whole file in memory: track::pass over `next`, every row kept
template <class Next>
TrackGeometry collect(const std::string& file, const TrackReadOptions& opt, Next&& next) {
  TrackGeometry rows;
  const TrackSummary s = track::pass(file, opt, next, [&](const track::Row& r, int) {
    rows.s_in.push_back(r.s_in);
    for (std::size_t c = 0; c < 4; ++c) rows.columns[c].push_back(r.v[c]);
    rows.curvature_deg.push_back(r.v[k_curvature_slot]);
    rows.superelevation_in.push_back(r.v[k_superelevation_slot]);
  });
  TrackGeometry out = geometry_of(s);
  out.s_in = std::move(rows.s_in);
  out.columns = std::move(rows.columns);
  if (s.map.has_slot(k_curvature_slot) || s.map.has_slot(k_superelevation_slot)) {
    out.curvature_deg = std::move(rows.curvature_deg);
    out.superelevation_in = std::move(rows.superelevation_in);
  }
  return out;
}

}  // namespace

TrackGeometry parse_track_geometry(std::string_view text, const std::string& file, const TrackReadOptions& opt) {
  std::size_t pos = 0;
  const auto next = [&](std::string_view& line, int& line_no, std::uint64_t& offset) {
    if (pos >= text.size()) return false;
    const std::size_t nl = text.find('\n', pos);
    line = text.substr(pos, nl == std::string_view::npos ? text.size() - pos : nl - pos);
    offset = pos;
    pos = nl == std::string_view::npos ? text.size() : nl + 1;
    ++line_no;
    return true;
  };
  return collect(file, opt, next);
}

namespace {

// the rows of a file for track::pass: each line with its number and byte offset
auto lines_of(track::LineReader& reader) {
  return [&reader](std::string_view& line, int& line_no, std::uint64_t& offset) {
    if (!reader.next(line)) return false;
    line_no = reader.line_no();
    offset = reader.line_offset();
    return true;
  };
}

}  // namespace

TrackSummary scan_track_geometry(const std::string& path, const TrackReadOptions& opt) {
  track::check_regular(path);
  track::LineReader reader(path);
  const auto next = lines_of(reader);
  return track::pass(path, opt, next, [](const track::Row&, int) {});
}

TrackGeometry read_track_geometry(const std::string& path, const TrackReadOptions& opt) {
  namespace fs = std::filesystem;
  track::check_regular(path);
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) throw IoError(fmt::format("cannot read track file '{}': {}", path, ec.message()));
  if (size > opt.max_bytes)
    throw IoError(fmt::format("track file '{}' is {} bytes, more than the limit of {} bytes", path, size, opt.max_bytes));
  track::LineReader reader(path);
  return collect(path, opt, lines_of(reader));
}

TrackSummary summarize(const TrackGeometry& g) {
  TrackSummary s;
  s.source = g.source;
  s.layout = g.layout;
  s.distance_name = g.distance_name;
  s.names = g.names;
  s.map.count = 5;
  s.map.slot = {-1, 0, 1, 2, 3};
  s.map.factor = {12.0, 1.0, 1.0, 1.0, 1.0};
  s.map.header = {g.distance_name, g.names[0], g.names[1], g.names[2], g.names[3]};
  s.map.distance_unit = "ft";
  TrackReadOptions opt;
  opt.gap_factor = std::numeric_limits<double>::infinity();  // validated when it was read
  track::SummaryBuilder b(s, opt);
  track::Row r;
  for (std::size_t i = 0; i < g.s_in.size(); ++i) {
    r.s_in = g.s_in[i];
    for (std::size_t c = 0; c < 4; ++c) r.v[c] = g.columns[c][i];
    b.add(r, static_cast<int>(i) + 2, 0);
  }
  if (s.samples >= 4) b.finish(static_cast<int>(s.samples) + 1);
  return s;
}

}  // namespace frate

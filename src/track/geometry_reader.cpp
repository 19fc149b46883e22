// parse_track_geometry / read_track_geometry: the CSV format of docs/track.md.

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include <fmt/format.h>

#include "frate/errors.hpp"
#include "frate/track_geometry.hpp"

namespace frate {

namespace {

constexpr double in_per_ft = 12.0;
constexpr double in_per_m = 1.0 / 0.0254;  // exact: 1 in = 25.4 mm
constexpr double in_per_mm = 1.0 / 25.4;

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

// the fields of one line, split at commas, blanks around each trimmed
void split(std::string_view line, std::vector<Field>& out) {
  out.clear();
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    const std::string_view raw = line.substr(start, comma == std::string_view::npos ? line.size() - start : comma - start);
    std::size_t lead = 0;
    while (lead < raw.size() && (raw[lead] == ' ' || raw[lead] == '\t')) ++lead;
    out.push_back({trim(raw), static_cast<int>(start + lead + 1)});
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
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
constexpr std::array<Known, 9> known{{
    {"distance", TrackGeometry::Layout::per_rail, -1},
    {"left_vertical", TrackGeometry::Layout::per_rail, 0},
    {"right_vertical", TrackGeometry::Layout::per_rail, 1},
    {"left_alignment", TrackGeometry::Layout::per_rail, 2},
    {"right_alignment", TrackGeometry::Layout::per_rail, 3},
    {"surface", TrackGeometry::Layout::surface_crosslevel, 0},
    {"crosslevel", TrackGeometry::Layout::surface_crosslevel, 1},
    {"alignment", TrackGeometry::Layout::surface_crosslevel, 2},
    {"gauge", TrackGeometry::Layout::surface_crosslevel, 3},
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

}  // namespace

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

TrackGeometry parse_track_geometry(std::string_view text, const std::string& file, const TrackReadOptions& opt) {
  TrackGeometry g;
  g.source = file;
  const auto fail = [&](int line, int column, std::string_view variable, const std::string& problem) {
    return InputError(SourceLocation{file, line, column, "", std::string(variable)}, problem);
  };

  // per column of the file: the slot it fills (-1 distance) and its factor to inches
  std::vector<int> slot_of;
  std::vector<double> factor_of;
  std::vector<std::string> header;
  std::vector<Field> fields;
  std::vector<int> sample_line;  // file line of each sample, for the gap message
  bool have_header = false;
  std::string dunit;  // "ft" or "m"
  int line_no = 0;
  std::size_t pos = 0;
  if (text.substr(0, 3) == "\xEF\xBB\xBF") pos = 3;  // UTF-8 byte order mark
  while (pos < text.size()) {
    const std::size_t nl = text.find('\n', pos);
    const std::string_view line = text.substr(pos, nl == std::string_view::npos ? text.size() - pos : nl - pos);
    pos = nl == std::string_view::npos ? text.size() : nl + 1;
    ++line_no;
    const std::string_view body = trim(line);
    if (body.empty() || body.front() == '#') continue;  // blank lines and comments
    for (std::size_t i = 0; i < line.size(); ++i) {
      const auto c = static_cast<unsigned char>(line[i]);
      if (c == 0 || (c < 0x20 && c != '\t' && c != '\r'))
        throw fail(line_no, static_cast<int>(i + 1), "", fmt::format("control byte 0x{:02X}: not a text file", c));
    }
    split(line, fields);

    if (!have_header) {
      // the header: name_unit per column
      have_header = true;
      std::optional<TrackGeometry::Layout> layout;
      std::array<bool, 4> filled{};
      bool distance = false;
      for (const Field& f : fields) {
        const std::string cell = lower(f.text);
        const std::size_t us = cell.rfind('_');
        const std::string name = us == std::string::npos ? cell : cell.substr(0, us);
        const std::string unit = us == std::string::npos ? std::string() : cell.substr(us + 1);
        // a known name without a unit
        if (std::any_of(known.begin(), known.end(), [&](const Known& x) { return x.name == cell; }))
          throw fail(line_no, f.column, f.text,
                     fmt::format("column '{}' has no unit: write {}_{}", f.text, cell,
                                 cell == "distance" ? "ft or _m" : "in or _mm"));
        const auto k = std::find_if(known.begin(), known.end(), [&](const Known& x) { return x.name == name; });
        if (k == known.end())
          throw fail(line_no, f.column, f.text, fmt::format("unknown column '{}': {}", f.text, layouts_text));
        double factor = 0.0;
        if (k->slot < 0) {
          if (unit == "ft") factor = in_per_ft;
          else if (unit == "m") factor = in_per_m;
          else
            throw fail(line_no, f.column, f.text,
                       fmt::format("unknown unit '{}' in column '{}': distance is in ft or m", unit, f.text));
          if (distance) throw fail(line_no, f.column, f.text, "the distance column appears twice");
          distance = true;
          dunit = unit;
          g.distance_name = std::string(f.text);
        } else {
          if (unit == "in") factor = 1.0;
          else if (unit == "mm") factor = in_per_mm;
          else
            throw fail(line_no, f.column, f.text,
                       fmt::format("unknown unit '{}' in column '{}': geometry is in in or mm", unit, f.text));
          if (layout && *layout != k->layout)
            throw fail(line_no, f.column, f.text,
                       fmt::format("column '{}' mixes the two layouts: {}", f.text, layouts_text));
          layout = k->layout;
          auto& done = filled[static_cast<std::size_t>(k->slot)];
          if (done) throw fail(line_no, f.column, f.text, fmt::format("column '{}' appears twice", name));
          done = true;
          g.names[static_cast<std::size_t>(k->slot)] = std::string(f.text);
        }
        slot_of.push_back(k->slot);
        factor_of.push_back(factor);
        header.emplace_back(f.text);
      }
      if (!distance) throw fail(line_no, 1, "", fmt::format("the header has no distance column: {}", layouts_text));
      if (!layout || std::find(filled.begin(), filled.end(), false) != filled.end()) {
        std::string missing;
        for (const Known& k : known) {
          if (k.slot < 0 || (layout && k.layout != *layout) || (!layout && k.layout != TrackGeometry::Layout::per_rail)) continue;
          if (!filled[static_cast<std::size_t>(k.slot)]) missing += fmt::format("{}{}", missing.empty() ? "" : ", ", k.name);
        }
        throw fail(line_no, 1, "", fmt::format("the header lacks {}: {}", missing, layouts_text));
      }
      g.layout = *layout;
      continue;
    }

    // a sample
    if (fields.size() != slot_of.size())
      throw fail(line_no, fields.size() > slot_of.size() ? fields[slot_of.size()].column : static_cast<int>(line.size()) + 1, "",
                 fmt::format("{} fields, the header has {} columns", fields.size(), slot_of.size()));
    for (std::size_t c = 0; c < fields.size(); ++c) {
      const Field& f = fields[c];
      const std::optional<double> x = number(f.text);
      if (!x)
        throw fail(line_no, f.column, header[c],
                   f.text.empty() ? std::string("empty field: every sample needs every column")
                                  : fmt::format("'{}' is not a number", f.text));
      if (!std::isfinite(*x))
        throw fail(line_no, f.column, header[c],
                   fmt::format("'{}' is not a finite number: fill or cut the dropout", f.text));
      const double v = *x * factor_of[c];
      if (slot_of[c] < 0) {
        if (!g.s_in.empty() && !(v > g.s_in.back()))
          throw fail(line_no, f.column, header[c],
                     fmt::format("the distance {} {} does not increase (the sample before, line {}, is at {:g} {})", f.text,
                                 dunit, sample_line.back(), g.s_in.back() / factor_of[c], dunit));
        g.s_in.push_back(v);
      } else {
        g.columns[static_cast<std::size_t>(slot_of[c])].push_back(v);
      }
    }
    sample_line.push_back(line_no);
  }

  if (!have_header) throw fail(0, 0, "", fmt::format("no header row and no samples: {}", layouts_text));
  if (g.s_in.size() < 4)
    throw fail(line_no, 0, "", fmt::format("{} sample{}: a geometry file needs at least 4", g.s_in.size(),
                                           g.s_in.size() == 1 ? "" : "s"));

  // gaps: a spacing beyond the limit
  std::vector<double> d(g.s_in.size() - 1);
  for (std::size_t i = 0; i + 1 < g.s_in.size(); ++i) d[i] = g.s_in[i + 1] - g.s_in[i];
  std::vector<double> sorted = d;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2), sorted.end());
  const double median = sorted[sorted.size() / 2];
  const double limit = opt.max_gap_in > 0.0 ? opt.max_gap_in : opt.gap_factor * median;
  std::size_t dcol = 0;
  while (slot_of[dcol] >= 0) ++dcol;
  const double to_unit = factor_of[dcol];
  for (std::size_t i = 0; i < d.size(); ++i) {
    if (d[i] <= limit) continue;
    const std::string rule = opt.max_gap_in > 0.0
                                                 ? fmt::format("the limit {:g} {}", limit / to_unit, dunit)
                                 : fmt::format("{:g} x the median spacing {:g} {} ({:g} {})", opt.gap_factor,
                                               median / to_unit, dunit, limit / to_unit, dunit);
    throw fail(sample_line[i + 1], 0, header[dcol],
               fmt::format("gap: {:g} {} from the sample before (line {}) is more than {}; fill the gap or split the file",
                           d[i] / to_unit, dunit, sample_line[i], rule));
  }
  return g;
}

TrackGeometry read_track_geometry(const std::string& path, const TrackReadOptions& opt) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) throw IoError(fmt::format("cannot read track file '{}': no such file", path));
  if (!fs::is_regular_file(st)) throw IoError(fmt::format("cannot read track file '{}': not a regular file", path));
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) throw IoError(fmt::format("cannot read track file '{}': {}", path, ec.message()));
  if (size > opt.max_bytes)
    throw IoError(fmt::format("track file '{}' is {} bytes, more than the limit of {} bytes", path, size, opt.max_bytes));
  std::ifstream f(path, std::ios::binary);
  if (!f) throw IoError(fmt::format("cannot read track file '{}': {}", path, std::strerror(errno)));
  std::string text(static_cast<std::size_t>(size), '\0');
  f.read(text.data(), static_cast<std::streamsize>(size));
  if (f.bad() || static_cast<std::uintmax_t>(f.gcount()) != size)
    throw IoError(fmt::format("cannot read track file '{}': read error", path));
  return parse_track_geometry(text, path, opt);
}

}  // namespace frate

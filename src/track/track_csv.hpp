#pragma once
// The geometry CSV (docs/track.md §1) one line at a time: the header's column map, the
// rows parsed into inches with std::from_chars and no allocation, and a buffered reader of
// a file descriptor that hands out lines with their byte offsets. Shared by the whole-file
// reader (parse_track_geometry), the streaming scan (scan_track_geometry) and the windowed
// rail input (GeometryRailInput), so that each names the same file, line and column.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "frate/track_geometry.hpp"

namespace frate::track {

/// One parsed row: distance and the four layout columns, in; then the optional designed
/// curvature (degree of curve, + right-hand) and superelevation (in), 0 when absent.
struct Row {
  double s_in = 0.0;
  std::array<double, 6> v{};  // layout order (TrackColumnMap), then k_curvature_slot, k_superelevation_slot
};

/// The header row: parses it into `map` (throws InputError naming file, line, column).
void parse_header(std::string_view line, const std::string& file, int line_no, TrackColumnMap& map,
                  std::string& distance_name, std::array<std::string, 4>& names, TrackGeometry::Layout& layout);

/// True when the line is blank or a comment; throws InputError on a control byte.
bool skip_line(std::string_view line, const std::string& file, int line_no);

/// A sample row into `row`; `prev_s_in`/`prev_line` (< 0: none) for the increasing-distance
/// check. Throws InputError naming file, line, column and the column's header.
void parse_row(std::string_view line, const std::string& file, int line_no, const TrackColumnMap& map,
               double prev_s_in, int prev_line, Row& row);

/// Reads a file descriptor forward through a fixed buffer (1 MiB), line by line.
class LineReader {
 public:
  /// Opens `path` for reading. Throws IoError.
  explicit LineReader(const std::string& path);
  ~LineReader();
  LineReader(const LineReader&) = delete;
  LineReader& operator=(const LineReader&) = delete;
  /// Moves to byte `offset`, the start of line `line_no` (1-based).
  void seek(std::uint64_t offset, int line_no);
  /// The next line without its '\n' (valid until the next call); false at the end.
  /// Throws IoError on a read error, InputError (file, line) on a line over the buffer.
  bool next(std::string_view& line);
  int line_no() const { return line_no_; }             // of the line last returned
  std::uint64_t line_offset() const { return line_offset_; }  // its first byte

 private:
  void fill();
  std::string path_;
  int fd_ = -1;
  std::vector<char> buf_;
  std::size_t begin_ = 0, end_ = 0;  // unread bytes buf_[begin_, end_)
  std::uint64_t file_pos_ = 0;       // file offset of buf_[end_]
  bool eof_ = false;
  int line_no_ = 0;
  std::uint64_t line_offset_ = 0;
};

}  // namespace frate::track

#pragma once
// The report an engineer hands over (issue 22): one self-contained report.html
// written from an output folder's files (docs/outputs.md, "Report").

#include <string>

#include <nlohmann/json_fwd.hpp>

#include "frate/input.hpp"

namespace frate {

/// SHA-256 (FIPS 180-4, computed by Nettle) of a file's bytes, as 64 lower-case hex
/// digits. Throws IoError "cannot read PATH: REASON".
std::string file_sha256(const std::string& path);

/// What a run was given, for summary.json's "provenance": the input file and its SHA-256,
/// the track file and its SHA-256 when the deck names one, the date (UTC, ISO 8601), and
/// per variable of the program whether the deck gave it ("given": name, value, deck line,
/// 0 = the command line) or left it at its default ("defaulted": name, default).
nlohmann::json provenance_json(const Input& input);

/// Writes DIR/report.html (whole or absent) from the files in DIR: summary.json and
/// criteria.json of `frate run --out`, study.json of `frate sweep`, regime.json of `frate
/// regime`, and the SVG pictures beside them (DIR, DIR/plots), which it holds inline. It
/// loads nothing: no script, no font, no link outside itself. Returns its path. Throws
/// InputError when DIR holds none of those files, IoError when one cannot be read or the
/// report cannot be written.
std::string write_html_report(const std::string& dir);

}  // namespace frate

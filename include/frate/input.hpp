#pragma once
// Validated input: the four namelist groups of Section 3.4 as typed structs
// holding the manual's defaults (Tables 3-2..3-5, plus the deck variables that
// ERRATA.md section 5 lists). Array sizes depend on the program; make_defaults()
// sizes them. Every variable is described once, in the variable table
// (src/input/variables.hpp), which drives reading, validation, echo and docs.

#include <array>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace frate {

/// Which registered vehicle kind (frate/vehicle_registry.hpp) an input is for: the id
/// register_vehicle_kind() gave it. The kinds frate is built with come first, in the order
/// of src/vehicles/registry.cpp; a kind registered later takes the next id.
enum class Program : int { FRATX1 = 0, FRATF1 = 1 };

std::string_view program_name(Program p);  // the kind's registered name: "FRATX1", "FRATF1", ...

/// Namelist CONTRL (Table 3-2).
struct Contrl {
  double runo = 0.0;          // RUNO, run number for cataloguing
  double startm = 2.0;        // STARTM, s: plot data storage starts
  double deltat = 0.005;      // DELTAT, s: integration step
  double stoptm = 3.0;        // STOPTM, s: simulation stop time
  int iprint = 1;             // IPRINT: print interval in integration steps
  std::vector<int> iplot;     // IPLOT(15 | 20): non-zero selects an output group
  bool debug = false;         // DEBUG
  double stardb = 100.0;      // STARDB, s
  double stopdb = 100.0;      // STOPDB, s
};

/// Namelist EXCIT (Table 3-3).
struct Excit {
  bool sinein = true;                                    // SINEIN
  bool recsin = false;                                   // RECSIN
  std::array<double, 6> amp{1.0, 0.0, 1.0, 1.0, 0.0, 1.0};      // AMP(6), -
  std::array<double, 6> phas{0.0, 0.0, 180.0, 0.0, 0.0, 180.0};  // PHAS(6), deg
  double fq = 1.0;            // FQ, Hz
  double fqdot = 0.0;         // FQDOT, Hz/s
  double beta = 0.0;          // BETA, octaves/min
  int ndecay = 5000;          // NDECAY, cycles
  double din = 0.25;          // DIN, in (0-peak)
  double vin = 0.0;           // VIN, in/s
  double gin = 0.0;           // GIN, g
  bool pulse = false;         // PULSE
  bool bfront = false;        // BFRONT
  double pl = 20.0;           // PL, ft
  double speed = 44.0;        // SPEED, ft/s
  double s1 = 1.0;            // S1
  double s2 = 0.0;            // S2, cycles of FQ
  double s3 = 0.0;            // S3, cycles of FQ
  bool hunt = false;          // HUNT
  double fcrb = 200.0;        // FCRB, lb
  double fcra = 200.0;        // FCRA, lb
  double phasb = 0.0;         // PHASB, deg
  double phasa = 0.0;         // PHASA, deg
  // frate extensions: a track geometry file (docs/track.md)
  std::string track;          // TRACK: geometry CSV; relative to the deck's folder; "" = none
  double tspeed = 0.0;        // TSPEED, mph: train speed at t = 0 on TRACK
  double taccel = 0.0;        // TACCEL, mph/s: linear speed ramp on TRACK
  double tstart = 0.0;        // TSTART, ft: trailing truck's rear axle past the file's first sample at t = 0
  double twbase = 0.0;        // TWBASE, in: truck wheelbase (0: each truck sees its centre)
};

/// The most lading slots an input may carry (a vehicle file's [[lading]] tables): the FRATX1
/// model's channel functions are made for this many (docs/vehicle.md, "How many ladings").
inline constexpr int max_lading_slots = 32;

/// Namelist VEHIC (Table 3-4, and ERRATA section 5 for the lading variables).
struct Vehic {
  int nmas = 3;                      // NMAS: 3 (FRATX1, FRATF1), 5 or 7 (FRATF1)
  std::vector<double> m;             // M(3 | 7), lb.s^2/in
  std::vector<double> inert;         // INERT(5 | 13), in.lb.s^2
  std::array<double, 14> r{};        // R(14), in: transverse distances
  double h = 16.0;                   // H, in: 2 x (centre plate to carbody c.g.)
  double htrk = 9.0;                 // HTRK, in: axle to centre plate
  double haxl = 16.5;                // HAXL, in: axle height above rail
  double vh = 49.5;                  // VH, in (FRATF1)
  double vh1 = 54.4;                 // VH1, in (FRATF1)
  double vl1 = 469.0;                // VL1, in (FRATF1)
  double vl2 = 109.0;                // VL2, in (FRATF1)
  double vl3 = 156.0;                // VL3, in (FRATF1)
  double vl4 = 204.0;                // VL4, in (FRATF1)
  double vhr = 49.5;                 // VHR, in (FRATF1)
  double vh1r = 54.4;                // VH1R, in (FRATF1)
  double vl1r = -85.0;               // VL1R, in (FRATF1)
  double vl2r = -445.0;              // VL2R, in (FRATF1)
  double vl3r = 156.0;               // VL3R, in (FRATF1)
  double vl4r = 204.0;               // VL4R, in (FRATF1)
  double l = 792.0;                  // L, in: truck centre distance
  std::array<double, 10> or_{};      // OR(10), in: longitudinal output distances
  double gapb = 0.01, gapa = 0.01;   // GAPB, GAPA, rad: side bearing gaps
  double gageb = 0.5, gagea = 0.5;   // GAGEB, GAGEA, in: half gauge clearance
  std::vector<double> k;             // K(12 | 28), lb/in or in.lb/rad
  std::vector<double> c;             // C(12 | 28), lb.s/in or in.lb.s/rad
  double kcp6 = 0.0, kcp12 = 0.0;    // KCP6, KCP12, in.lb/rad
  double ccp6 = 0.0, ccp12 = 0.0;    // CCP6, CCP12, in.lb.s/rad
  double klsb = 0.0, klsa = 0.0;     // KLSB, KLSA, lb/in
  double clsb = 0.0, clsa = 0.0;     // CLSB, CLSA, lb.s/in
  double kfcb = 0.0, kfca = 0.0;     // KFCB, KFCA, lb/in
  double xzkmom = 0.0, xrkmom = 0.0; // XZKMOM, XRKMOM, in.lb/rad (FRATF1)
  double xzcmom = 0.0, xrcmom = 0.0; // XZCMOM, XRCMOM, in.lb.s/rad (FRATF1)
  double ffsb = 0.0, ffsa = 0.0;     // FFSB, FFSA, lb
  double chsb = 0.0, chsa = 0.0;     // CHSB, CHSA, lb.s/in
  // The lading slots: MLAD(4) in a deck; a vehicle file sizes them to max(4, its ladings)
  // (docs/vehicle.md, "How many ladings"). KLAD and CLAD hold three per slot.
  std::vector<double> mlad = std::vector<double>(4);    // MLAD(4), lb.s^2/in
  std::vector<double> inlad = std::vector<double>(4);   // INLAD(4), in.lb.s^2
  std::vector<double> hl = std::vector<double>(4);      // HL(4), in
  std::vector<double> dlad = std::vector<double>(4);    // DLAD(4), in
  std::vector<double> rlad = std::vector<double>(4);    // RLAD(4), in
  double bx = 0.0, by = 0.0, bz = 0.0;  // BX, BY, BZ, in: lading corner
  std::vector<double> klad = std::vector<double>(12);   // KLAD(12): z, x, phi per lading
  std::vector<double> clad = std::vector<double>(12);   // CLAD(12)
  /// The lading slots (4 in a deck).
  int lading_slots() const { return static_cast<int>(mlad.size()); }
};

/// Namelist MODAL (Table 3-5).
struct Modal {
  int nmodes = 0;                                   // NMODES (< 5)
  std::array<double, 4> zeta{0.005, 0.005, 0.005, 0.005};  // ZETA(4)
  std::array<double, 4> rf{};                       // RF(4), Hz
  int nloc = 0;                                     // NLOC
  std::vector<double> coef;                         // COEF(46,4), column-major (FRATF1)
};

/// What a kind that reads a file of its own (vehicle_registry.hpp FileFormat) keeps of
/// the vehicle for its builder, beyond the groups below: derive from it.
struct VehicleDescription {
  virtual ~VehicleDescription() = default;
};

/// A whole validated deck.
struct Input {
  Program program{};  // its vehicle kind (vehicle_registry.hpp); {} is FRATX1
  std::string source;   // file name, for messages and listings
  Contrl contrl;
  Excit excit;
  Vehic vehic;
  Modal modal;
  /// FORTRAN names (upper case, without index) the deck assigned, in deck order.
  std::vector<std::string> assigned;
  /// Deck line of what the deck set: "K(4)" for each element assigned, "K" for
  /// the line of the name's last assignment, "$VEHIC" for the group's opening
  /// line. validate() names these lines; set_variable() sets an element's
  /// entry to 0 (set, but not on a deck line).
  std::map<std::string, int> lines;
  /// The vehicle as a file-format kind read it (null for a deck): its builder's to read.
  std::shared_ptr<const VehicleDescription> vehicle;
};

/// The manual's defaults for a deck kind, with arrays sized as in Section 3.4 (its
/// registry entry's DeckFormat::defaults). Throws Error for a kind that reads no deck.
Input make_defaults(Program program);

/// Reads and validates a deck. Without `program`, the kind is inferred: the first
/// registered deck kind that claims the deck (FRATF1: the deck assigns a FRATF1-only
/// variable, VH..VL4R, XZKMOM..XRCMOM, NLOC, COEF, or sets NMAS to 5 or 7 and also
/// assigns an array element FRATX1 lacks, M(4..7), INERT(6..13), K/C(13..28),
/// IPLOT(16..20)); otherwise the fallback kind, FRATX1, so that a single slip (a fourth
/// mass, K(13), NMAS=5) is reported as a FRATX1 error rather than changing the program.
/// With `program` naming a kind that reads a file of its own, that kind's reader. Throws
/// InputError naming file, line, group and variable: for text that is not a
/// deck (namelist::parse), an unknown group or variable, groups missing or out
/// of Table 3-1 order, a wrong type, an index out of range, too many values,
/// and everything validate() rejects.
Input parse_input(std::string_view text, const std::string& file_name,
                  std::optional<Program> program = std::nullopt);

/// The program parse_input() infers for a deck (the rule above), from its
/// syntax alone. Throws InputError when the text is not a namelist deck.
Program infer_program(std::string_view text, const std::string& file_name);

/// Reads the file, then parse_input(); a file a file-format kind claims (by its name,
/// vehicle_registry.hpp FileFormat) goes to that kind's reader. Throws IoError when it
/// cannot be read.
Input read_input(const std::string& path, std::optional<Program> program = std::nullopt);

}  // namespace frate

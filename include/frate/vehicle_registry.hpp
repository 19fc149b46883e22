#pragma once
// The one vehicle registry. Each kind of vehicle (the FRATX1 deck, the FRATF1 deck, a
// vehicle described in a file of its own) registers here everything the rest of frate
// asks of it: how its input is read (the deck's variable extents and defaults, whether a
// deck without --program is of this kind, its own checks and its echo in the listing, or
// a reader for a file that is not a deck), its model builder, its channel table and group
// titles, and its 1981 quirks. The input reader, the factory, the listing, the CLI's
// --program and the Python module ask the registry; nothing else names a kind.
//
// The kinds frate is built with are listed once, in src/vehicles/registry.cpp. A program
// that links a kind of its own (a test, a plugin) adds it with register_vehicle_kind().

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "frate/compat.hpp"
#include "frate/input.hpp"

namespace frate {

struct Model;
struct Channel;

namespace namelist {
struct Deck;
}

namespace detail {
struct VariableInfo;
struct Extent;
class DeckChecker;    // src/input/deck_checker.hpp
class ListingWriter;  // src/input/listing_writer.hpp
}  // namespace detail

/// How a kind's input echo (Figures 4.6, 5.6) differs between kinds.
struct DeckListing {
  std::string_view deltat_label = "DELTAT";   // CONTRL: Fig. 4.6 prints "DELTA T"
  std::string_view stoptm_label = "STOPTM";   // CONTRL: Fig. 4.6 prints "STOP TIME"
  int excit_decimals = 4;                      // EXCIT's F format: Fig. 4.6 3, Fig. 5.6 4
  bool creep_e_format = false;                 // FCRB, FCRA in E format (Fig. 4.6)
  std::string_view lading_title = "LADING PARAMETERS (Namelist VEHIC, concluded)";
  bool ladings_before_modal = false;           // Fig. 4.6 lists the ladings before MODAL
  bool mode_shapes = false;                    // MODAL: NLOC and COEF(46,4) (Fig. 5.6)
  /// The VEHIC section between its heading and its blank line.
  void (*vehic)(detail::ListingWriter& out, const Input& in) = nullptr;
};

/// A kind whose input is a namelist deck of the four groups of Table 3-1 (src/input/).
struct DeckFormat {
  /// The extent of a variable of the table (src/input/variables.hpp) in this kind's deck:
  /// {0,0} when the deck has no such variable.
  detail::Extent (*extent)(const detail::VariableInfo& v) = nullptr;
  /// Sizes the arrays of a defaulted Input and sets the defaults that differ from the
  /// structs' (make_defaults()).
  void (*defaults)(Input& in) = nullptr;
  /// Whether a deck read without --program is of this kind (its syntax alone). A kind that
  /// leaves it null is chosen only by name, except the one marked `fallback`, which is
  /// chosen when no kind claims the deck.
  bool (*claims)(const namelist::Deck& deck) = nullptr;
  bool fallback = false;
  /// The kind's own checks of a deck (validate()): the configuration, before the common
  /// checks of the time stepping and the table bounds; then what the model needs, before
  /// the common checks of springs, modes and ladings. Each throws InputError through the
  /// checker.
  void (*check_configuration)(const detail::DeckChecker& c) = nullptr;
  void (*check_model)(const detail::DeckChecker& c) = nullptr;
  /// The number of lading slots the deck's configuration carries (MLAD(1..n)); the common
  /// lading checks look at these, check_model at the others.
  int (*lading_slots)(const Input& in) = nullptr;
  DeckListing listing;
};

/// A kind whose input is a file of its own (a vehicle file): the run control and the
/// excitation come in the same file, and its reader gives the whole validated Input.
struct FileFormat {
  /// Whether a path is of this kind (e.g. by its extension).
  bool (*claims)(const std::string& path) = nullptr;
  /// Reads and validates the text of such a file; throws InputError naming file, line and key.
  Input (*read)(std::string_view text, const std::string& file_name) = nullptr;
};

struct VehicleKind {
  std::string_view name;         // "FRATX1": --program, the listing's heading, Python's program
  std::string_view description;  // "boxcar", for --help and docs
  /// How its input is read: a namelist deck, or a file of its own. A file kind may also
  /// name a deck format for the namelist variables its Input carries (CONTRL, EXCIT: what
  /// a sweep sets and validate() checks).
  const DeckFormat* deck = nullptr;
  const FileFormat* file = nullptr;
  /// The model of a validated Input of this kind (the factory then sets its rail input).
  /// Throws ModelError when the input cannot make one.
  Model (*build)(const Input& in, const CompatProfile& cp) = nullptr;
  /// The output channels (IPLOT groups) and group titles, without building a model (for a
  /// kind with input_channels below, those of its template input, e.g. four ladings).
  std::span<const Channel> (*channels)() = nullptr;
  std::span<const std::string_view> (*group_titles)() = nullptr;
  /// Sets the kind's own 1981 quirks on a profile that already has the shared ones
  /// (compat_profile()); null when the kind has none.
  void (*compat_1981)(CompatProfile& p) = nullptr;
  /// The channels and group titles of one input of the kind, where they depend on it (a
  /// vehicle file's ladings): what its model's Vehicle::channels() gives. Null: those above.
  std::span<const Channel> (*input_channels)(const Input& in) = nullptr;
  std::span<const std::string_view> (*input_group_titles)(const Input& in) = nullptr;
};

/// Adds a kind; returns the Program id inputs of this kind carry. Kinds are never removed;
/// `kind` must outlive every use (a static object). Throws Error when a kind of the same
/// name (case-insensitive) is registered already, or when it names no reader, builder or
/// channel table.
Program register_vehicle_kind(const VehicleKind& kind);

/// The kind an id names. Throws Error for an id that was never registered.
const VehicleKind& vehicle_kind(Program id);

/// The id of the kind of that name (case-insensitive), or nullopt.
std::optional<Program> find_vehicle_kind(std::string_view name);

/// The id of the kind of that name (case-insensitive). Throws Error naming the kinds there
/// are when none has it. What a test or a program names a built-in kind by.
Program vehicle_kind_id(std::string_view name);

/// Every registered kind's id, in registration order (the built-in kinds first).
std::vector<Program> vehicle_kinds();

/// Their names, in the same order ("FRATX1", "FRATF1", ...): --program's choices.
std::vector<std::string> vehicle_kind_names();

}  // namespace frate

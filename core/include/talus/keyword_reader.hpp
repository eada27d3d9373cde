// Reading LS-DYNA keyword decks into keyword blocks.
//
// The reader knows the format: keyword lines, comments, the small, I10 and long fixed formats,
// comma free format, *INCLUDE (with search paths and transforms), *PARAMETER (with expressions
// and local scopes), *TITLE, *COMMENT. It does not know the meaning of cards: the deck builder
// and the plugins' keyword bindings give that, reading fields through a FieldReader
// (field_reader.hpp). Rules follow docs/keywords.md.
#pragma once

#include <talus/deck_parameters.hpp>
#include <talus/error.hpp>

#include <cstdint>
#include <deque>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace talus {

/// Column layout of fixed-format cards.
enum class FieldFormat : uint8_t {
  standard,     ///< the small format: fields of 8, 10, 16, 20 columns as the card says
  i10,          ///< `i10=y` / `%`: 8-column fields become 10 columns
  long_format,  ///< `long=y` / `+`: every field narrower than 20 columns becomes 20
};

/// The id families *INCLUDE_TRANSFORM offsets separately.
enum class IdFamily { node, element, part, material, section, curve, set, define, other };

/// ID offsets and unit scale factors of *INCLUDE_TRANSFORM, composed over nested includes.
struct IncludeTransform {
  int64_t node_offset = 0;      ///< IDNOFF
  int64_t element_offset = 0;   ///< IDEOFF
  int64_t part_offset = 0;      ///< IDPOFF
  int64_t material_offset = 0;  ///< IDMOFF
  int64_t set_offset = 0;       ///< IDSOFF
  int64_t curve_offset = 0;     ///< IDFOFF (functions and curves)
  int64_t define_offset = 0;    ///< IDDOFF (other *DEFINE_ ids)
  int64_t other_offset = 0;     ///< IDROFF (sections, hourglass and every other id)
  double mass_scale = 1.0;      ///< FCTMAS: a mass in the included file times this is a deck mass
  double time_scale = 1.0;      ///< FCTTIM
  double length_scale = 1.0;    ///< FCTLEN
  SourceLocation location;      ///< the *INCLUDE_TRANSFORM keyword (the innermost one)

  bool scales_units() const { return mass_scale != 1.0 || time_scale != 1.0 || length_scale != 1.0; }
  /// The id in the deck for `id` read in the transformed file; 0 and negative ids stay.
  int64_t shifted(IdFamily family, int64_t id) const;
  /// Factor that converts a quantity of dimension mass^m length^l time^t into deck units.
  double unit_factor(double mass_power, double length_power, double time_power) const;
};

/// One data line of a keyword: its text in the deck's storage and where it came from.
struct DeckLine {
  std::string_view text;
  const std::string* file = nullptr;
  int32_t line = 0;

  SourceLocation location() const { return {file != nullptr ? *file : std::string(), line, 1}; }
};

/// A keyword and its data lines, comment lines removed.
struct KeywordBlock {
  std::string name;    ///< upper case, without '*' and without text after the name
  std::string suffix;  ///< text after the name on the keyword line, trimmed
  SourceLocation location;
  std::vector<DeckLine> lines;
  FieldFormat format = FieldFormat::standard;
  const ParameterScope* parameters = nullptr;   ///< where &name references are resolved
  const IncludeTransform* transform = nullptr;  ///< nullptr: not in a transformed include
  uint32_t sequence = 0;                        ///< place in reading order (parameters resolve by it)

  /// Columns of a field the card defines as `standard_width` wide, in this block's format.
  int width(int standard_width) const;
  /// `id` as the deck numbers it (after any include transform).
  int64_t shifted(IdFamily family, int64_t id) const {
    return transform == nullptr ? id : transform->shifted(family, id);
  }
};

/// A file read for the deck, in the order read; the main file first.
struct DeckFile {
  std::string path;
  SourceLocation included_at;  ///< empty for the main file
  FieldFormat format = FieldFormat::standard;
  bool transformed = false;
};

struct Deck {
  Deck();
  Deck(Deck&&) = default;
  Deck& operator=(Deck&&) = default;
  Deck(const Deck&) = delete;
  Deck& operator=(const Deck&) = delete;

  std::string title;
  std::vector<KeywordBlock> blocks;
  std::vector<DeckFile> files;
  std::vector<std::string> warnings;  ///< "file:line: text", each once

  const ParameterScope& global_parameters() const { return scopes.front(); }

  // Storage the lines and blocks point into; deques keep addresses when they grow or move.
  std::deque<std::string> texts;
  std::deque<std::string> file_names;
  std::deque<ParameterScope> scopes;  ///< front: the global scope
  std::deque<IncludeTransform> transforms;
};

struct ReadOptions {
  /// The format of the main file as the LS-DYNA command line gives it (`i10=y`, `long=y`); it
  /// overrides the main file's *KEYWORD line.
  std::optional<FieldFormat> format;
  /// Values that replace the deck's *PARAMETER definitions of these names (text, as in a field).
  std::map<std::string, std::string> parameter_overrides;
  /// Folders searched for include files after the including file's folder and *INCLUDE_PATH.
  std::vector<std::filesystem::path> include_paths;
};

/// Reads a deck file and every file it includes. Throws InputError naming the file and line.
Deck read_deck_file(const std::filesystem::path& path, const ReadOptions& options = {});

/// Reads several main files in order, as if they were one file (parameters carry over).
Deck read_deck_files(const std::vector<std::filesystem::path>& paths, const ReadOptions& options = {});

/// Parses deck text; `file_name` is used in locations and as the base of relative includes.
Deck parse_deck_text(std::string_view text, const std::string& file_name, const ReadOptions& options = {});

/// Splits a keyword name into its base and the options LS-DYNA appends (_TITLE, _ID).
struct KeywordName {
  std::string base;
  bool title = false;
  bool id = false;
};
KeywordName split_keyword_options(const std::string& name);

}  // namespace talus

#include <talus/field_reader.hpp>

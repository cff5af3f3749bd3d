#pragma once
/// Internal to planner/ (not a public header: it includes yaml-cpp, which the library links
/// PRIVATE). The machinery the YAML loaders (scene files, hand files) share to turn a document
/// into located diagnostics: typed reads that report what is wrong, maps whose unknown,
/// misspelt and duplicate keys are reported. Files are read by geometry/errors/input_file.hpp.

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <initializer_list>
#include <optional>

#include <string>
#include <utility>
#include <vector>

#include "geometry/errors/diagnostics.hpp"
#include "geometry/errors/edit_distance.hpp"
#include "geometry/physical_limits.hpp"
#include "regions/mechanics/object_shape.hpp"

namespace pushgrasp::planner::yaml {

/// Scalars quoted in a message are cut to this many characters.
inline constexpr std::size_t kMaxQuotedChars = 40;
/// A misspelt field is matched to an allowed one at most this many edits away.
inline constexpr std::size_t kMaxSuggestionEdits = 2;

/// An interval of accepted values, [lo, hi] or (lo, hi], and the unit printed after it.
struct Range {
  double lo = 0;
  double hi = 0;
  const char* unit = "";  ///< "m", "rad", or "" for a pure number
  bool lo_open = false;   ///< (lo, hi] instead of [lo, hi]

  bool Contains(double value) const { return (lo_open ? value > lo : value >= lo) && value <= hi; }
  /// "[0.001, 1] m", "(0, 0.5]".
  std::string ToString() const;
};

/// The physical ranges of geometry/physical_limits.hpp, as every loader checks them.
inline constexpr Range kObjectSize{limits::kMinObjectSize, limits::kMaxObjectSize, "m"};
inline constexpr Range kHandSize{limits::kMinHandSize, limits::kMaxHandSize, "m"};
inline constexpr Range kCoordinate{-limits::kMaxCoordinate, limits::kMaxCoordinate, "m"};
inline constexpr Range kAngle{-limits::kMaxAngle, limits::kMaxAngle, "rad"};
inline constexpr Range kSigmaXy{0, limits::kMaxSigmaXy, "m", true};
inline constexpr Range kSigmaTheta{0, limits::kMaxSigmaTheta, "rad"};
inline constexpr Range kPushDistance{limits::kMinPushDistance, limits::kMaxPushDistance, "m"};
inline constexpr Range kFriction{0, limits::kMaxFriction, ""};
inline constexpr Range kLimitSurfaceC{limits::kMinLimitSurfaceC, limits::kMaxObjectSize, "m"};
inline constexpr Range kMass{0, limits::kMaxObjectMass, "kg", true};
inline constexpr Range kObstacleSize{limits::kMinObstacleSize, limits::kMaxObstacleSize, "m"};
inline constexpr Range kMeshScale{limits::kMinMeshScale, limits::kMaxMeshScale, ""};

/// A node of the document and where it hangs: `key` is the map key it is the value of (a null
/// node for the root and sequence elements), `path` names it in messages ("objects[1].pose").
struct Field {
  std::string path;
  YAML::Node key;
  YAML::Node value;
};

/// Where to point at for a field: its value, unless the value is null (then yaml-cpp marks the
/// start of whatever follows, often the next line), in which case its key.
YAML::Mark MarkOf(const Field& field);

/// An ASCII control character (below 0x20, or DEL).
bool IsControl(char c);

/// Well-formed UTF-8 (no overlong forms, surrogates or code points past U+10FFFF).
bool IsUtf8(const std::string& text);

/// pushgrasp::Printable (geometry/errors/diagnostics.hpp) shows control characters as escapes.
using pushgrasp::Printable;

/// `text` quoted for a message, cut to kMaxQuotedChars.
std::string Quoted(const std::string& text);

/// What a node is, for "expected X, got Y" messages.
std::string Describe(const YAML::Node& node);

/// `value` as ostream prints it (6 significant digits).
std::string FormatNumber(double value);

/// "1 number", "3 numbers".
std::string CountOfNumbers(std::size_t n);

/// "parent.key", or "key" at the root; the key printable and cut as Quoted cuts text.
std::string ChildPath(const std::string& parent, const std::string& key);

/// Element `index` (0-based) of the sequence `sequence`: path "sequence[index]", no key.
Field Element(const Field& sequence, std::size_t index, const YAML::Node& value);

/// pushgrasp::EditDistance (geometry/errors/edit_distance.hpp) ranks suggestions.
using pushgrasp::EditDistance;

/// "a, b, c".
std::string JoinNames(const std::vector<std::string>& names);

/// Collects diagnostics for one file and reads typed values, reporting what is wrong with them.
/// Each Read* returns nullopt after reporting a problem, so callers carry on with other fields.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  /// Reports `message` at `mark` (no location if the mark is null).
  void Error(const YAML::Mark& mark, const std::string& message);
  /// Reports "path: message" at MarkOf(field) ("message" alone for the root).
  void Error(const Field& field, const std::string& message);

  /// True if the field is a map; otherwise reports "expected a map".
  bool ExpectMap(const Field& field);

  /// A finite number (a quoted scalar is a string, not a number).
  std::optional<double> ReadNumber(const Field& field);

  /// True if `value`, read from `field`, lies in `range`; otherwise reports
  /// "[what ]must be in <range>, got <value>" at the field.
  bool CheckIn(const Field& field, double value, const Range& range, const std::string& what = "");

  /// A finite number in `range` (reported as CheckIn does).
  std::optional<double> ReadNumberIn(const Field& field, const Range& range, const std::string& what = "");

  /// A sequence of numbers each in `range`; every bad element is reported at the element.
  std::optional<std::vector<double>> ReadNumbersIn(const Field& field, const Range& range);

  /// An integer in [lo, hi].
  std::optional<int> ReadInt(const Field& field, int lo, int hi);

  /// `true` or `false`, unquoted (YAML 1.1's yes/no/on/off are refused: they read as names).
  std::optional<bool> ReadBool(const Field& field);

  /// A non-empty, valid UTF-8 scalar without control characters: names appear in messages,
  /// pictures and file output, so they must be printable on one line.
  std::optional<std::string> ReadName(const Field& field);

  /// A sequence of numbers; every bad element is reported.
  std::optional<std::vector<double>> ReadNumbers(const Field& field);

  /// Reports the failure to load the `what` (e.g. "hand file") at `path`, which `field` names
  /// (`error` is what its loader threw). Its diagnostics without a line in that file (it cannot
  /// be read, is too large or empty) are reported at `field` as "field: 'path': message", so that
  /// they point at the reference; if any others remain, `field` also gets "cannot load the
  /// <what> 'path' (its diagnostics follow this file's)" and they are appended to `follow`.
  void ReferencedFileFailed(const Field& field, const std::string& path, const std::string& what,
                            const InputError& error, std::vector<Diagnostic>& follow);

  /// The diagnostics reported so far, sorted by position (stable), leaving none.
  std::vector<Diagnostic> TakeDiagnostics();

 private:
  std::string file_;
  std::vector<Diagnostic> diagnostics_;
};

/// The fields of a map node. Construction reports keys that are not scalars, duplicated, or not
/// in `allowed` (with the nearest allowed key as a suggestion), so a typo is never ignored.
/// Precondition: `map.value` is a map (see Reader::ExpectMap). Keeps a reference to `reader`.
class MapFields {
 public:
  MapFields(Reader& reader, Field map, std::initializer_list<const char*> allowed);

  /// The field, or nullopt if the map does not have it.
  std::optional<Field> Optional(const std::string& key) const;

  /// The field, or nullopt after reporting "missing field" at the map.
  std::optional<Field> Required(const std::string& key) const;

 private:
  std::string Prefix() const;
  static std::string Suggestion(const std::string& name, const std::vector<std::string>& allowed);

  Reader& reader_;
  Field map_;
  std::vector<Field> fields_;  // first occurrence of each scalar key, in document order
};

/// The root node of the YAML document `text`. Throws InputError with one diagnostic
/// for a syntax error ("invalid YAML: ...", located at yaml-cpp's mark) or for a document with
/// no content ("the <what> is empty", no location; e.g. what = "scene file"). The root returned
/// is defined and not null.
YAML::Node ParseDocument(const std::string& text, const std::string& file_name, const std::string& what);

/// A MoveIt SolidPrimitive among `fields`: `type` (box or cylinder) and `dimensions` (box: x, y,
/// z; cylinder: height, radius), every size in kObjectSize. Reports what is wrong and returns
/// nullopt.
std::optional<mechanics::ObjectShape> ParseShape(Reader& reader, const MapFields& fields);

}  // namespace pushgrasp::planner::yaml

#include "planner/scene.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "geometry/errors.hpp"
#include "geometry/pose2.hpp"
#include "geometry/rigid_transform.hpp"

namespace pushgrasp::planner {

using geometry::Diagnostic;
using geometry::InputError;
using geometry::PolygonSet;
using geometry::Vec2;

regions::UncertaintyOptions SceneOptions::Uncertainty() const {
  regions::UncertaintyOptions options;
  options.epsilon = epsilon;
  options.slices = uncertainty_slices;
  return options;
}

regions::GoalRegionOptions SceneOptions::Goal() const {
  regions::GoalRegionOptions options;
  options.slices = goal_slices;
  return options;
}

const SceneObject& Scene::GoalObject() const {
  for (const SceneObject& object : objects) {
    if (object.name == goal_object) return object;
  }
  throw std::logic_error("Scene::GoalObject: scene '" + name + "' has no object named '" + goal_object + "'");
}

PolygonSet FootprintAtEstimateOuter(const SceneObject& object) {
  const regions::PoseGaussian& e = object.estimate;
  return object.shape.FootprintOuter().Transformed(geometry::RigidTransform2::FromPose(e.x, e.y, e.theta));
}

namespace {

// Limits on option values: beyond them the regions are degenerate or far too costly to build.
constexpr double kMaxEpsilon = 0.5;
constexpr int kMaxSlices = 1000;
// Scalars quoted in a message are cut to this many characters.
constexpr std::size_t kMaxQuotedChars = 40;
// A misspelt field is matched to an allowed one at most this many edits away.
constexpr std::size_t kMaxSuggestionEdits = 2;

/// A node of the document and where it hangs: `key` is the map key it is the value of (a null
/// node for the root and sequence elements), `path` names it in messages ("objects[1].pose").
struct Field {
  std::string path;
  YAML::Node key;
  YAML::Node value;
};

/// Where to point at for a field: its value, unless the value is null (then yaml-cpp marks the
/// start of whatever follows, often the next line), in which case its key.
YAML::Mark MarkOf(const Field& field) {
  const bool value_located = field.value.IsDefined() && !field.value.IsNull() && !field.value.Mark().is_null();
  if (!value_located && !field.key.Mark().is_null()) return field.key.Mark();
  return field.value.Mark();
}

bool IsControl(char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7f; }

/// Well-formed UTF-8 (no overlong forms, surrogates or code points past U+10FFFF).
bool IsUtf8(const std::string& text) {
  std::size_t i = 0;
  while (i < text.size()) {
    const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
    const unsigned char lead = byte(i);
    const std::size_t length = lead < 0x80 ? 1 : (lead >> 5) == 0x6 ? 2 : (lead >> 4) == 0xe ? 3 : (lead >> 3) == 0x1e ? 4 : 0;
    if (length == 0 || i + length > text.size()) return false;
    std::uint32_t code = length == 1 ? lead : lead & (0x7f >> length);
    for (std::size_t k = 1; k < length; ++k) {
      if ((byte(i + k) & 0xc0) != 0x80) return false;
      code = (code << 6) | (byte(i + k) & 0x3f);
    }
    const std::uint32_t smallest[] = {0, 0, 0x80, 0x800, 0x10000};
    if (code < smallest[length] || code > 0x10ffff || (code >= 0xd800 && code <= 0xdfff)) return false;
    i += length;
  }
  return true;
}

/// `text` with control characters shown as escapes, so that every diagnostic stays on one line.
std::string Printable(const std::string& text) {
  std::string printable;
  for (const char c : text) {
    if (!IsControl(c)) {
      printable += c;
    } else if (c == '\n') {
      printable += "\\n";
    } else {
      char escape[8];
      std::snprintf(escape, sizeof escape, "\\x%02x", static_cast<unsigned>(static_cast<unsigned char>(c)));
      printable += escape;
    }
  }
  return printable;
}

/// `text` quoted for a message, cut short.
std::string Quoted(const std::string& text) {
  if (text.size() <= kMaxQuotedChars) return "'" + Printable(text) + "'";
  return "'" + Printable(text.substr(0, kMaxQuotedChars)) + "...'";
}

/// What a node is, for "expected X, got Y" messages.
std::string Describe(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "nothing (null)";
  if (node.IsSequence()) return "a sequence";
  if (node.IsMap()) return "a map";
  if (node.Tag() == "!") return "the quoted string " + Quoted(node.Scalar());
  return Quoted(node.Scalar());
}

std::string FormatNumber(double value) {
  std::ostringstream text;
  text << value;
  return text.str();
}

std::string CountOfNumbers(std::size_t n) { return std::to_string(n) + (n == 1 ? " number" : " numbers"); }

std::string ChildPath(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

Field Element(const Field& sequence, std::size_t index, const YAML::Node& value) {
  return {sequence.path + "[" + std::to_string(index) + "]", YAML::Node(), value};
}

std::size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t substitution = diagonal + (a[i - 1] == b[j - 1] ? 0 : 1);
      diagonal = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, substitution});
    }
  }
  return row[b.size()];
}

std::string JoinNames(const std::vector<std::string>& names) {
  std::string joined;
  for (const std::string& name : names) joined += (joined.empty() ? "" : ", ") + name;
  return joined;
}

/// Collects diagnostics for one file and reads typed values, reporting what is wrong with them.
/// Each Read* returns nullopt after reporting a problem, so callers carry on with other fields.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  void Error(const YAML::Mark& mark, const std::string& message) {
    Diagnostic d{file_, 0, 0, message};
    if (!mark.is_null()) {
      d.line = mark.line + 1;
      d.column = mark.column + 1;
    }
    diagnostics_.push_back(std::move(d));
  }
  void Error(const Field& field, const std::string& message) {
    Error(MarkOf(field), field.path.empty() ? message : field.path + ": " + message);
  }

  bool ExpectMap(const Field& field) {
    if (field.value.IsMap()) return true;
    Error(field, "expected a map, got " + Describe(field.value));
    return false;
  }

  std::optional<double> ReadNumber(const Field& field) {
    if (!field.value.IsScalar()) {
      Error(field, "expected a number, got " + Describe(field.value));
      return std::nullopt;
    }
    double value = 0;
    if (field.value.Tag() == "!" || !YAML::convert<double>::decode(field.value, value)) {
      Error(field, "expected a number, got " + Describe(field.value));
      return std::nullopt;
    }
    if (!std::isfinite(value)) {
      Error(field, "expected a finite number, got " + Describe(field.value));
      return std::nullopt;
    }
    return value;
  }

  std::optional<int> ReadInt(const Field& field, int lo, int hi) {
    int value = 0;
    if (!field.value.IsScalar() || field.value.Tag() == "!" || !YAML::convert<int>::decode(field.value, value)) {
      Error(field, "expected an integer, got " + Describe(field.value));
      return std::nullopt;
    }
    if (value < lo || value > hi) {
      Error(field, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " +
                       std::to_string(value));
      return std::nullopt;
    }
    return value;
  }

  /// Names appear in messages, pictures and file output, so they must be printable on one line.
  std::optional<std::string> ReadName(const Field& field) {
    if (!field.value.IsScalar() || field.value.Scalar().empty()) {
      Error(field, "expected a non-empty name, got " + Describe(field.value));
      return std::nullopt;
    }
    const std::string& name = field.value.Scalar();
    if (std::any_of(name.begin(), name.end(), IsControl)) {
      Error(field, "a name must not contain control characters, got " + Quoted(name));
      return std::nullopt;
    }
    if (!IsUtf8(name)) {
      Error(field, "a name must be valid UTF-8");
      return std::nullopt;
    }
    return name;
  }

  /// A sequence of numbers; every bad element is reported.
  std::optional<std::vector<double>> ReadNumbers(const Field& field) {
    if (!field.value.IsSequence()) {
      Error(field, "expected a sequence of numbers, got " + Describe(field.value));
      return std::nullopt;
    }
    std::vector<double> numbers;
    bool ok = true;
    std::size_t i = 0;
    for (const YAML::Node& element : field.value) {
      const std::optional<double> number = ReadNumber(Element(field, i++, element));
      ok = ok && number.has_value();
      if (number) numbers.push_back(*number);
    }
    if (!ok) return std::nullopt;
    return numbers;
  }

  std::vector<Diagnostic> TakeDiagnostics() {
    std::stable_sort(diagnostics_.begin(), diagnostics_.end(), [](const Diagnostic& a, const Diagnostic& b) {
      return std::pair(a.line, a.column) < std::pair(b.line, b.column);
    });
    return std::move(diagnostics_);
  }

 private:
  std::string file_;
  std::vector<Diagnostic> diagnostics_;
};

/// The fields of a map node. Construction reports keys that are not scalars, duplicated, or not
/// in `allowed` (with the nearest allowed key as a suggestion), so a typo is never ignored.
class MapFields {
 public:
  MapFields(Reader& reader, Field map, std::initializer_list<const char*> allowed)
      : reader_(reader), map_(std::move(map)) {
    const std::vector<std::string> allowed_keys(allowed.begin(), allowed.end());
    for (const auto& pair : map_.value) {
      // A copy: the node handle yaml-cpp's iterator proxies hand out dies with the proxy.
      const YAML::Node key = pair.first;
      if (!key.IsScalar()) {
        reader_.Error(key.Mark(), Prefix() + "expected a field name, got " + Describe(key));
        continue;
      }
      const std::string& name = key.Scalar();
      const auto first = std::find_if(fields_.begin(), fields_.end(),
                                      [&](const Field& f) { return f.key.Scalar() == name; });
      if (first != fields_.end()) {
        reader_.Error(key.Mark(), Prefix() + "duplicate field '" + name + "' (first given at line " +
                                      std::to_string(first->key.Mark().line + 1) + ")");
        continue;
      }
      if (std::find(allowed_keys.begin(), allowed_keys.end(), name) == allowed_keys.end()) {
        reader_.Error(key.Mark(), Prefix() + "unknown field " + Quoted(name) + Suggestion(name, allowed_keys));
      }
      fields_.push_back({ChildPath(map_.path, name), key, pair.second});
    }
  }

  std::optional<Field> Optional(const std::string& key) const {
    for (const Field& field : fields_) {
      if (field.key.Scalar() == key) return field;
    }
    return std::nullopt;
  }

  /// The field, or nullopt after reporting "missing field" at the map.
  std::optional<Field> Required(const std::string& key) const {
    std::optional<Field> field = Optional(key);
    if (!field) reader_.Error(map_, "missing field '" + key + "'");
    return field;
  }

 private:
  std::string Prefix() const { return map_.path.empty() ? "" : map_.path + ": "; }

  static std::string Suggestion(const std::string& name, const std::vector<std::string>& allowed) {
    std::string best;
    std::size_t best_edits = kMaxSuggestionEdits + 1;
    for (const std::string& candidate : allowed) {
      const std::size_t edits = EditDistance(name, candidate);
      if (edits < best_edits) {
        best = candidate;
        best_edits = edits;
      }
    }
    if (!best.empty()) return " (did you mean '" + best + "'?)";
    return " (allowed fields: " + JoinNames(allowed) + ")";
  }

  Reader& reader_;
  Field map_;
  std::vector<Field> fields_;  // first occurrence of each scalar key, in document order
};

std::optional<SceneSupport> ParseSupport(Reader& reader, const Field& field) {
  if (!reader.ExpectMap(field)) return std::nullopt;
  const MapFields fields(reader, field, {"name", "height", "polygon"});
  SceneSupport support;
  bool ok = true;
  if (const std::optional<Field> name = fields.Required("name")) {
    const std::optional<std::string> value = reader.ReadName(*name);
    ok = ok && value.has_value();
    if (value) support.name = *value;
  } else {
    ok = false;
  }
  if (const std::optional<Field> height = fields.Required("height")) {
    const std::optional<double> value = reader.ReadNumber(*height);
    ok = ok && value.has_value();
    if (value) support.height = *value;
  } else {
    ok = false;
  }
  const std::optional<Field> polygon = fields.Required("polygon");
  if (!polygon) return std::nullopt;
  if (!polygon->value.IsSequence()) {
    reader.Error(*polygon, "expected a sequence of [x, y] points, got " + Describe(polygon->value));
    return std::nullopt;
  }
  std::size_t i = 0;
  for (const YAML::Node& point : polygon->value) {
    const Field element = Element(*polygon, i++, point);
    const std::optional<std::vector<double>> xy = reader.ReadNumbers(element);
    if (xy && xy->size() != 2) {
      reader.Error(element, "expected a point [x, y], got " + CountOfNumbers(xy->size()));
    }
    if (!xy || xy->size() != 2) {
      ok = false;
      continue;
    }
    support.ring.emplace_back((*xy)[0], (*xy)[1]);
  }
  if (!ok) return std::nullopt;
  try {
    support.area = PolygonSet::FromRing(support.ring);
  } catch (const geometry::InvalidGeometry& e) {
    reader.Error(*polygon, "invalid polygon: " + Printable(e.what()));
    return std::nullopt;
  }
  return support;
}

SceneOptions ParseOptions(Reader& reader, const std::optional<Field>& field) {
  SceneOptions options;
  if (!field || !reader.ExpectMap(*field)) return options;
  const MapFields fields(reader, *field, {"epsilon", "uncertainty_slices", "goal_slices"});
  if (const std::optional<Field> epsilon = fields.Optional("epsilon")) {
    const std::optional<double> value = reader.ReadNumber(*epsilon);
    if (value && (*value <= 0 || *value > kMaxEpsilon)) {
      reader.Error(*epsilon, "must be in (0, " + FormatNumber(kMaxEpsilon) + "], got " + FormatNumber(*value));
    } else if (value) {
      options.epsilon = *value;
    }
  }
  if (const std::optional<Field> slices = fields.Optional("uncertainty_slices")) {
    if (const std::optional<int> value = reader.ReadInt(*slices, 1, kMaxSlices)) options.uncertainty_slices = *value;
  }
  if (const std::optional<Field> slices = fields.Optional("goal_slices")) {
    if (const std::optional<int> value = reader.ReadInt(*slices, 1, kMaxSlices)) options.goal_slices = *value;
  }
  return options;
}

std::optional<regions::ObjectShape> ParseShape(Reader& reader, const MapFields& fields) {
  const std::optional<Field> type = fields.Required("type");
  std::optional<regions::ObjectShape::Kind> kind;
  if (type) {
    if (type->value.IsScalar() && type->value.Scalar() == "box") {
      kind = regions::ObjectShape::Kind::kBox;
    } else if (type->value.IsScalar() && type->value.Scalar() == "cylinder") {
      kind = regions::ObjectShape::Kind::kCylinder;
    } else if (type->value.IsScalar()) {
      reader.Error(*type, "unknown type " + Quoted(type->value.Scalar()) + " (allowed: box, cylinder)");
    } else {
      reader.Error(*type, "expected a type (box or cylinder), got " + Describe(type->value));
    }
  }
  const std::optional<Field> dimensions = fields.Required("dimensions");
  if (!dimensions) return std::nullopt;
  const std::optional<std::vector<double>> sizes = reader.ReadNumbers(*dimensions);
  if (!sizes || !kind) return std::nullopt;
  const bool box = *kind == regions::ObjectShape::Kind::kBox;
  // MoveIt's SolidPrimitive order: BOX_X, BOX_Y, BOX_Z; CYLINDER_HEIGHT, CYLINDER_RADIUS.
  const std::vector<std::string> names =
      box ? std::vector<std::string>{"x", "y", "z"} : std::vector<std::string>{"height", "radius"};
  if (sizes->size() != names.size()) {
    reader.Error(*dimensions, std::string(box ? "a box" : "a cylinder") + " needs " + std::to_string(names.size()) +
                                  " dimensions [" + JoinNames(names) + "], got " + std::to_string(sizes->size()));
    return std::nullopt;
  }
  bool ok = true;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if ((*sizes)[i] <= 0) {
      reader.Error(Element(*dimensions, i, dimensions->value[i]),
                   names[i] + " must be > 0, got " + FormatNumber((*sizes)[i]));
      ok = false;
    }
  }
  if (!ok) return std::nullopt;
  if (box) return regions::ObjectShape::Box((*sizes)[0], (*sizes)[1], (*sizes)[2]);
  return regions::ObjectShape::Cylinder((*sizes)[1], (*sizes)[0]);
}

/// The pose fields of an object: position (z, if given, must be the support height), and yaw or
/// a quaternion about z. Returns (x, y, theta).
std::optional<Vec2> ParsePosition(Reader& reader, const Field& field, const std::optional<double>& support_height) {
  const std::optional<std::vector<double>> position = reader.ReadNumbers(field);
  if (!position) return std::nullopt;
  if (position->size() != 2 && position->size() != 3) {
    reader.Error(field, "expected [x, y] or [x, y, z], got " + CountOfNumbers(position->size()));
    return std::nullopt;
  }
  if (position->size() == 3 && support_height && std::abs((*position)[2] - *support_height) > kSceneTolerance) {
    reader.Error(field, "z = " + FormatNumber((*position)[2]) + " but objects rest on the support, at z = " +
                            FormatNumber(*support_height));
    return std::nullopt;
  }
  return Vec2((*position)[0], (*position)[1]);
}

std::optional<double> ParseOrientation(Reader& reader, const Field& field) {
  const std::optional<std::vector<double>> q = reader.ReadNumbers(field);
  if (!q) return std::nullopt;
  if (q->size() != 4) {
    reader.Error(field, "expected a quaternion [x, y, z, w], got " + CountOfNumbers(q->size()));
    return std::nullopt;
  }
  const double qx = (*q)[0], qy = (*q)[1], qz = (*q)[2], qw = (*q)[3];
  bool ok = true;
  if (std::abs(qx) > kSceneTolerance || std::abs(qy) > kSceneTolerance) {
    reader.Error(field, "not a rotation about z: x and y must be 0, got x = " + FormatNumber(qx) +
                            ", y = " + FormatNumber(qy));
    ok = false;
  }
  const double norm = std::sqrt(qx * qx + qy * qy + qz * qz + qw * qw);
  if (std::abs(norm - 1) > kSceneTolerance) {
    reader.Error(field, "not a unit quaternion: its norm is " + FormatNumber(norm));
    ok = false;
  }
  if (!ok) return std::nullopt;
  return 2 * std::atan2(qz, qw);
}

struct PoseFields {
  Vec2 position;
  double theta = 0;
  Field position_field;
};

std::optional<PoseFields> ParsePose(Reader& reader, const Field& field, const std::optional<double>& support_height) {
  if (!reader.ExpectMap(field)) return std::nullopt;
  const MapFields fields(reader, field, {"position", "yaw", "orientation"});
  const std::optional<Field> position_field = fields.Required("position");
  const std::optional<Vec2> position =
      position_field ? ParsePosition(reader, *position_field, support_height) : std::nullopt;
  const std::optional<Field> yaw = fields.Optional("yaw");
  const std::optional<Field> orientation = fields.Optional("orientation");
  std::optional<double> theta = 0.0;
  if (yaw && orientation) {
    reader.Error(field, "give either 'yaw' or 'orientation', not both");
    theta = std::nullopt;
  } else if (yaw) {
    theta = reader.ReadNumber(*yaw);
  } else if (orientation) {
    theta = ParseOrientation(reader, *orientation);
  }
  if (!position || !theta) return std::nullopt;
  return PoseFields{*position, geometry::WrapAngle(*theta), *position_field};
}

/// sigma_x, sigma_y > 0 and sigma_theta >= 0, or the defaults when the field is absent.
std::optional<std::vector<double>> ParseSigma(Reader& reader, const std::optional<Field>& field) {
  if (!field) return std::vector<double>{kDefaultSigmaXy, kDefaultSigmaXy, kDefaultSigmaTheta};
  const std::optional<std::vector<double>> sigma = reader.ReadNumbers(*field);
  if (!sigma) return std::nullopt;
  if (sigma->size() != 3) {
    reader.Error(*field, "expected [sigma_x, sigma_y, sigma_theta], got " + CountOfNumbers(sigma->size()));
    return std::nullopt;
  }
  bool ok = true;
  for (std::size_t i = 0; i < 3; ++i) {
    const double value = (*sigma)[i];
    const bool bad = i < 2 ? value <= 0 : value < 0;
    if (bad) {
      reader.Error(Element(*field, i, field->value[i]),
                   std::string(i == 0 ? "sigma_x must be > 0" : i == 1 ? "sigma_y must be > 0" : "sigma_theta must be >= 0") +
                       ", got " + FormatNumber(value));
      ok = false;
    }
  }
  if (!ok) return std::nullopt;
  return sigma;
}

/// One entry of `objects`, with what later checks need: the name even when the rest is bad (for
/// duplicate and goal checks), and where to point at for problems of the pose.
struct ObjectEntry {
  Field field;
  std::optional<std::string> name;
  std::optional<SceneObject> object;
  std::optional<Field> position_field;
};

ObjectEntry ParseObject(Reader& reader, const Field& field, const std::optional<double>& support_height) {
  ObjectEntry entry{field, std::nullopt, std::nullopt, std::nullopt};
  if (!reader.ExpectMap(field)) return entry;
  const MapFields fields(reader, field, {"name", "type", "dimensions", "pose", "sigma"});
  if (const std::optional<Field> name = fields.Required("name")) entry.name = reader.ReadName(*name);
  const std::optional<regions::ObjectShape> shape = ParseShape(reader, fields);
  const std::optional<Field> pose_field = fields.Required("pose");
  const std::optional<PoseFields> pose = pose_field ? ParsePose(reader, *pose_field, support_height) : std::nullopt;
  const std::optional<std::vector<double>> sigma = ParseSigma(reader, fields.Optional("sigma"));
  if (pose) entry.position_field = pose->position_field;
  if (!entry.name || !shape || !pose || !sigma) return entry;
  const regions::PoseGaussian estimate{pose->position.x(), pose->position.y(), pose->theta,
                                       (*sigma)[0],       (*sigma)[1],       (*sigma)[2]};
  entry.object = SceneObject{*entry.name, *shape, estimate, MarkOf(field).line + 1};
  return entry;
}

std::string Label(const ObjectEntry& entry) {
  return entry.field.path + (entry.name ? " " + Quoted(*entry.name) : "");
}

/// Names must be unique.
void CheckNames(Reader& reader, const std::vector<ObjectEntry>& entries) {
  for (std::size_t j = 0; j < entries.size(); ++j) {
    if (!entries[j].name) continue;
    for (std::size_t i = 0; i < j; ++i) {
      if (entries[i].name != entries[j].name) continue;
      reader.Error(entries[j].field, "duplicate object name " + Quoted(*entries[j].name) + " (first used by " +
                                         entries[i].field.path + " at line " +
                                         std::to_string(MarkOf(entries[i].field).line + 1) + ")");
      break;
    }
  }
}

/// Each footprint at its estimate is inside the support polygon and out of the others' interiors.
void CheckPlacements(Reader& reader, const SceneSupport& support, const std::vector<ObjectEntry>& entries) {
  std::vector<std::optional<PolygonSet>> footprints;
  for (const ObjectEntry& entry : entries) {
    footprints.push_back(entry.object ? std::optional(FootprintAtEstimateOuter(*entry.object)) : std::nullopt);
  }
  for (std::size_t j = 0; j < entries.size(); ++j) {
    if (!footprints[j]) continue;
    if (!support.area.Contains(*footprints[j])) {
      reader.Error(MarkOf(*entries[j].position_field),
                   Label(entries[j]) + ": footprint at the estimated pose is not inside support " +
                       Quoted(support.name));
    }
    for (std::size_t i = 0; i < j; ++i) {
      if (footprints[i] && footprints[i]->Intersects(*footprints[j])) {
        reader.Error(MarkOf(*entries[j].position_field),
                     Label(entries[j]) + " overlaps " + Label(entries[i]) + " at their estimated poses");
      }
    }
  }
}

std::vector<ObjectEntry> ParseObjects(Reader& reader, const Field& field, const std::optional<double>& support_height) {
  std::vector<ObjectEntry> entries;
  if (!field.value.IsSequence()) {
    reader.Error(field, "expected a sequence of objects, got " + Describe(field.value));
    return entries;
  }
  std::size_t i = 0;
  for (const YAML::Node& object : field.value) {
    entries.push_back(ParseObject(reader, Element(field, i++, object), support_height));
  }
  CheckNames(reader, entries);
  return entries;
}

std::optional<std::string> ParseGoal(Reader& reader, const Field& field, const std::vector<ObjectEntry>& entries,
                                     bool objects_readable) {
  if (!reader.ExpectMap(field)) return std::nullopt;
  const MapFields fields(reader, field, {"object"});
  const std::optional<Field> object = fields.Required("object");
  if (!object) return std::nullopt;
  const std::optional<std::string> name = reader.ReadName(*object);
  if (!name || !objects_readable) return name;
  std::vector<std::string> names;
  for (const ObjectEntry& entry : entries) {
    if (entry.name == name) return name;
    if (entry.name) names.push_back(*entry.name);
  }
  // An unreadable name might be the goal's: only claim "no such object" when all names were read.
  const bool all_named = names.size() == entries.size();
  if (all_named) {
    reader.Error(*object, "no object named " + Quoted(*name) +
                              (names.empty() ? " (the scene has no objects)" : " (objects: " + JoinNames(names) + ")"));
  }
  return std::nullopt;
}

}  // namespace

Scene ParseScene(const std::string& yaml_text, const std::string& file_name) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    Diagnostic d{file_name, 0, 0, "invalid YAML: " + Printable(e.msg)};
    if (!e.mark.is_null()) {
      d.line = e.mark.line + 1;
      d.column = e.mark.column + 1;
    }
    throw InputError({d});
  }
  if (!root.IsDefined() || root.IsNull()) throw InputError({Diagnostic{file_name, 0, 0, "the scene file is empty"}});

  Reader reader(file_name);
  const Field top{"", YAML::Node(), root};
  if (!root.IsMap()) {
    reader.Error(top, "expected a map of scene fields (name, support, objects, goal, options), got " + Describe(root));
    throw InputError(reader.TakeDiagnostics());
  }
  const MapFields fields(reader, top, {"name", "support", "objects", "goal", "options"});
  Scene scene;
  scene.file = file_name;
  if (const std::optional<Field> name = fields.Required("name")) scene.name = reader.ReadName(*name).value_or("");

  const std::optional<Field> support_field = fields.Required("support");
  const std::optional<SceneSupport> support = support_field ? ParseSupport(reader, *support_field) : std::nullopt;
  const std::optional<double> support_height = support ? std::optional(support->height) : std::nullopt;

  scene.options = ParseOptions(reader, fields.Optional("options"));

  const std::optional<Field> objects_field = fields.Required("objects");
  const std::vector<ObjectEntry> entries =
      objects_field ? ParseObjects(reader, *objects_field, support_height) : std::vector<ObjectEntry>{};
  if (support) CheckPlacements(reader, *support, entries);

  if (const std::optional<Field> goal = fields.Required("goal")) {
    const bool objects_readable = objects_field && objects_field->value.IsSequence();
    scene.goal_object = ParseGoal(reader, *goal, entries, objects_readable).value_or("");
  }

  std::vector<Diagnostic> diagnostics = reader.TakeDiagnostics();
  if (!diagnostics.empty()) throw InputError(std::move(diagnostics));
  // Every parser above reports before giving up on a value, so nothing can be missing here.
  const bool complete = support && std::all_of(entries.begin(), entries.end(),
                                               [](const ObjectEntry& entry) { return entry.object.has_value(); });
  if (!complete) throw std::logic_error("ParseScene: '" + file_name + "' lost a value without a diagnostic");
  scene.support = *support;
  for (const ObjectEntry& entry : entries) scene.objects.push_back(*entry.object);
  return scene;
}

Scene LoadScene(const std::string& path) {
  const auto fail = [&](const std::string& message) { return InputError({Diagnostic{path, 0, 0, message}}); };
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) throw fail("cannot read the scene file: it is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw fail(std::string("cannot open the scene file: ") + std::strerror(errno));
  std::string text;
  std::vector<char> buffer(1 << 16);
  while (in) {
    in.read(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    text.append(buffer.data(), static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxSceneFileBytes) {
      throw fail("the scene file is larger than " + std::to_string(kMaxSceneFileBytes >> 20) + " MiB");
    }
  }
  if (in.bad()) throw fail(std::string("cannot read the scene file: ") + std::strerror(errno));
  return ParseScene(text, path);
}

}  // namespace pushgrasp::planner

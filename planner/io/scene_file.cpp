#include "planner/io/scene_file.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <utility>

#include "geometry/errors/invalid_geometry.hpp"
#include "geometry/pose2.hpp"
#include "geometry/rigid_transform.hpp"
#include "geometry/errors/input_file.hpp"
#include "geometry/physical_limits.hpp"
#include "planner/io/internal/yaml_reader.hpp"
#include "planner/io/robot_file.hpp"

namespace pushgrasp::planner {

using geometry::PolygonSet;
using geometry::Vec2;

namespace {

using yaml::CountOfNumbers;
using yaml::Describe;
using yaml::Element;
using yaml::Field;
using yaml::FormatNumber;
using yaml::JoinNames;
using yaml::MapFields;
using yaml::MarkOf;
using yaml::Printable;
using yaml::Quoted;
using yaml::ParseShape;
using yaml::Reader;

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
    const std::optional<double> value = reader.ReadNumberIn(*height, yaml::kCoordinate);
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
  if (polygon->value.size() > static_cast<std::size_t>(limits::kMaxSupportVertices)) {
    reader.Error(*polygon, "at most " + std::to_string(limits::kMaxSupportVertices) + " points, got " +
                               std::to_string(polygon->value.size()));
    return std::nullopt;
  }
  std::size_t i = 0;
  for (const YAML::Node& point : polygon->value) {
    const Field element = Element(*polygon, i++, point);
    const std::optional<std::vector<double>> xy = reader.ReadNumbersIn(element, yaml::kCoordinate);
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
    if (const std::optional<double> value = reader.ReadNumberIn(*epsilon, {kMinEpsilon, kMaxEpsilon})) {
      options.epsilon = *value;
    }
  }
  if (const std::optional<Field> slices = fields.Optional("uncertainty_slices")) {
    if (const std::optional<int> value = reader.ReadInt(*slices, 1, kMaxUncertaintySlices)) {
      options.uncertainty_slices = *value;
    }
  }
  if (const std::optional<Field> slices = fields.Optional("goal_slices")) {
    if (const std::optional<int> value = reader.ReadInt(*slices, 1, kMaxGoalSlices)) options.goal_slices = *value;
  }
  return options;
}


/// The pose fields of an object: position (z, if given, must be the support height), and yaw or
/// a quaternion about z. Returns (x, y, theta).
std::optional<Vec2> ParsePosition(Reader& reader, const Field& field, const std::optional<double>& support_height) {
  const std::optional<std::vector<double>> position = reader.ReadNumbersIn(field, yaml::kCoordinate);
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
    theta = reader.ReadNumberIn(*yaw, yaml::kAngle);
  } else if (orientation) {
    theta = ParseOrientation(reader, *orientation);
  }
  if (!position || !theta) return std::nullopt;
  return PoseFields{*position, geometry::WrapAngle(*theta), *position_field};
}

/// The `robot` section: `description` (a file that exists, relative to the scene's folder) and
/// `base` (position [x, y, z]; `yaw` or a unit quaternion `orientation` [x, y, z, w]).
std::optional<SceneRobot> ParseRobot(Reader& reader, const Field& field, const std::string& file_name) {
  if (!reader.ExpectMap(field)) return std::nullopt;
  const MapFields fields(reader, field, {"description", "base"});
  SceneRobot robot;
  bool ok = true;
  if (const std::optional<Field> description = fields.Required("description")) {
    const std::optional<std::string> path = reader.ReadName(*description);
    if (path) {
      const std::filesystem::path resolved = std::filesystem::path(file_name).parent_path() / *path;
      try {
        CheckInputFile(resolved.string(), "robot description file", kMaxRobotFileBytes);
      } catch (const InputError& e) {
        std::vector<Diagnostic> none;  // CheckInputFile's diagnostics have no line
        reader.ReferencedFileFailed(*description, resolved.string(), "robot description file", e, none);
        ok = false;
      }
      robot.description = resolved.string();
    } else {
      ok = false;
    }
  } else {
    ok = false;
  }
  const std::optional<Field> base = fields.Required("base");
  if (!base || !reader.ExpectMap(*base)) return std::nullopt;
  const MapFields pose(reader, *base, {"position", "yaw", "orientation"});
  if (const std::optional<Field> position = pose.Required("position")) {
    const std::optional<std::vector<double>> p = reader.ReadNumbersIn(*position, yaml::kCoordinate);
    if (p && p->size() == 3) {
      robot.base.translation() = Eigen::Vector3d((*p)[0], (*p)[1], (*p)[2]);
    } else {
      if (p) reader.Error(*position, "expected [x, y, z], got " + CountOfNumbers(p->size()));
      ok = false;
    }
  } else {
    ok = false;
  }
  const std::optional<Field> yaw = pose.Optional("yaw"), orientation = pose.Optional("orientation");
  if (yaw && orientation) {
    reader.Error(*base, "give either 'yaw' or 'orientation', not both");
    ok = false;
  } else if (yaw) {
    const std::optional<double> angle = reader.ReadNumberIn(*yaw, yaml::kAngle);
    if (angle) robot.base.linear() = Eigen::AngleAxisd(*angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    ok = ok && angle.has_value();
  } else if (orientation) {
    const std::optional<std::vector<double>> q = reader.ReadNumbers(*orientation);
    if (q && q->size() == 4) {
      const Eigen::Quaterniond rotation((*q)[3], (*q)[0], (*q)[1], (*q)[2]);
      if (std::abs(rotation.norm() - 1) > kSceneTolerance) {
        reader.Error(*orientation, "not a unit quaternion: its norm is " + FormatNumber(rotation.norm()));
        ok = false;
      } else {
        robot.base.linear() = rotation.normalized().toRotationMatrix();
      }
    } else {
      if (q) reader.Error(*orientation, "expected a quaternion [x, y, z, w], got " + CountOfNumbers(q->size()));
      ok = false;
    }
  }
  if (!ok) return std::nullopt;
  return robot;
}

/// sigma_x, sigma_y in kSigmaXy and sigma_theta in kSigmaTheta, or the defaults when the field is
/// absent.
std::optional<std::vector<double>> ParseSigma(Reader& reader, const std::optional<Field>& field) {
  if (!field) return std::vector<double>{kDefaultSigmaXy, kDefaultSigmaXy, kDefaultSigmaTheta};
  const std::optional<std::vector<double>> sigma = reader.ReadNumbers(*field);
  if (!sigma) return std::nullopt;
  if (sigma->size() != 3) {
    reader.Error(*field, "expected [sigma_x, sigma_y, sigma_theta], got " + CountOfNumbers(sigma->size()));
    return std::nullopt;
  }
  bool ok = true;
  const char* names[] = {"sigma_x", "sigma_y", "sigma_theta"};
  for (std::size_t i = 0; i < 3; ++i) {
    const yaml::Range& range = i < 2 ? yaml::kSigmaXy : yaml::kSigmaTheta;
    ok = reader.CheckIn(Element(*field, i, field->value[i]), (*sigma)[i], range, names[i]) && ok;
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
  const std::optional<mechanics::ObjectShape> shape = ParseShape(reader, fields);
  const std::optional<Field> pose_field = fields.Required("pose");
  const std::optional<PoseFields> pose = pose_field ? ParsePose(reader, *pose_field, support_height) : std::nullopt;
  const std::optional<std::vector<double>> sigma = ParseSigma(reader, fields.Optional("sigma"));
  if (pose) entry.position_field = pose->position_field;
  if (!entry.name || !shape || !pose || !sigma) return entry;
  const regions::PoseGaussian estimate{pose->position.x(), pose->position.y(), pose->theta,
                                       (*sigma)[0],       (*sigma)[1],       (*sigma)[2]};
  entry.object = SceneObject{*entry.name, *shape, estimate};
  return entry;
}

std::string Label(const ObjectEntry& entry) {
  // Appended piece by piece: `" " + std::string&&` trips GCC 12's bogus -Wrestrict (bug 105329).
  std::string label = entry.field.path;
  if (entry.name) {
    label += ' ';
    label += Quoted(*entry.name);
  }
  return label;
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

/// Whether `objects` can be read as a list of objects: a sequence, not too long.
bool ObjectsReadable(const Field& field) {
  return field.value.IsSequence() && field.value.size() <= static_cast<std::size_t>(limits::kMaxSceneObjects);
}

std::vector<ObjectEntry> ParseObjects(Reader& reader, const Field& field, const std::optional<double>& support_height) {
  std::vector<ObjectEntry> entries;
  if (!field.value.IsSequence()) {
    reader.Error(field, "expected a sequence of objects, got " + Describe(field.value));
    return entries;
  }
  if (!ObjectsReadable(field)) {
    reader.Error(field, "at most " + std::to_string(limits::kMaxSceneObjects) + " objects, got " +
                            std::to_string(field.value.size()));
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
  const YAML::Node root = yaml::ParseDocument(yaml_text, file_name, "scene file");

  Reader reader(file_name);
  const Field top{"", YAML::Node(), root};
  if (!root.IsMap()) {
    reader.Error(top, "expected a map of scene fields (name, support, objects, goal, options, robot), got " +
                          Describe(root));
    throw InputError(reader.TakeDiagnostics());
  }
  const MapFields fields(reader, top, {"name", "support", "objects", "goal", "options", "robot"});
  Scene scene;
  scene.file = file_name;
  if (const std::optional<Field> name = fields.Required("name")) scene.name = reader.ReadName(*name).value_or("");

  const std::optional<Field> support_field = fields.Required("support");
  const std::optional<SceneSupport> support = support_field ? ParseSupport(reader, *support_field) : std::nullopt;
  const std::optional<double> support_height = support ? std::optional(support->height) : std::nullopt;

  scene.options = ParseOptions(reader, fields.Optional("options"));
  if (const std::optional<Field> robot = fields.Optional("robot")) scene.robot = ParseRobot(reader, *robot, file_name);

  const std::optional<Field> objects_field = fields.Required("objects");
  const std::vector<ObjectEntry> entries =
      objects_field ? ParseObjects(reader, *objects_field, support_height) : std::vector<ObjectEntry>{};
  if (support) CheckPlacements(reader, *support, entries);

  if (const std::optional<Field> goal = fields.Required("goal")) {
    const bool objects_readable = objects_field && ObjectsReadable(*objects_field);
    scene.goal_object = ParseGoal(reader, *goal, entries, objects_readable).value_or("");
  }

  std::vector<Diagnostic> diagnostics = reader.TakeDiagnostics();
  if (!diagnostics.empty()) throw InputError(std::move(diagnostics));
  // Every parser above reports before giving up on a value, so nothing can be missing here.
  const bool complete = support && objects_field && ObjectsReadable(*objects_field) &&
                        std::all_of(entries.begin(), entries.end(),
                                               [](const ObjectEntry& entry) { return entry.object.has_value(); });
  if (!complete) throw std::logic_error("ParseScene: '" + file_name + "' lost a value without a diagnostic");
  scene.support = *support;
  for (const ObjectEntry& entry : entries) scene.objects.push_back(*entry.object);
  return scene;
}

Scene LoadScene(const std::string& path) {
  return ParseScene(ReadInputFile(path, "scene file", kMaxSceneFileBytes), path);
}

}  // namespace pushgrasp::planner

#include "planner/io/scene_file.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "geometry/errors/invalid_geometry.hpp"
#include "geometry/pose2.hpp"
#include "geometry/rigid_transform.hpp"
#include "geometry/errors/input_file.hpp"
#include "geometry/physical_limits.hpp"
#include "planner/collision_scene.hpp"
#include "planner/io/internal/yaml_reader.hpp"
#include "planner/io/robot_file.hpp"
#include "robot/collision_world.hpp"
#include "robot/mesh_loader.hpp"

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

/// [lo, hi] within `range` with lo <= hi, or a single number v for [v, v].
std::optional<ParameterInterval> ParseInterval(Reader& reader, const Field& field, const yaml::Range& range) {
  if (field.value.IsScalar()) {
    const std::optional<double> value = reader.ReadNumberIn(field, range);
    if (!value) return std::nullopt;
    return ParameterInterval{*value, *value};
  }
  const std::optional<std::vector<double>> values = reader.ReadNumbersIn(field, range);
  if (!values) return std::nullopt;
  if (values->size() != 2) {
    reader.Error(field, "expected a range [lo, hi] or one number, got " + CountOfNumbers(values->size()));
    return std::nullopt;
  }
  if (!((*values)[0] <= (*values)[1])) {
    reader.Error(field, "expected lo <= hi, got [" + FormatNumber((*values)[0]) + ", " + FormatNumber((*values)[1]) + "]");
    return std::nullopt;
  }
  return ParameterInterval{(*values)[0], (*values)[1]};
}

/// The options, and where the scene-wide c was given (checked against each object it applies to).
struct OptionsEntry {
  SceneOptions options;
  std::optional<Field> c_field;
};

OptionsEntry ParseOptions(Reader& reader, const std::optional<Field>& field) {
  OptionsEntry entry;
  SceneOptions& options = entry.options;
  if (!field || !reader.ExpectMap(*field)) return entry;
  const MapFields fields(reader, *field, {"epsilon", "uncertainty_slices", "goal_slices", "mass", "mu", "c"});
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
  if (const std::optional<Field> mass = fields.Optional("mass")) {
    if (const std::optional<double> value = reader.ReadNumberIn(*mass, yaml::kMass)) options.mass = *value;
  }
  if (const std::optional<Field> mu = fields.Optional("mu")) {
    if (const std::optional<ParameterInterval> value = ParseInterval(reader, *mu, yaml::kFriction)) options.mu = *value;
  }
  if (const std::optional<Field> c = fields.Optional("c")) {
    options.c = ParseInterval(reader, *c, yaml::kLimitSurfaceC);
    if (options.c) entry.c_field = c;
  }
  return entry;
}


/// An object's position [x, y] or [x, y, z]. With one support (`support_height` set) z, if given,
/// must be its height; with several, z chooses the support (CheckPlacements).
struct Position {
  Vec2 xy;
  std::optional<double> z;
};

std::optional<Position> ParsePosition(Reader& reader, const Field& field, const std::optional<double>& support_height) {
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
  return Position{Vec2((*position)[0], (*position)[1]),
                  position->size() == 3 ? std::optional((*position)[2]) : std::nullopt};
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
  Position position;
  double theta = 0;
  Field position_field;
};

std::optional<PoseFields> ParsePose(Reader& reader, const Field& field, const std::optional<double>& support_height) {
  if (!reader.ExpectMap(field)) return std::nullopt;
  const MapFields fields(reader, field, {"position", "yaw", "orientation"});
  const std::optional<Field> position_field = fields.Required("position");
  const std::optional<Position> position =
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
/// duplicate and goal checks), where to point at for problems of the pose, and the position's z.
struct ObjectEntry {
  Field field;
  std::optional<std::string> name;
  std::optional<SceneObject> object;
  std::optional<Field> position_field;
  std::optional<double> z;
};

std::string Label(const ObjectEntry& entry) {
  // Appended piece by piece: `" " + std::string&&` trips GCC 12's bogus -Wrestrict (bug 105329).
  std::string label = entry.field.path;
  if (entry.name) {
    label += ' ';
    label += Quoted(*entry.name);
  }
  return label;
}

/// c at most the bounding radius: no pressure distribution has more.
bool CheckC(Reader& reader, const Field& field, const ParameterInterval& c, const mechanics::ObjectShape& shape,
            const std::string& whose, const std::string& hint = "") {
  if (c.hi <= shape.BoundingRadius()) return true;
  reader.Error(field, "c must be <= the bounding radius " + FormatNumber(shape.BoundingRadius()) + " m of " + whose +
                          " (no pressure distribution has more), got " + FormatNumber(c.hi) + hint);
  return false;
}

/// The physical parameters of an object: its own, or the options' defaults.
struct PhysicsFields {
  double mass = kDefaultMass;
  bool movable = true;
  ParameterInterval mu;
  std::optional<ParameterInterval> c;
};

std::optional<PhysicsFields> ParsePhysics(Reader& reader, const MapFields& fields, const OptionsEntry& options,
                                          const std::optional<mechanics::ObjectShape>& shape, const Field& object) {
  PhysicsFields physics{options.options.mass, true, options.options.mu, options.options.c};
  bool ok = true;
  if (const std::optional<Field> mass = fields.Optional("mass")) {
    const std::optional<double> value = reader.ReadNumberIn(*mass, yaml::kMass);
    ok = ok && value.has_value();
    if (value) physics.mass = *value;
  }
  if (const std::optional<Field> movable = fields.Optional("movable")) {
    const std::optional<bool> value = reader.ReadBool(*movable);
    ok = ok && value.has_value();
    if (value) physics.movable = *value;
  }
  if (const std::optional<Field> mu = fields.Optional("mu")) {
    const std::optional<ParameterInterval> value = ParseInterval(reader, *mu, yaml::kFriction);
    ok = ok && value.has_value();
    if (value) physics.mu = *value;
  }
  if (const std::optional<Field> c = fields.Optional("c")) {
    const std::optional<ParameterInterval> value = ParseInterval(reader, *c, yaml::kLimitSurfaceC);
    ok = ok && value.has_value() && (!shape || CheckC(reader, *c, *value, *shape, "the object"));
    physics.c = value;
  } else if (physics.c && options.c_field && shape) {
    std::string whose = object.path;
    if (const std::optional<Field> name = fields.Optional("name"); name && name->value.IsScalar()) {
      whose += ' ';
      whose += Quoted(name->value.Scalar());
    }
    ok = CheckC(reader, *options.c_field, *physics.c, *shape, whose, "; give that object its own 'c'") && ok;
  }
  if (!ok) return std::nullopt;
  return physics;
}

ObjectEntry ParseObject(Reader& reader, const Field& field, const std::optional<double>& support_height,
                        const OptionsEntry& options) {
  ObjectEntry entry{field, std::nullopt, std::nullopt, std::nullopt, std::nullopt};
  if (!reader.ExpectMap(field)) return entry;
  const MapFields fields(reader, field,
                         {"name", "type", "dimensions", "pose", "sigma", "mass", "mu", "c", "movable"});
  if (const std::optional<Field> name = fields.Required("name")) entry.name = reader.ReadName(*name);
  const std::optional<mechanics::ObjectShape> shape = ParseShape(reader, fields);
  const std::optional<Field> pose_field = fields.Required("pose");
  const std::optional<PoseFields> pose = pose_field ? ParsePose(reader, *pose_field, support_height) : std::nullopt;
  const std::optional<std::vector<double>> sigma = ParseSigma(reader, fields.Optional("sigma"));
  const std::optional<PhysicsFields> physics = ParsePhysics(reader, fields, options, shape, field);
  if (pose) {
    entry.position_field = pose->position_field;
    entry.z = pose->position.z;
  }
  if (!entry.name || !shape || !pose || !sigma || !physics) return entry;
  const regions::PoseGaussian estimate{pose->position.xy.x(), pose->position.xy.y(), pose->theta,
                                       (*sigma)[0],          (*sigma)[1],          (*sigma)[2]};
  entry.object = SceneObject{.name = *entry.name,
                             .shape = *shape,
                             .estimate = estimate,
                             .mass = physics->mass,
                             .movable = physics->movable,
                             .support = 0,  // set by CheckPlacements
                             .mu = physics->mu,
                             .c = physics->c};
  return entry;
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

/// "'table' at z = 0.75, 'shelf' at z = 1".
std::string SupportList(const std::vector<SceneSupport>& supports, const std::vector<std::size_t>& which) {
  std::string list;
  for (const std::size_t i : which) {
    if (!list.empty()) list += ", ";
    list += Quoted(supports[i].name) + " at z = " + FormatNumber(supports[i].height);
  }
  return list;
}

/// Which support each object rests on (stored in its `support`): the one whose height its z
/// equals (when given) and whose polygon holds its outer footprint at the estimate; and
/// footprints whose interiors intersect at heights that overlap (also for an object that is not
/// inside the one support at its height). Returns, per entry, the support it rests on, or none.
std::vector<std::optional<std::size_t>> CheckPlacements(Reader& reader, const std::vector<SceneSupport>& supports,
                                                        std::vector<ObjectEntry>& entries) {
  std::vector<std::size_t> all(supports.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  std::vector<std::optional<PolygonSet>> footprints;
  std::vector<std::optional<std::size_t>> stands_on(entries.size()), resolved(entries.size());
  for (std::size_t j = 0; j < entries.size(); ++j) {
    ObjectEntry& entry = entries[j];
    footprints.push_back(entry.object ? std::optional(FootprintAtEstimateOuter(*entry.object)) : std::nullopt);
    if (!footprints[j]) continue;
    const YAML::Mark at = MarkOf(*entry.position_field);
    std::vector<std::size_t> at_height, on;
    for (const std::size_t i : all) {
      if (entry.z && std::abs(*entry.z - supports[i].height) > kSceneTolerance) continue;
      at_height.push_back(i);
      if (supports[i].area.Contains(*footprints[j])) on.push_back(i);
    }
    if (at_height.size() == 1) stands_on[j] = at_height[0];
    if (on.size() == 1) {
      entry.object->support = on[0];
      stands_on[j] = resolved[j] = on[0];
    } else if (at_height.empty()) {
      reader.Error(at, Label(entry) + ": z = " + FormatNumber(*entry.z) + " but no support is at that height (" +
                           SupportList(supports, all) + ")");
    } else if (on.empty() && at_height.size() == 1) {
      reader.Error(at, Label(entry) + ": footprint at the estimated pose is not inside support " +
                           Quoted(supports[at_height[0]].name));
    } else if (on.empty()) {
      reader.Error(at, Label(entry) + ": footprint at the estimated pose is not inside any support (" +
                           SupportList(supports, at_height) + ")");
    } else {
      reader.Error(at, Label(entry) + ": footprint at the estimated pose lies on several supports (" +
                           SupportList(supports, on) + ")" +
                           (entry.z ? std::string() : std::string(": give the position's z to choose one")));
    }
  }
  for (std::size_t j = 0; j < entries.size(); ++j) {
    if (!stands_on[j]) continue;
    const double bottom_j = supports[*stands_on[j]].height, top_j = bottom_j + entries[j].object->shape.height();
    for (std::size_t i = 0; i < j; ++i) {
      if (!stands_on[i]) continue;
      const double bottom_i = supports[*stands_on[i]].height, top_i = bottom_i + entries[i].object->shape.height();
      if (std::max(bottom_i, bottom_j) < std::min(top_i, top_j) && footprints[i]->Intersects(*footprints[j])) {
        reader.Error(MarkOf(*entries[j].position_field),
                     Label(entries[j]) + " overlaps " + Label(entries[i]) + " at their estimated poses");
      }
    }
  }
  return resolved;
}

/// A static body the objects must stay clear of, and how messages name it.
struct StaticBody {
  std::string label;  ///< "support 'shelf'", "obstacle 'left_wall'"
  geometry::TriangleMesh mesh;
};

/// Each object standing on its support is clear of every support's slab and every obstacle: the
/// prism of its outer footprint at the estimate, from kSceneTolerance above its support to its
/// top, does not meet the body's solid (touching counts). Exact, by the collision world.
void CheckClearOfStatics(Reader& reader, const std::vector<SceneSupport>& supports,
                         const std::vector<StaticBody>& statics, const std::vector<ObjectEntry>& entries,
                         const std::vector<std::optional<std::size_t>>& stands_on) {
  robot::CollisionWorld world;
  std::vector<std::size_t> entry_of;  // by object id
  for (std::size_t j = 0; j < entries.size(); ++j) {
    if (!stands_on[j]) continue;
    const SceneObject& object = *entries[j].object;
    const double bottom = supports[*stands_on[j]].height;
    world.AddObject(object.name, geometry::Prism(FootprintAtEstimateOuter(object).ToDoubles(),
                                                 bottom + kSceneTolerance, bottom + object.shape.height()));
    entry_of.push_back(j);
  }
  if (entry_of.empty()) return;
  const Eigen::Isometry3d identity = Eigen::Isometry3d::Identity();
  for (const StaticBody& body : statics) {
    world.SetRobot({body.mesh});
    world.Commit();
    for (const int id : world.RobotPenetrations({&identity, 1}).objects) {
      const ObjectEntry& entry = entries[entry_of[static_cast<std::size_t>(id)]];
      reader.Error(MarkOf(*entry.position_field), Label(entry) + " overlaps " + body.label + " at its estimated pose");
    }
  }
}

/// Whether `objects` can be read as a list of objects: a sequence, not too long.
bool ObjectsReadable(const Field& field) {
  return field.value.IsSequence() && field.value.size() <= static_cast<std::size_t>(limits::kMaxSceneObjects);
}

std::vector<ObjectEntry> ParseObjects(Reader& reader, const Field& field, const std::optional<double>& support_height,
                                      const OptionsEntry& options) {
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
    entries.push_back(ParseObject(reader, Element(field, i++, object), support_height, options));
  }
  CheckNames(reader, entries);
  return entries;
}

/// A named entry of `supports` or `obstacles`, for the check that their names are unique.
struct NamedEntry {
  Field field;
  std::optional<std::string> name;
};

/// Support and obstacle names are unique together (they name the collision world's static bodies).
void CheckStaticNames(Reader& reader, const std::vector<NamedEntry>& entries) {
  for (std::size_t j = 0; j < entries.size(); ++j) {
    if (!entries[j].name) continue;
    for (std::size_t i = 0; i < j; ++i) {
      if (entries[i].name != entries[j].name) continue;
      reader.Error(entries[j].field, "duplicate name " + Quoted(*entries[j].name) + " (first used by " +
                                         entries[i].field.path + " at line " +
                                         std::to_string(MarkOf(entries[i].field).line + 1) +
                                         "; supports and obstacles share one set of names)");
      break;
    }
  }
}

/// The name of a map entry, if it has a readable one (reported by whoever reads it otherwise).
std::optional<std::string> PeekName(const Field& field) {
  if (!field.value.IsMap()) return std::nullopt;
  const YAML::Node name = field.value["name"];
  if (!name.IsDefined() || !name.IsScalar() || name.Scalar().empty()) return std::nullopt;
  return name.Scalar();
}

/// `support` (one) or `supports` (a list of 1 to limits::kMaxSceneSupports): every support when
/// all of them are valid, otherwise nullopt after reporting.
std::optional<std::vector<SceneSupport>> ParseSupports(Reader& reader, const std::optional<Field>& single,
                                                       const std::optional<Field>& list, const Field& top,
                                                       std::vector<NamedEntry>& names) {
  if (single && list) {
    reader.Error(list->key.Mark(), "give either 'support' or 'supports', not both");
    return std::nullopt;
  }
  if (!single && !list) {
    reader.Error(top, "missing field 'support' (or 'supports', a list of them)");
    return std::nullopt;
  }
  if (single) {
    names.push_back({*single, PeekName(*single)});
    std::optional<SceneSupport> support = ParseSupport(reader, *single);
    if (!support) return std::nullopt;
    return std::vector<SceneSupport>{std::move(*support)};
  }
  if (!list->value.IsSequence() || list->value.size() == 0) {
    reader.Error(*list, "expected a sequence of supports, got " +
                            (list->value.IsSequence() ? std::string("an empty one") : Describe(list->value)));
    return std::nullopt;
  }
  if (list->value.size() > static_cast<std::size_t>(limits::kMaxSceneSupports)) {
    reader.Error(*list, "at most " + std::to_string(limits::kMaxSceneSupports) + " supports, got " +
                            std::to_string(list->value.size()));
    return std::nullopt;
  }
  std::vector<SceneSupport> supports;
  bool ok = true;
  std::size_t i = 0;
  for (const YAML::Node& node : list->value) {
    const Field element = Element(*list, i++, node);
    names.push_back({element, PeekName(element)});
    std::optional<SceneSupport> support = ParseSupport(reader, element);
    ok = ok && support.has_value();
    if (support) supports.push_back(std::move(*support));
  }
  if (!ok) return std::nullopt;
  return supports;
}

/// An obstacle's pose: `position` [x, y, z] (m) and `yaw` or a unit quaternion about z.
std::optional<Eigen::Isometry3d> ParseObstaclePose(Reader& reader, const Field& field) {
  if (!reader.ExpectMap(field)) return std::nullopt;
  const MapFields fields(reader, field, {"position", "yaw", "orientation"});
  std::optional<Eigen::Vector3d> position;
  if (const std::optional<Field> position_field = fields.Required("position")) {
    const std::optional<std::vector<double>> p = reader.ReadNumbersIn(*position_field, yaml::kCoordinate);
    if (p && p->size() != 3) reader.Error(*position_field, "expected [x, y, z], got " + CountOfNumbers(p->size()));
    if (p && p->size() == 3) position = Eigen::Vector3d((*p)[0], (*p)[1], (*p)[2]);
  }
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
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.translation() = *position;
  X_WB.linear() = Eigen::AngleAxisd(geometry::WrapAngle(*theta), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return X_WB;
}

/// `scale`: one factor or [x, y, z], each in kMeshScale.
std::optional<geometry::Vec3> ParseScale(Reader& reader, const std::optional<Field>& field) {
  if (!field) return geometry::Vec3::Ones();
  if (field->value.IsScalar()) {
    const std::optional<double> factor = reader.ReadNumberIn(*field, yaml::kMeshScale);
    if (!factor) return std::nullopt;
    return geometry::Vec3::Constant(*factor);
  }
  const std::optional<std::vector<double>> factors = reader.ReadNumbersIn(*field, yaml::kMeshScale);
  if (!factors) return std::nullopt;
  if (factors->size() != 3) {
    reader.Error(*field, "expected a factor or [x, y, z], got " + CountOfNumbers(factors->size()));
    return std::nullopt;
  }
  return geometry::Vec3((*factors)[0], (*factors)[1], (*factors)[2]);
}

/// The mesh file of a `type: mesh` obstacle, in its own frame: read by robot::LoadMeshFile
/// (relative to the scene's folder) and closed.
std::optional<geometry::TriangleMesh> ParseObstacleMesh(Reader& reader, const Field& field, const geometry::Vec3& scale,
                                                        const std::string& scene_file,
                                                        std::vector<Diagnostic>& follow, std::string& resolved) {
  const std::optional<std::string> path = reader.ReadName(field);
  if (!path) return std::nullopt;
  resolved = (std::filesystem::path(scene_file).parent_path() / *path).string();
  const std::string quoted = "'" + Printable(resolved) + "'";
  try {
    geometry::TriangleMesh mesh = robot::LoadMeshFile(resolved, scale);
    if (!mesh.IsClosed()) {
      reader.Error(field, quoted + ": the mesh is not closed (each edge must join two triangles, once each way): an "
                                   "obstacle must bound a solid");
      return std::nullopt;
    }
    return mesh;
  } catch (const InputError& e) {
    reader.ReferencedFileFailed(field, resolved, "mesh file", e, follow);
  } catch (const std::invalid_argument& e) {
    reader.Error(field, quoted + ": " + Printable(e.what()));
  }
  return std::nullopt;
}

/// One entry of `obstacles`: `name`, `type` (box or mesh), `dimensions` (box: [x, y, z] full
/// sizes in kObstacleSize) or `mesh` and optional `scale` (mesh), and a `pose`.
std::optional<SceneObstacle> ParseObstacle(Reader& reader, const Field& field, const std::string& scene_file,
                                           std::vector<Diagnostic>& follow) {
  if (!reader.ExpectMap(field)) return std::nullopt;
  const MapFields fields(reader, field, {"name", "type", "dimensions", "mesh", "scale", "pose"});
  SceneObstacle obstacle;
  bool ok = true;
  if (const std::optional<Field> name = fields.Required("name")) {
    const std::optional<std::string> value = reader.ReadName(*name);
    ok = ok && value.has_value();
    if (value) obstacle.name = *value;
  } else {
    ok = false;
  }
  const std::optional<Field> pose_field = fields.Required("pose");
  const std::optional<Eigen::Isometry3d> X_WB = pose_field ? ParseObstaclePose(reader, *pose_field) : std::nullopt;
  ok = ok && X_WB.has_value();
  const std::optional<Field> type = fields.Required("type");
  const std::optional<Field> dimensions = fields.Optional("dimensions");
  const std::optional<Field> mesh = fields.Optional("mesh");
  const std::optional<Field> scale = fields.Optional("scale");
  const std::string kind = type && type->value.IsScalar() && type->value.Tag() != "!" ? type->value.Scalar() : "";
  if (!type) return std::nullopt;
  if (kind == "box") {
    if (mesh) reader.Error(mesh->key.Mark(), field.path + ": 'mesh' is for obstacles of type 'mesh'");
    if (scale) reader.Error(scale->key.Mark(), field.path + ": 'scale' is for obstacles of type 'mesh'");
    ok = ok && !mesh && !scale;
    if (!dimensions) {
      reader.Error(field, "missing field 'dimensions' (a box's [x, y, z] full sizes)");
      return std::nullopt;
    }
    const std::optional<std::vector<double>> size = reader.ReadNumbersIn(*dimensions, yaml::kObstacleSize);
    if (size && size->size() != 3) {
      reader.Error(*dimensions, "a box needs 3 dimensions [x, y, z], got " + CountOfNumbers(size->size()));
    }
    if (!ok || !size || size->size() != 3) return std::nullopt;
    obstacle.box = ObstacleBox{geometry::Vec3((*size)[0], (*size)[1], (*size)[2]), *X_WB};
    obstacle.mesh = geometry::BoxMesh(obstacle.box->size / 2).Transformed(*X_WB);
  } else if (kind == "mesh") {
    if (dimensions) {
      reader.Error(dimensions->key.Mark(),
                   field.path + ": 'dimensions' is for obstacles of type 'box' (a mesh's size is its file's, times 'scale')");
      ok = false;
    }
    const std::optional<geometry::Vec3> factors = ParseScale(reader, scale);
    if (!mesh) {
      reader.Error(field, "missing field 'mesh' (the mesh file, relative to the scene file)");
      return std::nullopt;
    }
    if (!factors) return std::nullopt;
    const std::optional<geometry::TriangleMesh> loaded =
        ParseObstacleMesh(reader, *mesh, *factors, scene_file, follow, obstacle.mesh_file);
    if (!ok || !loaded) return std::nullopt;
    obstacle.mesh = loaded->Transformed(*X_WB);
  } else {
    reader.Error(*type, (type->value.IsScalar() ? "unknown obstacle type " + Quoted(type->value.Scalar())
                                                : "expected an obstacle type, got " + Describe(type->value)) +
                            " (allowed: box, mesh)");
    return std::nullopt;
  }
  const Eigen::AlignedBox3d bounds = obstacle.mesh.Bounds();
  if (!(bounds.min().cwiseAbs().maxCoeff() <= limits::kMaxCoordinate &&
        bounds.max().cwiseAbs().maxCoeff() <= limits::kMaxCoordinate)) {
    reader.Error(*pose_field, "the obstacle reaches beyond " + FormatNumber(limits::kMaxCoordinate) +
                                  " m of the world origin (every coordinate must be within it)");
    return std::nullopt;
  }
  return obstacle;
}

/// The `obstacles` list (at most limits::kMaxSceneObstacles); nullopt for an entry that is bad.
std::vector<std::optional<SceneObstacle>> ParseObstacles(Reader& reader, const Field& field,
                                                         const std::string& scene_file, std::vector<NamedEntry>& names,
                                                         std::vector<Diagnostic>& follow, bool& ok) {
  std::vector<std::optional<SceneObstacle>> obstacles;
  if (!field.value.IsSequence()) {
    reader.Error(field, "expected a sequence of obstacles, got " + Describe(field.value));
    ok = false;
    return obstacles;
  }
  if (field.value.size() > static_cast<std::size_t>(limits::kMaxSceneObstacles)) {
    reader.Error(field, "at most " + std::to_string(limits::kMaxSceneObstacles) + " obstacles, got " +
                            std::to_string(field.value.size()));
    ok = false;
    return obstacles;
  }
  std::size_t i = 0;
  for (const YAML::Node& node : field.value) {
    const Field element = Element(field, i++, node);
    names.push_back({element, PeekName(element)});
    obstacles.push_back(ParseObstacle(reader, element, scene_file, follow));
    ok = ok && obstacles.back().has_value();
  }
  return obstacles;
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
    reader.Error(top, "expected a map of scene fields (name, support or supports, obstacles, objects, goal, options, "
                      "robot), got " +
                          Describe(root));
    throw InputError(reader.TakeDiagnostics());
  }
  const MapFields fields(reader, top,
                         {"name", "support", "supports", "obstacles", "objects", "goal", "options", "robot"});
  Scene scene;
  scene.file = file_name;
  if (const std::optional<Field> name = fields.Required("name")) scene.name = reader.ReadName(*name).value_or("");

  std::vector<NamedEntry> static_names;
  const std::optional<std::vector<SceneSupport>> supports =
      ParseSupports(reader, fields.Optional("support"), fields.Optional("supports"), top, static_names);
  // With one support an object's z is checked against its height where it is read.
  const std::optional<double> support_height =
      supports && supports->size() == 1 ? std::optional((*supports)[0].height) : std::nullopt;

  const OptionsEntry options = ParseOptions(reader, fields.Optional("options"));
  scene.options = options.options;
  if (const std::optional<Field> robot = fields.Optional("robot")) scene.robot = ParseRobot(reader, *robot, file_name);

  std::vector<Diagnostic> follow;  // diagnostics of referenced mesh files, after this file's
  bool obstacles_ok = true;
  std::vector<std::optional<SceneObstacle>> obstacles;
  if (const std::optional<Field> obstacles_field = fields.Optional("obstacles")) {
    obstacles = ParseObstacles(reader, *obstacles_field, file_name, static_names, follow, obstacles_ok);
  }
  CheckStaticNames(reader, static_names);

  const std::optional<Field> objects_field = fields.Required("objects");
  std::vector<ObjectEntry> entries =
      objects_field ? ParseObjects(reader, *objects_field, support_height, options) : std::vector<ObjectEntry>{};
  if (supports) {
    const std::vector<std::optional<std::size_t>> resting = CheckPlacements(reader, *supports, entries);
    std::vector<StaticBody> statics;
    for (const SceneSupport& support : *supports) {
      statics.push_back({"support " + Quoted(support.name), SupportSlabMesh(support)});
    }
    for (const std::optional<SceneObstacle>& obstacle : obstacles) {
      if (obstacle) statics.push_back({"obstacle " + Quoted(obstacle->name), obstacle->mesh});
    }
    CheckClearOfStatics(reader, *supports, statics, entries, resting);
  }

  if (const std::optional<Field> goal = fields.Required("goal")) {
    const bool objects_readable = objects_field && ObjectsReadable(*objects_field);
    scene.goal_object = ParseGoal(reader, *goal, entries, objects_readable).value_or("");
  }

  std::vector<Diagnostic> diagnostics = reader.TakeDiagnostics();
  diagnostics.insert(diagnostics.end(), follow.begin(), follow.end());
  if (!diagnostics.empty()) throw InputError(std::move(diagnostics));
  // Every parser above reports before giving up on a value, so nothing can be missing here.
  const bool complete = supports && obstacles_ok && objects_field && ObjectsReadable(*objects_field) &&
                        std::all_of(entries.begin(), entries.end(),
                                    [](const ObjectEntry& entry) { return entry.object.has_value(); });
  if (!complete) throw std::logic_error("ParseScene: '" + file_name + "' lost a value without a diagnostic");
  scene.supports = *supports;
  for (std::optional<SceneObstacle>& obstacle : obstacles) scene.obstacles.push_back(std::move(*obstacle));
  for (const ObjectEntry& entry : entries) scene.objects.push_back(*entry.object);
  return scene;
}

Scene LoadScene(const std::string& path) {
  return ParseScene(ReadInputFile(path, "scene file", kMaxSceneFileBytes), path);
}

}  // namespace pushgrasp::planner

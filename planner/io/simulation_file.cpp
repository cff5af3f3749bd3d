#include "planner/io/simulation_file.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

#include "geometry/errors/contract.hpp"
#include "planner/io/hand_file.hpp"
#include "geometry/errors/input_file.hpp"
#include "planner/io/internal/yaml_reader.hpp"

namespace pushgrasp::planner {

using geometry::Vec2;
using mechanics::ObjectShape;
using mechanics::PressureModel;

Pose2WP Simulation::X_WP() const {
  return {start.x(), start.y(), geometry::WrapAngle(std::atan2(direction.y(), direction.x()) - M_PI / 2)};
}

std::string ToString(PressureModel model) {
  switch (model) {
    case PressureModel::kUniform: return "uniform";
    case PressureModel::kRim: return "rim";
    case PressureModel::kPoint: return "point";
  }
  throw std::logic_error("ToString: unknown PressureModel " + std::to_string(static_cast<int>(model)));
}

namespace {

using yaml::CountOfNumbers;
using yaml::Describe;
using yaml::Element;
using yaml::Field;
using yaml::FormatNumber;
using yaml::JoinNames;
using yaml::MapFields;
using yaml::MarkOf;
using yaml::Quoted;
using yaml::ParseShape;
using yaml::Reader;

// The start-pose check ----------------------------------------------------------------------

std::string PartName(const mechanics::RoundedSegment& part) {
  switch (part.part) {
    case mechanics::RoundedSegment::Part::kPalm: return "palm";
    case mechanics::RoundedSegment::Part::kFinger: return part.a.x() < 0 ? "left finger" : "right finger";
    case mechanics::RoundedSegment::Part::kWrist: return "wrist";
    case mechanics::RoundedSegment::Part::kPusher: return "disk";
  }
  return "part";
}

// Fields -------------------------------------------------------------------------------------

constexpr double kMaxDouble = std::numeric_limits<double>::max();
constexpr yaml::Range kStepRange{kMinSimulationStep, kMaxSimulationStep, "m"};
constexpr yaml::Range kContactToleranceRange{kMinContactTolerance, kMaxContactTolerance, "m"};

/// A point or vector [x, y], each coordinate in `range`.
std::optional<Vec2> ReadPoint(Reader& reader, const Field& field, const yaml::Range& range = yaml::kCoordinate) {
  const std::optional<std::vector<double>> xy = reader.ReadNumbersIn(field, range);
  if (!xy) return std::nullopt;
  if (xy->size() != 2) {
    reader.Error(field, "expected [x, y], got " + CountOfNumbers(xy->size()));
    return std::nullopt;
  }
  return Vec2((*xy)[0], (*xy)[1]);
}

struct ObjectEntry {
  Field pose_field;  // where a bad start pose is reported
  std::optional<ObjectShape> shape;
  std::optional<geometry::Pose2WO> pose;
};

/// type and dimensions, as in scene files (MoveIt's SolidPrimitive order).

std::optional<geometry::Pose2WO> ParsePose(Reader& reader, const Field& field) {
  if (!reader.ExpectMap(field)) return std::nullopt;
  const MapFields fields(reader, field, {"position", "yaw"});
  std::optional<Vec2> position;
  if (const std::optional<Field> position_field = fields.Required("position")) {
    position = ReadPoint(reader, *position_field);
  }
  std::optional<double> yaw = 0.0;
  if (const std::optional<Field> yaw_field = fields.Optional("yaw")) yaw = reader.ReadNumberIn(*yaw_field, yaml::kAngle);
  if (!position || !yaw) return std::nullopt;
  return geometry::Pose2WO{position->x(), position->y(), geometry::WrapAngle(*yaw)};
}

std::optional<ObjectEntry> ParseObject(Reader& reader, const Field& field) {
  if (!reader.ExpectMap(field)) return std::nullopt;
  const MapFields fields(reader, field, {"type", "dimensions", "pose"});
  ObjectEntry entry{field, ParseShape(reader, fields), std::nullopt};
  if (const std::optional<Field> pose = fields.Required("pose")) {
    entry.pose_field = *pose;
    entry.pose = ParsePose(reader, *pose);
  }
  return entry;
}

struct PusherEntry {
  Simulation::PusherKind kind = Simulation::PusherKind::kCircle;
  double radius = 0;
  std::string hand_file;
  std::optional<mechanics::HandGeometry> hand;
  double aperture = 0;
  mechanics::PusherProfile profile;
};

/// The aperture's limits: the hand's (PushGraspProfile, operand for operand) and the object's
/// fit between the fingers' inner sides.
bool CheckAperture(Reader& reader, const Field& field, double aperture, const mechanics::HandGeometry& hand,
                   const std::optional<ObjectShape>& shape) {
  const double r = hand.finger_radius;
  if (!(aperture > 2 * r && aperture / 2 + r <= hand.palm_width / 2)) {
    reader.Error(field, "hand " + Quoted(hand.name) + " cannot take this aperture: it must be in (2 finger_radius, " +
                            "palm_width - 2 finger_radius] = (" + FormatNumber(2 * r) + ", " +
                            FormatNumber(hand.palm_width - 2 * r) + "], got " + FormatNumber(aperture));
    return false;
  }
  if (!shape) return true;
  const double gap = aperture - 2 * r;  // between the fingers' inner sides
  if (shape->kind() == ObjectShape::Kind::kCylinder && !(shape->radius() < gap / 2)) {
    reader.Error(field, "the cylinder (radius " + FormatNumber(shape->radius()) +
                            ") does not fit between the fingers: needs radius < aperture/2 - finger_radius = " +
                            FormatNumber(gap / 2) + ", got aperture " + FormatNumber(aperture));
    return false;
  }
  const double side = std::min(shape->size_x(), shape->size_y());
  if (shape->kind() == ObjectShape::Kind::kBox && !(side < gap)) {
    reader.Error(field, "the box's smaller side (" + FormatNumber(side) +
                            ") does not fit between the fingers: needs side < aperture - 2 finger_radius = " +
                            FormatNumber(gap) + ", got aperture " + FormatNumber(aperture));
    return false;
  }
  return true;
}

/// {type: circle, radius} or {type: hand, hand, aperture}. A hand file that does not load adds
/// a diagnostic at `hand` and its own diagnostics to `hand_diagnostics`.
std::optional<PusherEntry> ParsePusher(Reader& reader, const Field& field, const std::filesystem::path& directory,
                                       const std::optional<ObjectShape>& shape,
                                       std::vector<Diagnostic>& hand_diagnostics) {
  if (!reader.ExpectMap(field)) return std::nullopt;
  const MapFields fields(reader, field, {"type", "radius", "hand", "aperture"});
  const std::optional<Field> type = fields.Required("type");
  if (!type) return std::nullopt;
  PusherEntry entry;
  std::vector<std::string> own, others;
  if (type->value.IsScalar() && type->value.Scalar() == "circle") {
    entry.kind = Simulation::PusherKind::kCircle;
    own = {"radius"};
    others = {"hand", "aperture"};
  } else if (type->value.IsScalar() && type->value.Scalar() == "hand") {
    entry.kind = Simulation::PusherKind::kHand;
    own = {"hand", "aperture"};
    others = {"radius"};
  } else {
    reader.Error(*type, (type->value.IsScalar() ? "unknown pusher type " + Quoted(type->value.Scalar())
                                                : "expected a pusher type, got " + Describe(type->value)) +
                            " (allowed: circle, hand)");
    return std::nullopt;
  }
  bool ok = true;
  for (const std::string& key : others) {
    if (const std::optional<Field> stray = fields.Optional(key)) {
      reader.Error(stray->key.Mark(), field.path + ": a " + type->value.Scalar() + " pusher has no '" + key +
                                       "' (its fields: type, " + JoinNames(own) + ")");
      ok = false;
    }
  }
  if (entry.kind == Simulation::PusherKind::kCircle) {
    const std::optional<Field> radius_field = fields.Required("radius");
    const std::optional<double> radius =
        radius_field ? reader.ReadNumberIn(*radius_field, yaml::kHandSize) : std::nullopt;
    if (!radius || !ok) return std::nullopt;
    entry.radius = *radius;
    entry.profile = mechanics::PusherProfile::Circle(*radius);
    return entry;
  }

  const std::optional<Field> hand_field = fields.Required("hand");
  if (hand_field) {
    if (const std::optional<std::string> name = reader.ReadName(*hand_field)) {
      const std::filesystem::path path(*name);
      entry.hand_file = (path.is_absolute() ? path : (directory / path)).lexically_normal().string();
      try {
        entry.hand = LoadHand(entry.hand_file);
      } catch (const InputError& e) {
        reader.ReferencedFileFailed(*hand_field, entry.hand_file, "hand file", e, hand_diagnostics);
      }
    }
  }
  const std::optional<Field> aperture_field = fields.Required("aperture");
  const std::optional<double> aperture =
      aperture_field ? reader.ReadNumberIn(*aperture_field, yaml::kHandSize) : std::nullopt;
  if (!aperture || !entry.hand || !ok) return std::nullopt;
  if (!CheckAperture(reader, *aperture_field, *aperture, *entry.hand, shape)) return std::nullopt;
  entry.aperture = *aperture;
  entry.profile = entry.hand->PushGraspProfile(*aperture);
  return entry;
}

struct MotionEntry {
  Field distance_field;
  Vec2 start;
  Vec2 direction;
  double distance = 0;
};

/// A yaw (rad) or a non-zero vector [dx, dy]; returns the unit direction.
std::optional<Vec2> ParseDirection(Reader& reader, const Field& field) {
  double number = 0;
  if (field.value.IsScalar() && field.value.Tag() != "!" && YAML::convert<double>::decode(field.value, number)) {
    const std::optional<double> yaw = reader.ReadNumberIn(field, yaml::kAngle);
    if (!yaw) return std::nullopt;
    return Vec2(std::cos(*yaw), std::sin(*yaw));
  }
  if (!field.value.IsSequence()) {
    reader.Error(field, "expected a yaw (rad) or a vector [dx, dy], got " + Describe(field.value));
    return std::nullopt;
  }
  const std::optional<Vec2> vector = ReadPoint(reader, field, {-kMaxDouble, kMaxDouble});
  if (!vector) return std::nullopt;
  // hypot neither overflows nor underflows: every finite non-zero vector has a direction.
  const double norm = std::hypot(vector->x(), vector->y());
  if (!(norm > 0)) {
    reader.Error(field, "the direction vector must be non-zero, got [" + FormatNumber(vector->x()) + ", " +
                            FormatNumber(vector->y()) + "]");
    return std::nullopt;
  }
  return Vec2(vector->x() / norm, vector->y() / norm);
}

std::optional<MotionEntry> ParseMotion(Reader& reader, const Field& field) {
  if (!reader.ExpectMap(field)) return std::nullopt;
  const MapFields fields(reader, field, {"start", "direction", "distance"});
  const std::optional<Field> start_field = fields.Required("start");
  const std::optional<Vec2> start = start_field ? ReadPoint(reader, *start_field) : std::nullopt;
  const std::optional<Field> direction_field = fields.Required("direction");
  const std::optional<Vec2> direction = direction_field ? ParseDirection(reader, *direction_field) : std::nullopt;
  const std::optional<Field> distance_field = fields.Required("distance");
  const std::optional<double> distance =
      distance_field ? reader.ReadNumberIn(*distance_field, yaml::kPushDistance) : std::nullopt;
  if (!start || !direction || !distance) return std::nullopt;
  return MotionEntry{*distance_field, *start, *direction, *distance};
}

struct PhysicsEntry {
  double mu = 0;
  std::optional<PressureModel> pressure;
  double c = 0;
  Vec2 cof_offset = Vec2::Zero();
};

std::optional<PhysicsEntry> ParsePhysics(Reader& reader, const Field& field, const std::optional<ObjectShape>& shape) {
  if (!reader.ExpectMap(field)) return std::nullopt;
  const MapFields fields(reader, field, {"mu", "pressure", "c", "cof_offset"});
  PhysicsEntry entry;
  bool ok = true;
  if (const std::optional<Field> mu_field = fields.Required("mu")) {
    const std::optional<double> mu = reader.ReadNumberIn(*mu_field, yaml::kFriction);
    ok = ok && mu.has_value();
    if (mu) entry.mu = *mu;
  } else {
    ok = false;
  }

  const std::optional<Field> pressure_field = fields.Optional("pressure");
  const std::optional<Field> c_field = fields.Optional("c");
  if (pressure_field && c_field) {
    reader.Error(c_field->key.Mark(), field.path + ": give either 'pressure' or 'c', not both");
    ok = false;
  } else if (!pressure_field && !c_field) {
    reader.Error(field, "missing field 'pressure' (uniform, rim or point) or 'c' (metres)");
    ok = false;
  } else if (pressure_field) {
    const YAML::Node& value = pressure_field->value;
    const std::string name = value.IsScalar() ? value.Scalar() : "";
    if (name == "uniform") {
      entry.pressure = PressureModel::kUniform;
    } else if (name == "rim") {
      entry.pressure = PressureModel::kRim;
    } else if (name == "point") {
      entry.pressure = PressureModel::kPoint;
    } else {
      reader.Error(*pressure_field, (value.IsScalar() ? "unknown pressure model " + Quoted(name)
                                                      : "expected a pressure model, got " + Describe(value)) +
                                        " (allowed: uniform, rim, point)");
      ok = false;
    }
  } else {
    std::optional<double> c = reader.ReadNumberIn(*c_field, yaml::kLimitSurfaceC);
    if (c && shape && !(*c <= shape->BoundingRadius())) {
      reader.Error(*c_field, "must be <= the object's bounding radius " + FormatNumber(shape->BoundingRadius()) +
                                 " m (no pressure distribution has more), got " + FormatNumber(*c));
      c.reset();
    }
    ok = ok && c.has_value();
    if (c) entry.c = *c;
  }

  if (const std::optional<Field> cof_field = fields.Optional("cof_offset")) {
    const std::optional<Vec2> cof = ReadPoint(reader, *cof_field);
    if (cof && shape && !mechanics::RoundedPolygon::Footprint(*shape).Contains(*cof)) {
      reader.Error(*cof_field, "the centre of friction must lie in the footprint (" + shape->Describe() + "), got [" +
                                   FormatNumber(cof->x()) + ", " + FormatNumber(cof->y()) + "]");
      ok = false;
    }
    ok = ok && cof.has_value();
    if (cof) entry.cof_offset = *cof;
  }
  if (!ok || !shape) return std::nullopt;
  if (entry.pressure == PressureModel::kPoint) {
    entry.c = kPointPressureCFraction * shape->BoundingRadius();
  } else if (entry.pressure) {
    entry.c = mechanics::LimitSurfaceC(*shape, *entry.pressure);
  }
  return entry;
}

struct OptionsEntry {
  std::optional<Field> step_field;
  mechanics::SimulationOptions options;
  bool ok = true;
};

OptionsEntry ParseOptions(Reader& reader, const std::optional<Field>& field) {
  OptionsEntry entry;
  if (!field) return entry;
  if (!reader.ExpectMap(*field)) {
    entry.ok = false;
    return entry;
  }
  const MapFields fields(reader, *field, {"step", "contact_tolerance"});
  entry.step_field = fields.Optional("step");
  if (entry.step_field) {
    const std::optional<double> step = reader.ReadNumberIn(*entry.step_field, kStepRange);
    entry.ok = entry.ok && step.has_value();
    if (step) entry.options.step = *step;
  }
  if (const std::optional<Field> tolerance_field = fields.Optional("contact_tolerance")) {
    const std::optional<double> tolerance = reader.ReadNumberIn(*tolerance_field, kContactToleranceRange);
    entry.ok = entry.ok && tolerance.has_value();
    if (tolerance) entry.options.contact_tolerance = *tolerance;
  }
  return entry;
}

/// Reports a start pose where the object's footprint penetrates a pusher part by more than the
/// contact tolerance less kStartCheckMargin (the simulator's own check, mechanics::StartPenetration,
/// made conservative by the margin: every start it passes, the simulator takes).
void CheckStartClear(Reader& reader, const Simulation& simulation, const Field& pose_field) {
  const Pose2PO X_PO = simulation.X_PO();
  const std::optional<mechanics::PartPenetration> penetration = mechanics::StartPenetration(
      mechanics::RoundedPolygon::Footprint(simulation.shape), {0, X_PO.x, X_PO.y, X_PO.theta}, simulation.pusher,
      simulation.options.contact_tolerance - kStartCheckMargin);
  if (!penetration) return;
  reader.Error(pose_field, "at the start the object penetrates the pusher's " +
                               PartName(simulation.pusher.parts[penetration->part]) + " by " +
                               FormatNumber(penetration->depth) + " m (object at (" + FormatNumber(X_PO.x) + ", " +
                               FormatNumber(X_PO.y) + ", " + FormatNumber(X_PO.theta) +
                               ") in the pusher frame); move it or the motion's start");
}

}  // namespace

Simulation ParseSimulation(const std::string& text, const std::string& file_name) {
  const YAML::Node root = yaml::ParseDocument(text, file_name, "simulation file");

  Reader reader(file_name);
  const Field top{"", YAML::Node(), root};
  if (!root.IsMap()) {
    reader.Error(top, "expected a map of simulation fields (object, pusher, motion, physics, options), got " +
                          Describe(root));
    throw InputError(reader.TakeDiagnostics());
  }
  const MapFields fields(reader, top, {"object", "pusher", "motion", "physics", "options"});
  const std::optional<Field> object_field = fields.Required("object");
  const std::optional<ObjectEntry> object = object_field ? ParseObject(reader, *object_field) : std::nullopt;
  const std::optional<ObjectShape> shape = object ? object->shape : std::nullopt;

  std::vector<Diagnostic> hand_diagnostics;
  const std::optional<Field> pusher_field = fields.Required("pusher");
  const std::optional<PusherEntry> pusher =
      pusher_field ? ParsePusher(reader, *pusher_field, std::filesystem::path(file_name).parent_path(), shape,
                                 hand_diagnostics)
                   : std::nullopt;
  const std::optional<Field> motion_field = fields.Required("motion");
  const std::optional<MotionEntry> motion = motion_field ? ParseMotion(reader, *motion_field) : std::nullopt;
  const std::optional<Field> physics_field = fields.Required("physics");
  const std::optional<PhysicsEntry> physics =
      physics_field ? ParsePhysics(reader, *physics_field, shape) : std::nullopt;
  const OptionsEntry options = ParseOptions(reader, fields.Optional("options"));

  if (motion && options.ok && !(motion->distance / options.options.step <= kMaxSimulationSteps)) {
    const Field& at = options.step_field ? *options.step_field : motion->distance_field;
    reader.Error(at, "distance / step = " + FormatNumber(motion->distance / options.options.step) +
                         " steps, more than the limit of " + FormatNumber(kMaxSimulationSteps) +
                         " (raise step or shorten the motion)");
  }

  std::optional<Simulation> simulation;
  if (shape && object->pose && pusher && motion && physics && options.ok) {
    simulation = Simulation{.file = file_name, .shape = *shape, .X_WO = *object->pose};
    simulation->pusher_kind = pusher->kind;
    simulation->pusher_radius = pusher->radius;
    simulation->hand_file = pusher->hand_file;
    simulation->hand = pusher->hand;
    simulation->aperture = pusher->aperture;
    simulation->pusher = pusher->profile;
    simulation->start = motion->start;
    simulation->direction = motion->direction;
    simulation->distance = motion->distance;
    simulation->mu = physics->mu;
    simulation->pressure = physics->pressure;
    simulation->c = physics->c;
    simulation->cof_offset = physics->cof_offset;
    simulation->options = options.options;
    simulation->options.max_travel = motion->distance;
    CheckStartClear(reader, *simulation, object->pose_field);
  }

  std::vector<Diagnostic> diagnostics = reader.TakeDiagnostics();
  diagnostics.insert(diagnostics.end(), hand_diagnostics.begin(), hand_diagnostics.end());
  if (!diagnostics.empty()) throw InputError(std::move(diagnostics));
  // Every parser above reports before giving up on a value, so nothing can be missing here.
  if (!simulation) throw std::logic_error("ParseSimulation: '" + file_name + "' lost a value without a diagnostic");
  // The checks above are meant to cover the simulator's; if they ever miss one, that is a bug here.
  try {
    mechanics::RoundedPolygon::Footprint(simulation->shape).Validate();
    simulation->Parameters().Validate();
    simulation->options.Validate();
  } catch (const ContractViolation& e) {
    throw std::logic_error("ParseSimulation: '" + file_name + "' passed every check but the simulator says: " +
                           e.message());
  }
  return *simulation;
}

Simulation LoadSimulation(const std::string& path) {
  return ParseSimulation(ReadInputFile(path, "simulation file", kMaxSimulationFileBytes), path);
}

}  // namespace pushgrasp::planner

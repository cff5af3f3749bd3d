#include "robot/urdf_loader.hpp"

#include <console_bridge/console.h>
#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "geometry/errors/contract.hpp"
#include "robot/mesh_loader.hpp"
#include "robot/primitive_meshes.hpp"

namespace pushgrasp::robot {

namespace fs = std::filesystem;

namespace {

/// Lines of the elements the later stages may complain about, from the tinyxml2 pass.
struct SourceLines {
  std::map<std::string, int> links, joints;
  /// Per link, the <geometry> line of each <collision> and of each <visual>, in document order
  /// (urdfdom keeps that order).
  std::map<std::string, std::vector<int>> collisions, visuals;
};

/// Collects problems: errors as diagnostics, warnings as located text.
class Problems {
 public:
  explicit Problems(std::string file) : file_(std::move(file)) {}
  void Error(int line, const std::string& message) { errors_.push_back({file_, line, 0, message}); }
  void Warning(int line, const std::string& message) {
    std::string located = file_;
    if (line > 0) located.append(":").append(std::to_string(line));
    warnings_.push_back(located.append(": warning: ").append(message));
  }
  void ThrowIfAny() const {
    if (!errors_.empty()) throw InputError(errors_);
  }
  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  std::string file_;
  std::vector<Diagnostic> errors_;
  std::vector<std::string> warnings_;
};

/// tinyxml2's error as words ("mismatched element (XMLElement name=link)"), without the error
/// number and line it also prints.
std::string XmlErrorText(const tinyxml2::XMLDocument& doc) {
  std::string name = doc.ErrorName();
  if (name.rfind("XML_ERROR_", 0) == 0) name = name.substr(10);
  std::transform(name.begin(), name.end(), name.begin(), [](char c) { return c == '_' ? ' ' : std::tolower(c); });
  const std::string full = doc.ErrorStr() ? doc.ErrorStr() : "";
  const std::size_t line = full.find("Line number=");
  const std::size_t detail = line == std::string::npos ? std::string::npos : full.find(": ", line);
  if (detail != std::string::npos && detail + 2 < full.size()) name += " (" + full.substr(detail + 2) + ")";
  return name;
}

const char* Attribute(const tinyxml2::XMLElement& e, const char* name) {
  const char* value = e.Attribute(name);
  return value ? value : "";
}

/// The XML pass: well-formedness, joint types, and the lines of links, joints and geometry.
SourceLines ScanXml(const tinyxml2::XMLDocument& doc, Problems* problems) {
  SourceLines lines;
  const tinyxml2::XMLElement* robot = doc.RootElement();
  if (robot == nullptr || std::string(robot->Name()) != "robot") {
    problems->Error(robot ? robot->GetLineNum() : 0, "the root element must be <robot>");
    return lines;
  }
  static const std::set<std::string> kSupported = {"revolute", "continuous", "prismatic", "fixed"};
  static const std::set<std::string> kUnsupported = {"floating", "planar"};
  for (const tinyxml2::XMLElement* e = robot->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string tag = e->Name(), name = Attribute(*e, "name");
    if (tag == "joint") {
      lines.joints[name] = e->GetLineNum();
      const std::string type = Attribute(*e, "type");
      if (kUnsupported.count(type)) {
        problems->Error(e->GetLineNum(), "joint '" + name + "': type '" + type +
                                             "' is not supported (revolute, continuous, prismatic or fixed)");
      } else if (!kSupported.count(type)) {
        problems->Error(e->GetLineNum(), "joint '" + name + "': unknown joint type '" + type + "'");
      }
    } else if (tag == "link") {
      lines.links[name] = e->GetLineNum();
      for (const char* kind : {"collision", "visual"}) {
        auto& list = std::string(kind) == "collision" ? lines.collisions[name] : lines.visuals[name];
        for (const tinyxml2::XMLElement* c = e->FirstChildElement(kind); c; c = c->NextSiblingElement(kind)) {
          const tinyxml2::XMLElement* geometry = c->FirstChildElement("geometry");
          list.push_back(geometry ? geometry->GetLineNum() : c->GetLineNum());
        }
      }
    }
  }
  return lines;
}

/// Captures urdfdom's console_bridge messages while alive.
class CapturedConsole : public console_bridge::OutputHandler {
 public:
  CapturedConsole() { console_bridge::useOutputHandler(this); }
  ~CapturedConsole() override { console_bridge::restorePreviousOutputHandler(); }
  CapturedConsole(const CapturedConsole&) = delete;
  CapturedConsole& operator=(const CapturedConsole&) = delete;
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) messages.push_back(text);
  }
  std::vector<std::string> messages;
};

/// The line of the first link or joint a urdfdom message names ("... [name] ..."), else 0.
int LineOfMessage(const std::string& message, const SourceLines& lines) {
  static const std::regex kBracketed(R"(\[([^\]]+)\])");
  for (std::sregex_iterator it(message.begin(), message.end(), kBracketed), end; it != end; ++it) {
    const std::string name = (*it)[1].str();
    if (const auto j = lines.joints.find(name); j != lines.joints.end()) return j->second;
    if (const auto l = lines.links.find(name); l != lines.links.end()) return l->second;
  }
  return 0;
}

Eigen::Isometry3d ToIsometry(const urdf::Pose& pose) {
  Eigen::Isometry3d x = Eigen::Isometry3d::Identity();
  x.translation() = Vec3(pose.position.x, pose.position.y, pose.position.z);
  x.linear() = Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  return x;
}

/// The collision geometry as a mesh in the geometry's own frame.
TriangleMesh GeometryMesh(const urdf::Geometry& geometry, const fs::path& folder, const PackagePaths& packages) {
  switch (geometry.type) {
    case urdf::Geometry::BOX: {
      const auto& box = static_cast<const urdf::Box&>(geometry);
      return BoxPrimitiveMesh(Vec3(box.dim.x, box.dim.y, box.dim.z));
    }
    case urdf::Geometry::CYLINDER: {
      const auto& cylinder = static_cast<const urdf::Cylinder&>(geometry);
      return CylinderPrimitiveMesh(cylinder.radius, cylinder.length);
    }
    case urdf::Geometry::SPHERE:
      return SpherePrimitiveMesh(static_cast<const urdf::Sphere&>(geometry).radius);
    case urdf::Geometry::MESH: {
      const auto& mesh = static_cast<const urdf::Mesh&>(geometry);
      const fs::path path = ResolveMeshUri(mesh.filename, folder, packages);
      return LoadMeshFile(path, Vec3(mesh.scale.x, mesh.scale.y, mesh.scale.z));
    }
  }
  throw std::invalid_argument("unknown geometry type");
}

JointType ToJointType(int type) {
  switch (type) {
    case urdf::Joint::REVOLUTE:
      return JointType::kRevolute;
    case urdf::Joint::CONTINUOUS:
      return JointType::kContinuous;
    case urdf::Joint::PRISMATIC:
      return JointType::kPrismatic;
    default:
      return JointType::kFixed;  // the XML pass refused floating and planar joints
  }
}

}  // namespace

LoadedRobot LoadUrdf(const fs::path& urdf, const PackagePaths& packages) {
  const std::string file = urdf.string();
  Problems problems(file);
  std::ifstream in(urdf);
  if (!in) throw InputError({{file, 0, 0, "cannot read the URDF file"}});
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();

  tinyxml2::XMLDocument doc;
  if (doc.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS) {
    problems.Error(doc.ErrorLineNum(), "malformed XML: " + XmlErrorText(doc));
    problems.ThrowIfAny();
  }
  const SourceLines lines = ScanXml(doc, &problems);
  problems.ThrowIfAny();

  urdf::ModelInterfaceSharedPtr parsed;
  {
    CapturedConsole console;
    parsed = urdf::parseURDF(text);
    if (!parsed) {
      for (const std::string& message : console.messages) problems.Error(LineOfMessage(message, lines), message);
      if (console.messages.empty()) problems.Error(0, "urdfdom could not build a model from the file");
      problems.ThrowIfAny();
    }
  }

  LoadedRobot loaded;
  RobotModel& model = loaded.model;
  model.name = parsed->getName();
  model.root_link = parsed->getRoot()->name;
  const fs::path folder = urdf.parent_path();
  // Links in document order.
  std::vector<std::pair<int, std::string>> link_order;
  for (const auto& [name, line] : lines.links) link_order.emplace_back(line, name);
  std::sort(link_order.begin(), link_order.end());
  for (const auto& [link_line, name] : link_order) {
    const urdf::LinkConstSharedPtr link = parsed->getLink(name);
    if (!link) continue;
    Link out{name, {}};
    const std::vector<int>& collision_lines = lines.collisions.at(name);
    for (std::size_t k = 0; k < link->collision_array.size(); ++k) {
      const int line = k < collision_lines.size() ? collision_lines[k] : link_line;
      const urdf::Collision& collision = *link->collision_array[k];
      if (!collision.geometry) {
        problems.Error(line, "link '" + name + "': collision without geometry");
        continue;
      }
      try {
        out.collision.Append(GeometryMesh(*collision.geometry, folder, packages).Transformed(ToIsometry(collision.origin)));
      } catch (const ContractViolation& e) {
        // A primitive's size contract: the file's problem, without our source location.
        problems.Error(line, "link '" + name + "' collision: " + e.message());
      } catch (const std::exception& e) {
        problems.Error(line, "link '" + name + "' collision: " + e.what());
      }
    }
    const std::vector<int>& visual_lines = lines.visuals.at(name);
    for (std::size_t k = 0; k < link->visual_array.size(); ++k) {
      const urdf::Visual& visual = *link->visual_array[k];
      if (!visual.geometry || visual.geometry->type != urdf::Geometry::MESH) continue;
      const std::string& uri = static_cast<const urdf::Mesh&>(*visual.geometry).filename;
      const int line = k < visual_lines.size() ? visual_lines[k] : link_line;
      try {
        std::error_code ec;
        if (!fs::is_regular_file(ResolveMeshUri(uri, folder, packages), ec)) {
          problems.Warning(line, "link '" + name + "': visual mesh '" + uri + "' does not exist (visuals are not used)");
        }
      } catch (const std::exception& e) {
        problems.Warning(line, "link '" + name + "': visual mesh: " + e.what());
      }
    }
    model.links.push_back(std::move(out));
  }
  // Joints in document order.
  std::vector<std::pair<int, std::string>> joint_order;
  for (const auto& [name, line] : lines.joints) joint_order.emplace_back(line, name);
  std::sort(joint_order.begin(), joint_order.end());
  for (const auto& [line, name] : joint_order) {
    const urdf::JointConstSharedPtr joint = parsed->getJoint(name);
    if (!joint) continue;
    Joint out;
    out.name = name;
    out.type = ToJointType(joint->type);
    out.parent = joint->parent_link_name;
    out.child = joint->child_link_name;
    out.origin = ToIsometry(joint->parent_to_joint_origin_transform);
    if (out.IsMoving()) {
      const Vec3 axis(joint->axis.x, joint->axis.y, joint->axis.z);
      if (!(axis.allFinite() && axis.norm() > 1e-9)) {
        problems.Error(line, "joint '" + name + "': the axis must be a non-zero vector");
      } else {
        out.axis = axis.normalized();
      }
    }
    if (out.type == JointType::kContinuous) {
      out.lower = -INFINITY;
      out.upper = INFINITY;
    } else if (out.IsMoving() && joint->limits) {
      out.lower = joint->limits->lower;
      out.upper = joint->limits->upper;
      if (!(out.lower <= out.upper)) problems.Error(line, "joint '" + name + "': lower limit above the upper limit");
    }
    if (joint->limits) out.max_velocity = joint->limits->velocity;
    if (joint->mimic) {
      out.mimic = Mimic{joint->mimic->joint_name, joint->mimic->multiplier, joint->mimic->offset};
      const urdf::JointConstSharedPtr followed = parsed->getJoint(out.mimic->joint);
      if (!followed) {
        problems.Error(line, "joint '" + name + "' mimics '" + out.mimic->joint + "', which does not exist");
      } else if (followed->mimic) {
        problems.Error(line, "joint '" + name + "' mimics '" + out.mimic->joint + "', which is itself a mimic joint");
      } else if (followed->type == urdf::Joint::FIXED || !out.IsMoving()) {
        problems.Error(line, "joint '" + name + "': a mimic joint and the joint it follows must both move");
      }
    }
    model.joints.push_back(std::move(out));
  }
  problems.ThrowIfAny();
  loaded.warnings = problems.warnings();
  return loaded;
}

}  // namespace pushgrasp::robot

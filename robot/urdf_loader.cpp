#include "robot/urdf_loader.hpp"

#include <console_bridge/console.h>
#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <regex>

#include "geometry/errors/contract.hpp"
#include "geometry/errors/input_file.hpp"
#include "robot/internal/urdf_xml_check.hpp"
#include "robot/internal/xml_text.hpp"
#include "robot/mesh_loader.hpp"
#include "robot/primitive_meshes.hpp"

namespace pushgrasp::robot {

namespace fs = std::filesystem;

namespace {

using internal::UrdfSourceLines;
using internal::XmlErrorText;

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
  std::vector<Diagnostic>* errors() { return &errors_; }
  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  std::string file_;
  std::vector<Diagnostic> errors_;
  std::vector<std::string> warnings_;
};

/// The line of the first '&' outside comments and CDATA that starts no XML entity (&amp;, &lt;,
/// &gt;, &quot;, &apos;, &#N;, &#xN;), and the reference as written; 0 if there is none.
/// tinyxml2 keeps such an '&' and urdfdom's parser drops it, so the two would read different names.
std::pair<int, std::string> UnknownEntity(const std::string& text) {
  static const std::regex kEntity(R"(^&(amp|lt|gt|quot|apos|#[0-9]+|#x[0-9a-fA-F]+);)");
  int line = 1;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
    } else if (text.compare(i, 4, "<!--") == 0 || text.compare(i, 9, "<![CDATA[") == 0) {
      const bool comment = text[i + 2] == '-';
      const std::size_t end = text.find(comment ? "-->" : "]]>", i);
      const std::size_t stop = end == std::string::npos ? text.size() : end;
      line += static_cast<int>(std::count(text.begin() + static_cast<std::ptrdiff_t>(i),
                                          text.begin() + static_cast<std::ptrdiff_t>(stop), '\n'));
      i = stop;
    } else if (text[i] == '&') {
      const std::string rest = text.substr(i, 12);
      if (!std::regex_search(rest, kEntity)) {
        const std::size_t end = rest.find_first_of(" \t\r\n\"'<>;");
        return {line, rest.substr(0, end == std::string::npos ? rest.size() : end + (rest[end] == ';' ? 1 : 0))};
      }
    }
  }
  return {0, ""};
}

/// Captures urdfdom's console_bridge messages at warning level and above while alive.
class CapturedConsole : public console_bridge::OutputHandler {
 public:
  CapturedConsole() : previous_level_(console_bridge::getLogLevel()) {
    console_bridge::useOutputHandler(this);
    console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_WARN);
  }
  ~CapturedConsole() override {
    console_bridge::setLogLevel(previous_level_);
    console_bridge::restorePreviousOutputHandler();
  }
  CapturedConsole(const CapturedConsole&) = delete;
  CapturedConsole& operator=(const CapturedConsole&) = delete;
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN && level != console_bridge::CONSOLE_BRIDGE_LOG_NONE) {
      messages.push_back(text);
    }
  }
  std::vector<std::string> messages;

 private:
  console_bridge::LogLevel previous_level_;
};

/// The line of the first joint or link a urdfdom message names ("... [name] ...", "... 'name'
/// ..."), else 0. (A scan, not std::regex: messages quote attribute values of any length.)
int LineOfMessage(const std::string& message, const UrdfSourceLines& lines) {
  for (std::size_t open = message.find_first_of("['"); open != std::string::npos;
       open = message.find_first_of("['", open + 1)) {
    const std::size_t close = message.find(message[open] == '[' ? ']' : '\'', open + 1);
    if (close == std::string::npos) break;
    const std::string name = message.substr(open + 1, close - open - 1);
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

/// The mesh files of one URDF, each read once, all together within kMaxUrdfMeshBytes.
class MeshFiles {
 public:
  /// The bytes of `path`; throws InputError as ReadInputFile does, or if the budget is spent.
  const std::string& Read(const fs::path& path) {
    const std::string key = path.lexically_normal().string();
    if (const auto it = bytes_.find(key); it != bytes_.end()) return it->second;
    std::string bytes = ReadInputFile(path.string(), "mesh file '" + path.string() + "'", kMaxMeshFileBytes);
    total_ += bytes.size();
    if (total_ > kMaxUrdfMeshBytes) {
      throw InputError({{path.string(), 0, 0,
                         "the mesh files of this URDF are larger than " + std::to_string(kMaxUrdfMeshBytes >> 20) +
                             " MiB together"}});
    }
    return bytes_.emplace(key, std::move(bytes)).first->second;
  }

 private:
  std::map<std::string, std::string> bytes_;
  std::size_t total_ = 0;
};

/// The collision geometry as a mesh in the geometry's own frame.
TriangleMesh GeometryMesh(const urdf::Geometry& geometry, const fs::path& folder, const PackagePaths& packages,
                          MeshFiles* files) {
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
      return ParseMesh(files->Read(path), path.string(), Vec3(mesh.scale.x, mesh.scale.y, mesh.scale.z));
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

/// Names in document order (by line).
std::vector<std::string> InDocumentOrder(const std::map<std::string, int>& lines) {
  std::vector<std::pair<int, std::string>> order;
  for (const auto& [name, line] : lines) order.emplace_back(line, name);
  std::sort(order.begin(), order.end());
  std::vector<std::string> names;
  for (auto& entry : order) names.push_back(std::move(entry.second));
  return names;
}

}  // namespace

LoadedRobot ParseUrdf(const std::string& text, const std::string& file_name, const fs::path& folder,
                      const PackagePaths& packages) {
  Problems problems(file_name);
  // urdfdom's parser stops at a NUL byte, tinyxml2 may not: the two must read the same text.
  if (const std::size_t nul = text.find('\0'); nul != std::string::npos) {
    problems.Error(1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(nul), '\n')),
                   "the file holds a NUL byte (a URDF is text)");
    problems.ThrowIfAny();
  }
  if (const auto [line, reference] = UnknownEntity(text); line > 0) {
    problems.Error(line, "malformed XML: '" + reference + "' is not an XML entity (write '&amp;' for '&')");
    problems.ThrowIfAny();
  }
  tinyxml2::XMLDocument doc;
  if (doc.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS) {
    problems.Error(doc.ErrorLineNum(), "malformed XML: " + XmlErrorText(doc));
    problems.ThrowIfAny();
  }
  const UrdfSourceLines lines = internal::CheckUrdfXml(doc, file_name, problems.errors());
  problems.ThrowIfAny();

  // urdfdom builds the model; anything it says is an error, whether or not it succeeds, since it
  // drops what it cannot parse and goes on.
  urdf::ModelInterfaceSharedPtr parsed;
  {
    CapturedConsole console;
    try {
      parsed = urdf::parseURDF(text);
    } catch (const std::exception& e) {
      problems.Error(0, std::string("urdfdom: ") + e.what());
    }
    for (const std::string& message : console.messages) problems.Error(LineOfMessage(message, lines), message);
    if ((!parsed || !parsed->getRoot()) && problems.errors()->empty()) {
      problems.Error(0, "urdfdom could not build a model from the file");
    }
    problems.ThrowIfAny();
  }

  LoadedRobot loaded;
  RobotModel& model = loaded.model;
  model.name = parsed->getName();
  model.root_link = parsed->getRoot()->name;
  MeshFiles files;
  for (const std::string& name : InDocumentOrder(lines.links)) {
    const int link_line = lines.links.at(name);
    const urdf::LinkConstSharedPtr link = parsed->getLink(name);
    if (!link) {
      problems.Error(link_line, "link '" + name + "': urdfdom did not keep this link");
      continue;
    }
    Link out{name, {}};
    const std::vector<int>& collision_lines = lines.collisions.at(name);
    if (link->collision_array.size() != collision_lines.size()) {
      problems.Error(link_line, "link '" + name + "': urdfdom kept " + std::to_string(link->collision_array.size()) +
                                    " of its " + std::to_string(collision_lines.size()) + " <collision> elements");
    }
    const std::size_t errors_before = problems.errors()->size();
    for (std::size_t k = 0; k < link->collision_array.size(); ++k) {
      const int line = k < collision_lines.size() ? collision_lines[k] : link_line;
      const urdf::Collision& collision = *link->collision_array[k];
      if (!collision.geometry) {
        problems.Error(line, "link '" + name + "': collision without geometry");
        continue;
      }
      try {
        out.collision.Append(
            GeometryMesh(*collision.geometry, folder, packages, &files).Transformed(ToIsometry(collision.origin)));
      } catch (const InputError& e) {
        problems.Error(line, "link '" + name + "' collision: " + e.diagnostics().front().message);
      } catch (const ContractViolation& e) {
        // A primitive's size contract: the file's problem, without our source location.
        problems.Error(line, "link '" + name + "' collision: " + e.message());
      } catch (const std::exception& e) {
        problems.Error(line, "link '" + name + "' collision: " + e.what());
      }
    }
    // The rule, checked on the result so that no quirk above can drop geometry silently.
    if (!collision_lines.empty() && out.collision.triangles.empty() && problems.errors()->size() == errors_before) {
      problems.Error(collision_lines.front(),
                     "link '" + name + "' has <collision> elements but no collision geometry was loaded");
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
  for (const std::string& name : InDocumentOrder(lines.joints)) {
    const int line = lines.joints.at(name);
    const urdf::JointConstSharedPtr joint = parsed->getJoint(name);
    if (!joint) {
      problems.Error(line, "joint '" + name + "': urdfdom did not keep this joint");
      continue;
    }
    Joint out;
    out.name = name;
    out.type = ToJointType(joint->type);
    out.parent = joint->parent_link_name;
    out.child = joint->child_link_name;
    out.origin = ToIsometry(joint->parent_to_joint_origin_transform);
    if (out.IsMoving()) {
      const Vec3 axis(joint->axis.x, joint->axis.y, joint->axis.z);
      if (!(axis.allFinite() && axis.norm() > 0 && std::isfinite(axis.norm()))) {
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

LoadedRobot LoadUrdf(const fs::path& urdf, const PackagePaths& packages) {
  return ParseUrdf(ReadInputFile(urdf.string(), "URDF file", kMaxUrdfFileBytes), urdf.string(), urdf.parent_path(),
                   packages);
}

}  // namespace pushgrasp::robot

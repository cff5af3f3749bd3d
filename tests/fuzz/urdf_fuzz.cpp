// URDFs (robot/urdf_loader.hpp): refused with located errors, or accepted with nothing dropped:
// every link whose text has a <collision> element has collision geometry, every vertex and joint
// number is finite, every limit ordered. Meshes resolve against the shipped WAM's folder, so
// mutations of wam7.urdf load real meshes.

#include <tinyxml2.h>

#include <set>
#include <string>

#include "robot/urdf_loader.hpp"
#include "tests/fuzz/fuzz_support.hpp"

namespace {

using namespace pushgrasp;

/// The links with a <collision> child, read independently of the loader.
std::set<std::string> LinksWithCollisionElements(const std::string& text) {
  std::set<std::string> links;
  tinyxml2::XMLDocument doc;
  if (doc.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS || doc.RootElement() == nullptr) return links;
  for (const tinyxml2::XMLElement* link = doc.RootElement()->FirstChildElement("link"); link;
       link = link->NextSiblingElement("link")) {
    const char* name = link->Attribute("name");
    if (name != nullptr && link->FirstChildElement("collision") != nullptr) links.insert(name);
  }
  return links;
}

void CheckRobot(const robot::RobotModel& model, const std::set<std::string>& with_collision) {
  for (const std::string& name : with_collision) {
    const robot::Link* link = model.FindLink(name);
    fuzz::Check(link != nullptr, "link '" + name + "' is missing");
    fuzz::Check(!link->collision.triangles.empty(), "link '" + name + "' lost its collision geometry");
  }
  for (const robot::Link& link : model.links) {
    for (const geometry::Vec3& v : link.collision.vertices) {
      fuzz::Check(v.allFinite() && v.cwiseAbs().maxCoeff() < 1e6, "link '" + link.name + "': a vertex is not finite");
    }
  }
  for (const robot::Joint& joint : model.joints) {
    fuzz::Check(joint.origin.matrix().allFinite(), "joint '" + joint.name + "': origin not finite");
    fuzz::Check(joint.axis.allFinite() && std::abs(joint.axis.norm() - 1) < 1e-9, "joint '" + joint.name + "': axis");
    fuzz::Check(joint.lower <= joint.upper, "joint '" + joint.name + "': limits not ordered");
    fuzz::Check(std::isfinite(joint.max_velocity) && joint.max_velocity >= 0, "joint '" + joint.name + "': velocity");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text = fuzz::Text(data, size);
  const std::filesystem::path folder = PUSHGRASP_SOURCE_DATA_DIR "/robots/wam";
  robot::PackagePaths packages;
  packages.folders["wam_description"] = folder;
  const auto loaded = fuzz::Loaded([&] { return robot::ParseUrdf(text, "fuzz.urdf", folder, packages); });
  if (loaded) CheckRobot(loaded->model, LinksWithCollisionElements(text));
  return 0;
}

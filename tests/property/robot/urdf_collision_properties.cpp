// The rule of issue 10, item 1, as a property: whenever a URDF loads, the links with collision
// geometry are exactly the links whose text has a <collision> element, found here by a scan of
// our own (tinyxml2, nothing shared with the loader). It holds for every shipped and test URDF,
// and for random mutations of them (a character replaced, deleted or doubled, an attribute or
// an element name altered): each mutant is refused with InputError or keeps the rule. Before the
// loader's strict pass, mutants like `ix=` for `ixy=` loaded without a finger's collision mesh.

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>
#include <tinyxml2.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "robot/urdf_loader.hpp"

namespace pushgrasp::robot {
namespace {

namespace fs = std::filesystem;

const fs::path kData = PUSHGRASP_SOURCE_DATA_DIR;
const fs::path kTestData = fs::path(PUSHGRASP_SOURCE_DATA_DIR).parent_path() / "tests" / "data";

/// The packages the shipped and test URDFs use: folders whose package.xml names them.
PackagePaths Packages() { return {{}, {kData / "robots", kTestData / "robots" / "packages"}}; }

struct UrdfFile {
  fs::path path;
  std::string text;
};

/// Every accepted URDF in the project: data/robots/ and tests/data/robots/ (the bad-input
/// corpus in tests/data/bad/ is refused by design).
const std::vector<UrdfFile>& AllUrdfs() {
  static const std::vector<UrdfFile> files = [] {
    std::vector<UrdfFile> found;
    for (const fs::path& root : {kData / "robots", kTestData / "robots"}) {
      for (const fs::directory_entry& entry : fs::recursive_directory_iterator(root)) {
        if (entry.path().extension() != ".urdf") continue;
        std::ifstream in(entry.path());
        std::stringstream text;
        text << in.rdbuf();
        found.push_back({entry.path(), text.str()});
      }
    }
    std::sort(found.begin(), found.end(), [](const UrdfFile& a, const UrdfFile& b) { return a.path < b.path; });
    return found;
  }();
  return files;
}

/// The links whose text has a <collision> child, by our own scan.
std::set<std::string> LinksWithCollisionElements(const std::string& text) {
  tinyxml2::XMLDocument doc;
  std::set<std::string> links;
  if (doc.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS || doc.RootElement() == nullptr) return links;
  for (const tinyxml2::XMLElement* link = doc.RootElement()->FirstChildElement("link"); link != nullptr;
       link = link->NextSiblingElement("link")) {
    if (link->FirstChildElement("collision") != nullptr && link->Attribute("name") != nullptr) {
      links.insert(link->Attribute("name"));
    }
  }
  return links;
}

std::set<std::string> LinksWithCollisionGeometry(const RobotModel& model) {
  std::set<std::string> links;
  for (const Link& link : model.links) {
    if (!link.collision.triangles.empty()) links.insert(link.name);
  }
  return links;
}

std::string Listed(const std::set<std::string>& names) {
  std::string text = "{";
  for (const std::string& name : names) {
    if (text.size() > 1) text += ", ";
    text += name;
  }
  return text + "}";
}

TEST(UrdfCollisionProperty, EveryProjectUrdfHasCollisionGeometryExactlyWhereItsTextHasCollisionElements) {
  ASSERT_GE(AllUrdfs().size(), 2u);
  for (const UrdfFile& file : AllUrdfs()) {
    const LoadedRobot robot = ParseUrdf(file.text, file.path.string(), file.path.parent_path(), Packages());
    const std::set<std::string> expected = LinksWithCollisionElements(file.text);
    EXPECT_FALSE(expected.empty()) << file.path;
    EXPECT_EQ(LinksWithCollisionGeometry(robot.model), expected) << file.path;
  }
}

/// One random edit of `text`, described in `how`.
std::string Mutated(const std::string& text, std::string* how) {
  static const std::string kCharacters = "<>/=\"' ax0.-e\n";
  const auto position = [&](std::size_t size) { return *rc::gen::inRange<std::size_t>(0, size); };
  std::string out = text;
  switch (*rc::gen::inRange(0, 5)) {
    case 0: {  // a character replaced
      const std::size_t at = position(out.size());
      const char c = kCharacters[position(kCharacters.size())];
      *how = "character " + std::to_string(at) + " replaced by '" + std::string(1, c) + "'";
      out[at] = c;
      break;
    }
    case 1: {  // a character deleted
      const std::size_t at = position(out.size());
      *how = "character " + std::to_string(at) + " deleted";
      out.erase(at, 1);
      break;
    }
    case 2: {  // a character doubled
      const std::size_t at = position(out.size());
      *how = "character " + std::to_string(at) + " doubled";
      out.insert(at, 1, out[at]);
      break;
    }
    case 3: {  // an attribute name altered by one letter: a typo
      std::vector<std::size_t> equals;
      for (std::size_t i = 0; i < out.size(); ++i) {
        if (out[i] == '=' && i > 0 && std::isalpha(static_cast<unsigned char>(out[i - 1]))) equals.push_back(i);
      }
      const std::size_t at = equals[position(equals.size())] - 1;
      const char c = static_cast<char>(*rc::gen::inRange<int>('a', 'z' + 1));
      *how = "attribute name letter at " + std::to_string(at) + " replaced by '" + std::string(1, c) + "'";
      out[at] = c;
      break;
    }
    default: {  // an element name altered by one letter
      std::vector<std::size_t> tags;
      for (std::size_t i = 0; i + 1 < out.size(); ++i) {
        if (out[i] == '<' && std::isalpha(static_cast<unsigned char>(out[i + 1]))) tags.push_back(i + 1);
      }
      const std::size_t at = tags[position(tags.size())];
      const char c = static_cast<char>(*rc::gen::inRange<int>('A', 'Z' + 1));
      *how = "element name letter at " + std::to_string(at) + " replaced by '" + std::string(1, c) + "'";
      out[at] = c;
      break;
    }
  }
  return out;
}

RC_GTEST_PROP(UrdfCollisionProperty, AMutatedUrdfIsRefusedOrKeepsEveryCollisionElement, ()) {
  const UrdfFile& file = AllUrdfs()[*rc::gen::inRange<std::size_t>(0, AllUrdfs().size())];
  std::string how;
  const std::string text = Mutated(file.text, &how);
  RC_LOG() << file.path.filename().string() << ": " << how << "\n";
  try {
    const LoadedRobot robot = ParseUrdf(text, file.path.string(), file.path.parent_path(), Packages());
    RC_TAG("accepted");
    const std::set<std::string> expected = LinksWithCollisionElements(text), loaded = LinksWithCollisionGeometry(robot.model);
    if (loaded != expected) RC_LOG() << "loaded " << Listed(loaded) << ", expected " << Listed(expected) << "\n";
    RC_ASSERT(loaded == expected);
  } catch (const InputError&) {
    RC_TAG("refused");
  }
}

}  // namespace
}  // namespace pushgrasp::robot

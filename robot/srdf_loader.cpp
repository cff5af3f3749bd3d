#include "robot/srdf_loader.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <map>
#include <optional>
#include <string_view>
#include <utility>

#include "geometry/errors/input_file.hpp"
#include "robot/internal/urdf_xml_check.hpp"
#include "robot/internal/xml_text.hpp"

namespace pushgrasp::robot {

namespace {

using internal::NearestName;
using internal::XmlExcerpt;
using tinyxml2::XMLElement;

/// The MoveIt elements under <robot> that are accepted and not read.
constexpr std::string_view kIgnored[] = {"group",         "group_state",   "end_effector",
                                         "virtual_joint", "passive_joint", "link_sphere_approximation"};
constexpr std::string_view kDisable = "disable_collisions";
/// MoveIt collision elements that are not read: ignoring them would check pairs the file says
/// not to, or skip pairs it says to check.
constexpr std::string_view kUnsupported[] = {"enable_collisions", "disable_default_collisions"};

/// Collects the diagnostics of one file, the first kMaxErrors kept.
class Problems {
 public:
  explicit Problems(std::string file) : file_(std::move(file)) {}
  void Error(int line, const std::string& message) {
    if (++count_ <= kMaxErrors) errors_.push_back({file_, line, 0, message});
  }
  void ThrowIfAny() {
    if (count_ == 0) return;
    if (count_ > kMaxErrors) {
      errors_.push_back({file_, 0, 0, std::to_string(count_ - kMaxErrors) + " more problems not listed"});
    }
    throw InputError(errors_);
  }
  static constexpr std::size_t kMaxErrors = 100;

 private:
  std::string file_;
  std::vector<Diagnostic> errors_;
  std::size_t count_ = 0;
};

// Appended piece by piece: `"literal" + std::string&&` trips GCC 12's bogus -Wrestrict (bug 105329).
std::string Tag(std::string_view name) {
  std::string tag = "<";
  tag += XmlExcerpt(name);
  tag += '>';
  return tag;
}

std::string DidYouMean(const std::string& near, bool tag = false) {
  if (near.empty()) return "";
  std::string text = " (did you mean ";
  if (tag) {
    text += Tag(near);
  } else {
    text += '\'';
    text += near;
    text += '\'';
  }
  text += "?)";
  return text;
}

/// Reports attributes of `e` other than `allowed` (with the nearest allowed one) and returns
/// whether it had none. `namespaces`: xmlns declarations are allowed too.
bool OnlyAttributes(Problems& problems, const XMLElement& e, const std::string& where,
                    const std::vector<std::string_view>& allowed, bool namespaces = false) {
  bool clean = true;
  for (const tinyxml2::XMLAttribute* a = e.FirstAttribute(); a != nullptr; a = a->Next()) {
    const std::string_view name = a->Name();
    if (std::find(allowed.begin(), allowed.end(), name) != allowed.end()) continue;
    if (namespaces && name.rfind("xmlns", 0) == 0) continue;
    std::vector<std::string_view> absent;
    for (const std::string_view candidate : allowed) {
      if (e.Attribute(std::string(candidate).c_str()) == nullptr) absent.push_back(candidate);
    }
    problems.Error(e.GetLineNum(), where + ": unknown attribute '" + XmlExcerpt(name) + "'" +
                                       DidYouMean(NearestName(name, allowed, absent)));
    clean = false;
  }
  return clean;
}

/// The value of the required attribute `name`, or nullptr after reporting it missing or empty
/// (unless a misspelt attribute was already reported: `clean` is false then, and only an empty
/// value is reported).
const char* RequiredAttribute(Problems& problems, const XMLElement& e, const std::string& where, const char* name,
                              bool clean) {
  const char* value = e.Attribute(name);
  if (value == nullptr) {
    if (clean) problems.Error(e.GetLineNum(), where + ": missing attribute '" + name + "'");
    return nullptr;
  }
  if (std::string_view(value).find_first_not_of(" \t\r\n") == std::string_view::npos) {
    problems.Error(e.GetLineNum(), where + ": " + name + " is empty");
    return nullptr;
  }
  return value;
}

/// Reads one <disable_collisions>; returns the pair if both links exist and differ.
std::optional<DisabledCollision> ReadDisabled(Problems& problems, const XMLElement& e, const RobotModel& model,
                                              const std::vector<std::string_view>& link_names) {
  const std::string where = Tag(kDisable);
  const bool clean = OnlyAttributes(problems, e, where, {"link1", "link2", "reason"});
  if (const XMLElement* child = e.FirstChildElement()) {
    problems.Error(child->GetLineNum(), where + ": unexpected element " + Tag(child->Name()) + " (it has no children)");
  }
  const char* links[2] = {RequiredAttribute(problems, e, where, "link1", clean),
                          RequiredAttribute(problems, e, where, "link2", clean)};
  bool known = links[0] != nullptr && links[1] != nullptr;
  for (int k = 0; k < 2; ++k) {
    if (links[k] == nullptr || model.FindLink(links[k]) != nullptr) continue;
    problems.Error(e.GetLineNum(), where + ": link" + std::to_string(k + 1) + ": link '" + XmlExcerpt(links[k]) +
                                       "' is not in the URDF's robot '" + XmlExcerpt(model.name) + "'" +
                                       DidYouMean(NearestName(links[k], link_names)));
    known = false;
  }
  if (!known) return std::nullopt;
  if (std::string_view(links[0]) == links[1]) {
    problems.Error(e.GetLineNum(), where + ": link1 and link2 are both '" + XmlExcerpt(links[0]) +
                                       "' (a pair of two links is disabled, not a link with itself)");
    return std::nullopt;
  }
  const char* reason = e.Attribute("reason");
  return DisabledCollision{links[0], links[1], reason ? reason : "", e.GetLineNum()};
}

}  // namespace

SrdfModel ParseSrdf(const std::string& text, const std::string& file_name, const RobotModel& model) {
  Problems problems(file_name);
  if (const std::size_t nul = text.find('\0'); nul != std::string::npos) {
    problems.Error(1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(nul), '\n')),
                   "the file holds a NUL byte (an SRDF is text)");
    problems.ThrowIfAny();
  }
  tinyxml2::XMLDocument doc;
  if (doc.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS) {
    problems.Error(doc.ErrorLineNum(), "malformed XML: " + internal::XmlErrorText(doc));
    problems.ThrowIfAny();
  }
  const XMLElement* robot = doc.FirstChildElement();
  if (robot == nullptr) {
    problems.Error(0, "no <robot> element");
    problems.ThrowIfAny();
  }
  for (const XMLElement* other = robot->NextSiblingElement(); other != nullptr; other = other->NextSiblingElement()) {
    problems.Error(other->GetLineNum(), "a second top-level element " + Tag(other->Name()) + " (an SRDF is one <robot>)");
  }
  if (std::string_view(robot->Name()) != "robot") {
    problems.Error(robot->GetLineNum(), "the top-level element is " + Tag(robot->Name()) + ", expected <robot>");
    problems.ThrowIfAny();
  }
  SrdfModel srdf;
  const bool clean = OnlyAttributes(problems, *robot, "<robot>", {"name"}, true);
  if (const char* name = RequiredAttribute(problems, *robot, "<robot>", "name", clean)) {
    srdf.name = name;
    if (srdf.name != model.name) {
      problems.Error(robot->GetLineNum(), "<robot>: name '" + XmlExcerpt(srdf.name) + "' is not the URDF's robot '" +
                                              XmlExcerpt(model.name) + "' (an SRDF describes one URDF)");
    }
  }
  std::vector<std::string_view> link_names;
  for (const Link& link : model.links) link_names.push_back(link.name);
  std::vector<std::string_view> elements(std::begin(kIgnored), std::end(kIgnored));
  elements.push_back(kDisable);
  std::map<std::pair<std::string, std::string>, int> seen;  // sorted pair -> line
  for (const XMLElement* e = robot->FirstChildElement(); e != nullptr; e = e->NextSiblingElement()) {
    const std::string_view name = e->Name();
    if (name == kDisable) {
      std::optional<DisabledCollision> pair = ReadDisabled(problems, *e, model, link_names);
      if (!pair) continue;
      // Keyed by the sorted pair, so that either order is the same pair (and a hostile file of
      // many pairs costs n log n).
      std::pair<std::string, std::string> key(std::min(pair->link1, pair->link2), std::max(pair->link1, pair->link2));
      if (const auto [first, added] = seen.emplace(std::move(key), pair->line); !added) {
        problems.Error(e->GetLineNum(), Tag(kDisable) + ": the pair '" + XmlExcerpt(pair->link1) + "', '" +
                                            XmlExcerpt(pair->link2) + "' is already disabled on line " +
                                            std::to_string(first->second));
        continue;
      }
      srdf.disabled_collisions.push_back(std::move(*pair));
    } else if (std::find(std::begin(kUnsupported), std::end(kUnsupported), name) != std::end(kUnsupported)) {
      problems.Error(e->GetLineNum(), "<robot>: " + Tag(name) + " is not supported (of the collision elements only " +
                                          Tag(kDisable) + " is read)");
    } else if (std::find(std::begin(kIgnored), std::end(kIgnored), name) == std::end(kIgnored)) {
      problems.Error(e->GetLineNum(), "<robot>: unknown element " + Tag(name) + DidYouMean(NearestName(name, elements), true));
    }
  }
  problems.ThrowIfAny();
  return srdf;
}

SrdfModel LoadSrdf(const std::filesystem::path& srdf, const RobotModel& model) {
  return ParseSrdf(ReadInputFile(srdf.string(), "SRDF file", kMaxSrdfFileBytes), srdf.string(), model);
}

}  // namespace pushgrasp::robot

#include "robot/internal/urdf_xml_check.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <optional>
#include <set>
#include <sstream>

#include "geometry/errors/edit_distance.hpp"
#include "geometry/physical_limits.hpp"

namespace pushgrasp::robot::internal {

namespace {

using tinyxml2::XMLElement;
using Names = std::vector<std::string_view>;

std::string FormatNumber(double value) {
  std::ostringstream text;
  text << value;
  return text.str();
}

/// `text` for a message: at most 60 characters ("..." marks the cut), since attribute values and
/// names in a hostile file can be megabytes long, and on one line (control characters escaped).
std::string Excerpt(std::string_view text) {
  constexpr std::size_t kMax = 60;
  return text.size() <= kMax ? Printable(text) : Printable(text.substr(0, kMax - 3)) + "...";
}

bool Contains(const Names& names, std::string_view name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

/// "'a'", "'a' and 'b'", "'a', 'b' and 'c'".
std::string QuotedList(const Names& names) {
  std::string text;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) text += i + 1 == names.size() ? " and " : ", ";
    text += '\'';
    text += names[i];
    text += '\'';
  }
  return text;
}

enum class Parsed { kNumber, kNotANumber, kNotFinite, kOutOfRange };

/// One number as C's strtod in the "C" locale reads it, whole token or nothing: an optional sign,
/// digits with an optional point and exponent (no hexadecimal).
Parsed ParseNumber(std::string_view token, double* value) {
  std::string_view digits = token;
  if (!digits.empty() && digits.front() == '+') {
    digits.remove_prefix(1);
    if (!digits.empty() && digits.front() == '-') return Parsed::kNotANumber;
  }
  if (digits.empty()) return Parsed::kNotANumber;
  const char* end = digits.data() + digits.size();
  const auto [stop, code] = std::from_chars(digits.data(), end, *value, std::chars_format::general);
  if (stop != end) return Parsed::kNotANumber;
  if (code == std::errc::result_out_of_range) return Parsed::kOutOfRange;
  if (code != std::errc()) return Parsed::kNotANumber;
  return std::isfinite(*value) ? Parsed::kNumber : Parsed::kNotFinite;
}

std::vector<std::string_view> Tokens(std::string_view text) {
  std::vector<std::string_view> tokens;
  const auto space = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
  std::size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && space(text[i])) ++i;
    const std::size_t start = i;
    while (i < text.size() && !space(text[i])) ++i;
    if (i > start) tokens.push_back(text.substr(start, i - start));
  }
  return tokens;
}

/// TinyXML (the parser urdfdom uses) refuses names that tinyxml2 takes, such as ':a', with an
/// unlocated "Error reading Attributes": names must start with a letter, '_' or a non-ASCII byte.
bool TinyXmlName(std::string_view name) {
  if (name.empty()) return false;
  const auto first = static_cast<unsigned char>(name.front());
  return std::isalpha(first) || first == '_' || first >= 0x80;
}

enum class Count { kOptional, kRequired, kMany };
struct ChildRule {
  std::string_view name;
  Count count;
};
using Children = std::map<std::string, std::vector<const XMLElement*>, std::less<>>;

const XMLElement* First(const Children& children, std::string_view name) {
  const auto it = children.find(name);
  return it == children.end() || it->second.empty() ? nullptr : it->second.front();
}

std::string Tag(std::string_view name) {
  std::string tag = "<";
  tag += Excerpt(name);
  tag += '>';
  return tag;
}

/// The checks, each reporting through one list of diagnostics.
class Checker {
 public:
  Checker(std::string file, std::vector<Diagnostic>* errors) : file_(std::move(file)), errors_(errors) {}

  void Error(int line, const std::string& message) {
    if (++count_ <= kMaxErrors) errors_->push_back({file_, line, 0, message});
  }
  /// Problems found beyond the first kMaxErrors (not kept: a hostile file can hold millions).
  std::size_t Unlisted() const { return count_ > kMaxErrors ? count_ - kMaxErrors : 0; }
  static constexpr std::size_t kMaxErrors = 100;
  void Error(const XMLElement& e, const std::string& where, const std::string& message) {
    Error(e.GetLineNum(), where + ": " + message);
  }

  /// Reports attributes of `e` outside `required` and `optional` (naming the nearest allowed
  /// one), then the required ones that are missing, unless a misspelling was already pointed at
  /// them. With `namespaces`, xmlns declarations are allowed too.
  void Attributes(const XMLElement& e, const std::string& where, const Names& required, const Names& optional,
                  bool namespaces = false) {
    Names allowed = required;
    allowed.insert(allowed.end(), optional.begin(), optional.end());
    Names absent;
    for (const std::string_view name : allowed) {
      if (e.Attribute(std::string(name).c_str()) == nullptr) absent.push_back(name);
    }
    std::set<std::string, std::less<>> suggested;
    for (const tinyxml2::XMLAttribute* a = e.FirstAttribute(); a != nullptr; a = a->Next()) {
      const std::string_view name = a->Name();
      if (Contains(allowed, name) || (namespaces && name.rfind("xmlns", 0) == 0)) continue;
      const std::string near = NearestName(name, allowed, absent);
      Error(e, where, "unknown attribute '" + Excerpt(name) + "'" + (near.empty() ? "" : " (did you mean '" + near + "'?)"));
      if (!near.empty()) suggested.insert(near);
    }
    Names missing;
    for (const std::string_view name : required) {
      if (Contains(absent, name) && !suggested.count(name)) missing.push_back(name);
    }
    if (!missing.empty()) {
      Error(e, where, std::string(missing.size() == 1 ? "missing attribute " : "missing attributes ") + QuotedList(missing));
    }
  }

  /// The child elements of `e` by name. Reports children outside `rules` (naming the nearest
  /// allowed one), repeats of single children, and missing required children.
  Children ChildrenOf(const XMLElement& e, const std::string& where, const std::vector<ChildRule>& rules) {
    Children found;
    Names allowed;
    for (const ChildRule& rule : rules) allowed.push_back(rule.name);
    Names absent;
    for (const std::string_view name : allowed) {
      if (e.FirstChildElement(std::string(name).c_str()) == nullptr) absent.push_back(name);
    }
    std::set<std::string, std::less<>> suggested;
    for (const XMLElement* c = e.FirstChildElement(); c != nullptr; c = c->NextSiblingElement()) {
      const std::string_view name = c->Name();
      const auto rule = std::find_if(rules.begin(), rules.end(), [&](const ChildRule& r) { return r.name == name; });
      if (rule == rules.end()) {
        const std::string near = NearestName(name, allowed, absent);
        Error(*c, where, "unknown element " + Tag(name) + (near.empty() ? "" : " (did you mean " + Tag(near) + "?)"));
        if (!near.empty()) suggested.insert(near);
        continue;
      }
      std::vector<const XMLElement*>& list = found[std::string(name)];
      if (rule->count != Count::kMany && !list.empty()) {
        Error(*c, where, "more than one " + Tag(name) + " (the first is on line " +
                             std::to_string(list.front()->GetLineNum()) + ")");
        continue;
      }
      list.push_back(c);
    }
    for (const ChildRule& rule : rules) {
      if (rule.count == Count::kRequired && First(found, rule.name) == nullptr && !suggested.count(rule.name)) {
        Error(e, where, "no " + Tag(rule.name));
      }
    }
    return found;
  }

  /// The `count` numbers of attribute `name`, all finite, or std::nullopt (reported, unless the
  /// attribute is absent: Attributes reports missing ones).
  std::optional<std::vector<double>> Numbers(const XMLElement& e, const std::string& where, const char* name,
                                             std::size_t count) {
    const char* text = e.Attribute(name);
    if (text == nullptr) return std::nullopt;
    // As urdfdom reads them: a single number whole, vectors split at spaces only.
    const std::string_view value = text;
    if (count == 1 && value.find_first_of(" \t\n\r") != std::string_view::npos) {
      Error(e, where, std::string(name) + ": '" + Excerpt(value) + "' must be one number, without spaces");
      return std::nullopt;
    }
    if (value.find_first_of("\t\n\r") != std::string_view::npos) {
      Error(e, where, std::string(name) + ": separate the numbers with spaces (tabs and line breaks are not read)");
      return std::nullopt;
    }
    const std::vector<std::string_view> tokens = Tokens(text);
    std::vector<double> values(tokens.size());
    for (std::size_t i = 0; i < tokens.size(); ++i) {
      const std::string token(tokens[i]);
      switch (ParseNumber(tokens[i], &values[i])) {
        case Parsed::kNumber:
          continue;
        case Parsed::kNotANumber:
          Error(e, where, std::string(name) + ": '" + Excerpt(token) + "' is not a number");
          return std::nullopt;
        case Parsed::kNotFinite:
          Error(e, where, std::string(name) + ": '" + Excerpt(token) + "' is not a finite number");
          return std::nullopt;
        case Parsed::kOutOfRange:
          Error(e, where, std::string(name) + ": '" + Excerpt(token) + "' is out of the range of double precision");
          return std::nullopt;
      }
    }
    if (values.size() != count) {
      Error(e, where, std::string(name) + ": expected " + (count == 1 ? "1 number" : std::to_string(count) + " numbers") +
                          ", got " + std::to_string(values.size()) + " ('" + Excerpt(text) + "')");
      return std::nullopt;
    }
    return values;
  }

  std::optional<double> Number(const XMLElement& e, const std::string& where, const char* name) {
    const std::optional<std::vector<double>> values = Numbers(e, where, name, 1);
    return values ? std::optional<double>(values->front()) : std::nullopt;
  }

  /// Reports the first of `values` outside [lo, hi]; true if all are inside.
  bool InRange(const XMLElement& e, const std::string& where, const char* name, const std::vector<double>& values,
               double lo, double hi, const char* unit = "") {
    for (const double v : values) {
      if (v < lo || v > hi) {
        Error(e, where, std::string(name) + (values.size() == 1 ? " must be" : " values must be") + " in [" +
                            FormatNumber(lo) + ", " + FormatNumber(hi) + "]" + unit + ", got " + FormatNumber(v));
        return false;
      }
    }
    return true;
  }

  /// Number(...) within [lo, hi]: std::nullopt if absent or reported.
  std::optional<double> NumberIn(const XMLElement& e, const std::string& where, const char* name, double lo, double hi,
                                 const char* unit = "") {
    const std::optional<double> value = Number(e, where, name);
    if (!value || !InRange(e, where, name, {*value}, lo, hi, unit)) return std::nullopt;
    return value;
  }

  /// A non-empty name attribute (its absence is reported by Attributes).
  void NonEmpty(const XMLElement& e, const std::string& where, const char* name) {
    const char* value = e.Attribute(name);
    if (value != nullptr && Tokens(value).empty()) Error(e, where, std::string(name) + " is empty");
  }

 private:
  std::string file_;
  std::vector<Diagnostic>* errors_;
  std::size_t count_ = 0;
};

constexpr double kAngle = limits::kMaxAngle, kLength = limits::kMaxRobotLength;

void CheckOrigin(Checker& check, const XMLElement& e, const std::string& where) {
  check.Attributes(e, where, {}, {"xyz", "rpy"});
  if (const auto xyz = check.Numbers(e, where, "xyz", 3)) check.InRange(e, where, "xyz", *xyz, -kLength, kLength, " m");
  if (const auto rpy = check.Numbers(e, where, "rpy", 3)) check.InRange(e, where, "rpy", *rpy, -kAngle, kAngle, " rad");
  check.ChildrenOf(e, where, {});
}

void CheckSize(Checker& check, const XMLElement& e, const std::string& where, const char* name, std::size_t count) {
  if (const auto values = check.Numbers(e, where, name, count)) {
    check.InRange(e, where, name, *values, limits::kMinRobotSize, kLength, " m");
  }
}

/// <geometry>: exactly one shape.
void CheckGeometry(Checker& check, const XMLElement& e, const std::string& where) {
  check.Attributes(e, where, {}, {});
  const Children shapes = check.ChildrenOf(
      e, where, {{"box", Count::kMany}, {"cylinder", Count::kMany}, {"sphere", Count::kMany}, {"mesh", Count::kMany}});
  std::size_t count = 0;
  for (const auto& [name, list] : shapes) count += list.size();
  if (count == 0 && e.FirstChildElement() == nullptr) {
    check.Error(e, where, "no shape (give one of <box>, <cylinder>, <sphere> or <mesh>)");
  } else if (count > 1) {
    check.Error(e, where, "more than one shape (a <geometry> holds one; give each its own <collision> or <visual>)");
  }
  for (const auto& [name, list] : shapes) {
    for (const XMLElement* shape : list) {
      const std::string here = where + " " + Tag(name);
      check.ChildrenOf(*shape, here, {});
      if (name == "box") {
        check.Attributes(*shape, here, {"size"}, {});
        CheckSize(check, *shape, here, "size", 3);
      } else if (name == "cylinder") {
        check.Attributes(*shape, here, {"radius", "length"}, {});
        CheckSize(check, *shape, here, "radius", 1);
        CheckSize(check, *shape, here, "length", 1);
      } else if (name == "sphere") {
        check.Attributes(*shape, here, {"radius"}, {});
        CheckSize(check, *shape, here, "radius", 1);
      } else {
        check.Attributes(*shape, here, {"filename"}, {"scale"});
        check.NonEmpty(*shape, here, "filename");
        if (const auto scale = check.Numbers(*shape, here, "scale", 3)) {
          for (const double s : *scale) {
            if (!(std::abs(s) >= limits::kMinMeshScale && std::abs(s) <= limits::kMaxMeshScale)) {
              check.Error(*shape, here, "scale factors must be non-zero, of magnitude in [" +
                                            FormatNumber(limits::kMinMeshScale) + ", " +
                                            FormatNumber(limits::kMaxMeshScale) + "], got " + FormatNumber(s));
              break;
            }
          }
        }
      }
    }
  }
}

/// A <material>: at the top level it must define a colour or texture; in a <visual> it may just
/// name a top-level one (returned in `references` with its line).
void CheckMaterial(Checker& check, const XMLElement& e, const std::string& where, bool top_level) {
  check.Attributes(e, where, {"name"}, {});
  check.NonEmpty(e, where, "name");
  const Children children = check.ChildrenOf(e, where, {{"color", Count::kOptional}, {"texture", Count::kOptional}});
  if (const XMLElement* color = First(children, "color")) {
    const std::string here = where + " <color>";
    check.Attributes(*color, here, {"rgba"}, {});
    check.ChildrenOf(*color, here, {});
    if (const auto rgba = check.Numbers(*color, here, "rgba", 4)) check.InRange(*color, here, "rgba", *rgba, 0, 1);
  }
  if (const XMLElement* texture = First(children, "texture")) {
    const std::string here = where + " <texture>";
    check.Attributes(*texture, here, {"filename"}, {});
    check.ChildrenOf(*texture, here, {});
  }
  if (top_level && children.empty() && e.FirstChildElement() == nullptr) {
    check.Error(e, where, "defines neither a <color> nor a <texture>");
  }
}

struct LinkRecord {
  std::vector<int> collisions, visuals;
  /// Material names visuals use without defining them, with the <material>'s line.
  std::vector<std::pair<std::string, const XMLElement*>> material_references;
};

LinkRecord CheckLink(Checker& check, const XMLElement& e, const std::string& where) {
  LinkRecord record;
  check.Attributes(e, where, {"name"}, {});
  check.NonEmpty(e, where, "name");
  const Children children =
      check.ChildrenOf(e, where, {{"inertial", Count::kOptional}, {"visual", Count::kMany}, {"collision", Count::kMany}});
  if (const XMLElement* inertial = First(children, "inertial")) {
    const std::string here = where + " <inertial>";
    check.Attributes(*inertial, here, {}, {});
    const Children parts = check.ChildrenOf(
        *inertial, here, {{"origin", Count::kOptional}, {"mass", Count::kRequired}, {"inertia", Count::kRequired}});
    if (const XMLElement* origin = First(parts, "origin")) CheckOrigin(check, *origin, here + " <origin>");
    if (const XMLElement* mass = First(parts, "mass")) {
      const std::string at = here + " <mass>";
      check.Attributes(*mass, at, {"value"}, {});
      check.ChildrenOf(*mass, at, {});
      if (const std::optional<double> value = check.Number(*mass, at, "value"); value && *value < 0) {
        check.Error(*mass, at, "value must be >= 0 kg, got " + FormatNumber(*value));
      }
    }
    if (const XMLElement* inertia = First(parts, "inertia")) {
      const std::string at = here + " <inertia>";
      check.Attributes(*inertia, at, {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"}, {});
      check.ChildrenOf(*inertia, at, {});
      for (const char* name : {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"}) check.Number(*inertia, at, name);
    }
  }
  for (const char* kind : {"visual", "collision"}) {
    const bool visual = std::string_view(kind) == "visual";
    const auto it = children.find(kind);
    if (it == children.end()) continue;
    for (const XMLElement* element : it->second) {
      const std::string here = where + " " + Tag(kind);
      check.Attributes(*element, here, {}, {"name"});
      std::vector<ChildRule> rules = {{"origin", Count::kOptional}, {"geometry", Count::kRequired}};
      if (visual) rules.push_back({"material", Count::kOptional});
      const Children parts = check.ChildrenOf(*element, here, rules);
      if (const XMLElement* origin = First(parts, "origin")) CheckOrigin(check, *origin, here + " <origin>");
      const XMLElement* geometry = First(parts, "geometry");
      if (geometry != nullptr) CheckGeometry(check, *geometry, here + " <geometry>");
      (visual ? record.visuals : record.collisions).push_back((geometry ? geometry : element)->GetLineNum());
      if (const XMLElement* material = First(parts, "material")) {
        CheckMaterial(check, *material, here + " <material>", false);
        const char* name = material->Attribute("name");
        if (name != nullptr && material->FirstChildElement() == nullptr) {
          record.material_references.emplace_back(name, material);
        }
      }
    }
  }
  return record;
}

/// The joint element; `type` is its type attribute ("" if absent). Returns the links it names.
std::pair<const XMLElement*, const XMLElement*> CheckJoint(Checker& check, const XMLElement& e,
                                                           const std::string& where, const std::string& type) {
  check.Attributes(e, where, {"name", "type"}, {});
  check.NonEmpty(e, where, "name");
  static const Names kSupported = {"revolute", "continuous", "prismatic", "fixed"};
  static const Names kUnsupported = {"floating", "planar"};
  if (e.Attribute("type") != nullptr) {
    if (Contains(kUnsupported, type)) {
      check.Error(e, where, "type '" + Excerpt(type) + "' is not supported (revolute, continuous, prismatic or fixed)");
    } else if (!Contains(kSupported, type)) {
      const std::string near = NearestName(type, kSupported);
      check.Error(e, where, "unknown joint type '" + Excerpt(type) + "'" + (near.empty() ? "" : " (did you mean '" + near + "'?)"));
    }
  }
  const Children parts = check.ChildrenOf(
      e, where,
      {{"origin", Count::kOptional}, {"parent", Count::kRequired}, {"child", Count::kRequired},
       {"axis", Count::kOptional}, {"limit", Count::kOptional}, {"dynamics", Count::kOptional},
       {"mimic", Count::kOptional}, {"safety_controller", Count::kOptional}, {"calibration", Count::kOptional}});
  if (const XMLElement* origin = First(parts, "origin")) CheckOrigin(check, *origin, where + " <origin>");
  for (const char* end : {"parent", "child"}) {
    if (const XMLElement* link = First(parts, end)) {
      const std::string here = where + " " + Tag(end);
      check.Attributes(*link, here, {"link"}, {});
      check.NonEmpty(*link, here, "link");
      check.ChildrenOf(*link, here, {});
    }
  }
  if (const XMLElement* axis = First(parts, "axis")) {
    const std::string here = where + " <axis>";
    check.Attributes(*axis, here, {"xyz"}, {});
    check.ChildrenOf(*axis, here, {});
    if (const auto xyz = check.Numbers(*axis, here, "xyz", 3)) {
      const double norm = std::hypot((*xyz)[0], (*xyz)[1], (*xyz)[2]);
      if (!(norm >= limits::kMinAxisNorm && norm <= limits::kMaxAxisNorm)) {
        check.Error(*axis, here, "xyz must be a direction, of norm in [" + FormatNumber(limits::kMinAxisNorm) + ", " +
                                     FormatNumber(limits::kMaxAxisNorm) + "], got norm " + FormatNumber(norm));
      }
    }
  }
  const bool prismatic = type == "prismatic";
  if (const XMLElement* limit = First(parts, "limit")) {
    const std::string here = where + " <limit>";
    check.Attributes(*limit, here, {"effort", "velocity"}, {"lower", "upper"});
    check.ChildrenOf(*limit, here, {});
    const double range = prismatic ? kLength : kAngle;
    const char* unit = prismatic ? " m" : " rad";
    const std::optional<double> lower = check.NumberIn(*limit, here, "lower", -range, range, unit);
    const std::optional<double> upper = check.NumberIn(*limit, here, "upper", -range, range, unit);
    if (lower && upper && *lower > *upper && type != "continuous") {
      check.Error(*limit, here, "lower (" + FormatNumber(*lower) + ") is above upper (" + FormatNumber(*upper) + ")");
    }
    check.NumberIn(*limit, here, "velocity", 0, limits::kMaxJointVelocity);
    if (const std::optional<double> effort = check.Number(*limit, here, "effort"); effort && *effort < 0) {
      check.Error(*limit, here, "effort must be >= 0, got " + FormatNumber(*effort));
    }
  } else if (type == "revolute" || prismatic) {
    check.Error(e, where, "no <limit> (a " + type + " joint needs one, with effort and velocity)");
  }
  if (const XMLElement* dynamics = First(parts, "dynamics")) {
    const std::string here = where + " <dynamics>";
    check.Attributes(*dynamics, here, {}, {"damping", "friction"});
    check.ChildrenOf(*dynamics, here, {});
    if (dynamics->FirstAttribute() == nullptr) check.Error(*dynamics, here, "gives neither damping nor friction");
    for (const char* name : {"damping", "friction"}) {
      if (const std::optional<double> value = check.Number(*dynamics, here, name); value && *value < 0) {
        check.Error(*dynamics, here, std::string(name) + " must be >= 0, got " + FormatNumber(*value));
      }
    }
  }
  if (const XMLElement* mimic = First(parts, "mimic")) {
    const std::string here = where + " <mimic>";
    check.Attributes(*mimic, here, {"joint"}, {"multiplier", "offset"});
    check.NonEmpty(*mimic, here, "joint");
    check.ChildrenOf(*mimic, here, {});
    check.NumberIn(*mimic, here, "multiplier", -limits::kMaxMimicMultiplier, limits::kMaxMimicMultiplier);
    check.NumberIn(*mimic, here, "offset", prismatic ? -kLength : -kAngle, prismatic ? kLength : kAngle,
                   prismatic ? " m" : " rad");
  }
  if (const XMLElement* safety = First(parts, "safety_controller")) {
    const std::string here = where + " <safety_controller>";
    check.Attributes(*safety, here, {"k_velocity"}, {"k_position", "soft_lower_limit", "soft_upper_limit"});
    check.ChildrenOf(*safety, here, {});
    for (const char* name : {"k_velocity", "k_position", "soft_lower_limit", "soft_upper_limit"}) {
      check.Number(*safety, here, name);
    }
  }
  if (const XMLElement* calibration = First(parts, "calibration")) {
    const std::string here = where + " <calibration>";
    check.Attributes(*calibration, here, {}, {"rising", "falling"});
    check.ChildrenOf(*calibration, here, {});
    for (const char* name : {"rising", "falling"}) check.Number(*calibration, here, name);
  }
  return {First(parts, "parent"), First(parts, "child")};
}

/// Names in a subtree passed through unread that urdfdom's parser would refuse (in the elements
/// we read, every name is checked against the allowed ones).
void CheckNames(Checker& check, const XMLElement& e) {
  if (!TinyXmlName(e.Name())) {
    check.Error(e.GetLineNum(), "element name '" + Excerpt(e.Name()) +
                                    "' is not a valid XML name (names start with a letter or '_')");
  }
  for (const tinyxml2::XMLAttribute* a = e.FirstAttribute(); a != nullptr; a = a->Next()) {
    if (!TinyXmlName(a->Name())) {
      check.Error(e.GetLineNum(), Tag(e.Name()) + ": attribute name '" + Excerpt(a->Name()) +
                                      "' is not a valid XML name (names start with a letter or '_')");
    }
  }
  for (const XMLElement* c = e.FirstChildElement(); c != nullptr; c = c->NextSiblingElement()) CheckNames(check, *c);
}

UrdfSourceLines Check(const tinyxml2::XMLDocument& doc, Checker& check);

std::string Owner(const char* kind, const XMLElement& e) {
  const char* name = e.Attribute("name");
  return name ? std::string(kind) + " '" + Excerpt(name) + "'" : Tag(kind);
}

}  // namespace

std::string NearestName(std::string_view name, const std::vector<std::string_view>& candidates,
                        const std::vector<std::string_view>& preferred) {
  constexpr std::size_t kMaxEdits = 2;
  if (name.size() > 64) return "";
  std::string best;
  std::size_t best_distance = kMaxEdits + 1;
  bool best_preferred = false;
  for (const std::string_view candidate : candidates) {
    if (candidate == name) continue;
    const std::size_t distance = EditDistance(name, candidate);
    const bool is_preferred = Contains(preferred, candidate);
    if (distance < best_distance || (distance == best_distance && is_preferred && !best_preferred)) {
      best = std::string(candidate);
      best_distance = distance;
      best_preferred = is_preferred;
    }
  }
  return best_distance <= kMaxEdits ? best : "";
}

UrdfSourceLines CheckUrdfXml(const tinyxml2::XMLDocument& doc, const std::string& file,
                             std::vector<Diagnostic>* errors) {
  const std::size_t first = errors->size();
  Checker check(file, errors);
  UrdfSourceLines lines = Check(doc, check);
  // In the order of the file, as a reader goes through it.
  std::stable_sort(errors->begin() + static_cast<std::ptrdiff_t>(first), errors->end(),
                   [](const Diagnostic& a, const Diagnostic& b) { return a.line < b.line; });
  if (check.Unlisted() > 0) {
    errors->push_back({file, 0, 0,
                       "and " + std::to_string(check.Unlisted()) + " more problems (the first " +
                           std::to_string(Checker::kMaxErrors) + " found are listed)"});
  }
  return lines;
}

namespace {

UrdfSourceLines Check(const tinyxml2::XMLDocument& doc, Checker& check) {
  UrdfSourceLines lines;
  const XMLElement* robot = doc.RootElement();
  if (robot == nullptr || std::string_view(robot->Name()) != "robot") {
    check.Error(robot ? robot->GetLineNum() : 0, "the root element must be <robot>");
    return lines;
  }
  check.Attributes(*robot, "<robot>", {"name"}, {"version"}, true);
  check.NonEmpty(*robot, "<robot>", "name");
  if (const char* version = robot->Attribute("version"); version && std::string_view(version) != "1.0") {
    check.Error(*robot, "<robot>", "version '" + Excerpt(version) + "' is not supported (only 1.0)");
  }
  // Extensions for other tools pass through unread, as whole subtrees.
  const Children children =
      check.ChildrenOf(*robot, "<robot>",
                       {{"link", Count::kMany}, {"joint", Count::kMany}, {"material", Count::kMany},
                        {"transmission", Count::kMany}, {"gazebo", Count::kMany}, {"ros2_control", Count::kMany}});
  const auto all = [&](std::string_view name) {
    const auto it = children.find(name);
    return it == children.end() ? std::vector<const XMLElement*>{} : it->second;
  };
  for (const char* extension : {"transmission", "gazebo", "ros2_control"}) {
    for (const XMLElement* e : all(extension)) CheckNames(check, *e);
  }
  std::map<std::string, int> materials;
  for (const XMLElement* e : all("material")) {
    const std::string where = Owner("material", *e);
    CheckMaterial(check, *e, where, true);
    if (const char* name = e->Attribute("name")) {
      if (const auto [it, added] = materials.emplace(name, e->GetLineNum()); !added) {
        check.Error(*e, where, "defined twice (first on line " + std::to_string(it->second) + ")");
      }
    }
  }
  std::vector<std::pair<std::string, const XMLElement*>> material_references;
  if (all("link").empty()) check.Error(*robot, "<robot>", "no <link>");
  for (const XMLElement* e : all("link")) {
    const std::string where = Owner("link", *e);
    LinkRecord record = CheckLink(check, *e, where);
    const char* name = e->Attribute("name");
    if (name == nullptr) continue;
    if (const auto [it, added] = lines.links.emplace(name, e->GetLineNum()); !added) {
      check.Error(*e, where, "defined twice (first on line " + std::to_string(it->second) + ")");
      continue;
    }
    lines.collisions[name] = std::move(record.collisions);
    lines.visuals[name] = std::move(record.visuals);
    for (auto& reference : record.material_references) material_references.push_back(std::move(reference));
  }
  for (const auto& [name, element] : material_references) {
    if (!materials.count(name)) {
      check.Error(*element, "material '" + Excerpt(name) + "'",
                  "not defined (give it a <color> or <texture> here, or define it under <robot>)");
    }
  }
  // The tree: child link -> (parent link, the joint's name and line).
  struct Edge {
    std::string parent, joint;
    int line;
  };
  std::map<std::string, Edge> parent_of;
  std::map<std::string, std::vector<std::string>> children_of;
  bool complete = true;  // every joint names two existing links
  for (const XMLElement* e : all("joint")) {
    const std::string where = Owner("joint", *e);
    const char* type = e->Attribute("type");
    const auto [parent, child] = CheckJoint(check, *e, where, type ? type : "");
    std::string ends[2];
    for (int k = 0; k < 2; ++k) {
      const XMLElement* end = k == 0 ? parent : child;
      const char* link = end ? end->Attribute("link") : nullptr;
      if (link == nullptr || Tokens(link).empty()) {
        complete = false;
      } else if (!lines.links.count(link)) {
        check.Error(*end, where + (k == 0 ? " <parent>" : " <child>"), "link '" + Excerpt(link) + "' does not exist");
        complete = false;
      } else {
        ends[k] = link;
      }
    }
    const char* name = e->Attribute("name");
    if (name != nullptr) {
      if (const auto [it, added] = lines.joints.emplace(name, e->GetLineNum()); !added) {
        check.Error(*e, where, "defined twice (first on line " + std::to_string(it->second) + ")");
      }
    }
    if (ends[0].empty() || ends[1].empty()) continue;
    const Edge edge{ends[0], name ? name : "", child->GetLineNum()};
    if (const auto [it, added] = parent_of.emplace(ends[1], edge); !added) {
      check.Error(*child, where + " <child>",
                  "link '" + Excerpt(ends[1]) + "' is already the child of joint '" + Excerpt(it->second.joint) + "' (line " +
                      std::to_string(it->second.line) + "): a link has one parent");
      complete = false;
    } else {
      children_of[ends[0]].push_back(ends[1]);
    }
  }
  if (complete && !lines.links.empty()) {
    // One root, and every link reached from it (otherwise the joints form a cycle).
    std::vector<std::string> roots;
    for (const auto& [name, line] : lines.links) {
      if (!parent_of.count(name)) roots.push_back(name);
    }
    std::sort(roots.begin(), roots.end(), [&](const std::string& a, const std::string& b) {
      return lines.links.at(a) < lines.links.at(b);
    });
    for (std::size_t k = 1; k < roots.size(); ++k) {
      check.Error(lines.links.at(roots[k]), "link '" + Excerpt(roots[k]) + "': no joint connects it to the rest of the robot (link '" +
                                                Excerpt(roots[0]) + "' is the root; a robot is one tree)");
    }
    std::set<std::string> reached;
    std::vector<std::string> stack(roots.begin(), roots.end());
    while (!stack.empty()) {
      const std::string link = stack.back();
      stack.pop_back();
      if (!reached.insert(link).second) continue;
      for (const std::string& c : children_of[link]) stack.push_back(c);
    }
    std::vector<std::pair<int, std::string>> cycle;
    for (const auto& [name, edge] : parent_of) {
      if (!reached.count(name)) cycle.emplace_back(edge.line, "joint '" + Excerpt(edge.joint) + "' <child>: link '" + Excerpt(name) +
                                                                  "' is in a cycle of joints (a robot is a tree)");
    }
    std::sort(cycle.begin(), cycle.end());
    for (const auto& [line, message] : cycle) check.Error(line, message);
  }
  return lines;
}

}  // namespace

}  // namespace pushgrasp::robot::internal

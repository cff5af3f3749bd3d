#include "planner/io/internal/yaml_reader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <sstream>
#include <utility>

namespace pushgrasp::planner::yaml {

std::string Range::ToString() const {
  std::string text = (lo_open ? "(" : "[") + FormatNumber(lo) + ", " + FormatNumber(hi) + "]";
  if (*unit != '\0') {
    text += ' ';
    text += unit;
  }
  return text;
}

YAML::Mark MarkOf(const Field& field) {
  const bool value_located = field.value.IsDefined() && !field.value.IsNull() && !field.value.Mark().is_null();
  if (!value_located && !field.key.Mark().is_null()) return field.key.Mark();
  return field.value.Mark();
}

bool IsControl(char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7f; }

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

std::string Quoted(const std::string& text) {
  if (text.size() <= kMaxQuotedChars) return "'" + Printable(text) + "'";
  return "'" + Printable(text.substr(0, kMaxQuotedChars)) + "...'";
}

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
  // Keys can be the user's own names (package names): printable and short, like quoted text.
  const std::string shown =
      key.size() <= kMaxQuotedChars ? Printable(key) : Printable(key.substr(0, kMaxQuotedChars)) + "...";
  return parent.empty() ? shown : parent + "." + shown;
}

Field Element(const Field& sequence, std::size_t index, const YAML::Node& value) {
  return {sequence.path + "[" + std::to_string(index) + "]", YAML::Node(), value};
}

std::string JoinNames(const std::vector<std::string>& names) {
  std::string joined;
  for (const std::string& name : names) joined += (joined.empty() ? "" : ", ") + name;
  return joined;
}

// Reader -------------------------------------------------------------------------------------

void Reader::Error(const YAML::Mark& mark, const std::string& message) {
  Diagnostic d{file_, 0, 0, message};
  if (!mark.is_null()) {
    d.line = mark.line + 1;
    d.column = mark.column + 1;
  }
  diagnostics_.push_back(std::move(d));
}

void Reader::Error(const Field& field, const std::string& message) {
  Error(MarkOf(field), field.path.empty() ? message : field.path + ": " + message);
}

bool Reader::ExpectMap(const Field& field) {
  if (field.value.IsMap()) return true;
  Error(field, "expected a map, got " + Describe(field.value));
  return false;
}

std::optional<double> Reader::ReadNumber(const Field& field) {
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

bool Reader::CheckIn(const Field& field, double value, const Range& range, const std::string& what) {
  if (range.Contains(value)) return true;
  Error(field, (what.empty() ? "" : what + " ") + "must be in " + range.ToString() + ", got " + FormatNumber(value));
  return false;
}

std::optional<double> Reader::ReadNumberIn(const Field& field, const Range& range, const std::string& what) {
  const std::optional<double> value = ReadNumber(field);
  if (!value || !CheckIn(field, *value, range, what)) return std::nullopt;
  return value;
}

std::optional<std::vector<double>> Reader::ReadNumbersIn(const Field& field, const Range& range) {
  std::optional<std::vector<double>> numbers = ReadNumbers(field);
  if (!numbers) return std::nullopt;
  bool ok = true;
  for (std::size_t i = 0; i < numbers->size(); ++i) {
    ok = CheckIn(Element(field, i, field.value[i]), (*numbers)[i], range) && ok;
  }
  if (!ok) return std::nullopt;
  return numbers;
}

std::optional<int> Reader::ReadInt(const Field& field, int lo, int hi) {
  int value = 0;
  if (!field.value.IsScalar() || field.value.Tag() == "!" || !YAML::convert<int>::decode(field.value, value)) {
    Error(field, "expected an integer, got " + Describe(field.value));
    return std::nullopt;
  }
  if (value < lo || value > hi) {
    Error(field, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + std::to_string(value));
    return std::nullopt;
  }
  return value;
}

std::optional<bool> Reader::ReadBool(const Field& field) {
  if (field.value.IsScalar() && field.value.Tag() != "!") {
    if (field.value.Scalar() == "true") return true;
    if (field.value.Scalar() == "false") return false;
  }
  Error(field, "expected true or false, got " + Describe(field.value));
  return std::nullopt;
}

std::optional<std::string> Reader::ReadName(const Field& field) {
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

std::optional<std::vector<double>> Reader::ReadNumbers(const Field& field) {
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

void Reader::ReferencedFileFailed(const Field& field, const std::string& path, const std::string& what,
                                  const InputError& error, std::vector<Diagnostic>& follow) {
  const std::string quoted = "'" + Printable(path) + "'";  // whole: a cut path names no file
  bool others = false;
  for (const Diagnostic& d : error.diagnostics()) {
    if (d.file == path && d.line == 0) {
      Error(field, quoted + ": " + d.message);
    } else {
      others = true;
    }
  }
  if (!others) return;
  Error(field, "cannot load the " + what + " " + quoted + " (its diagnostics follow this file's)");
  for (const Diagnostic& d : error.diagnostics()) {
    if (!(d.file == path && d.line == 0)) follow.push_back(d);
  }
}

std::vector<Diagnostic> Reader::TakeDiagnostics() {
  std::stable_sort(diagnostics_.begin(), diagnostics_.end(), [](const Diagnostic& a, const Diagnostic& b) {
    return std::pair(a.line, a.column) < std::pair(b.line, b.column);
  });
  return std::move(diagnostics_);
}

// MapFields ----------------------------------------------------------------------------------

MapFields::MapFields(Reader& reader, Field map, std::initializer_list<const char*> allowed)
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
    const auto first =
        std::find_if(fields_.begin(), fields_.end(), [&](const Field& f) { return f.key.Scalar() == name; });
    if (first != fields_.end()) {
      reader_.Error(key.Mark(), Prefix() + "duplicate field " + Quoted(name) + " (first given at line " +
                                    std::to_string(first->key.Mark().line + 1) + ")");
      continue;
    }
    if (std::find(allowed_keys.begin(), allowed_keys.end(), name) == allowed_keys.end()) {
      reader_.Error(key.Mark(), Prefix() + "unknown field " + Quoted(name) + Suggestion(name, allowed_keys));
    }
    fields_.push_back({ChildPath(map_.path, name), key, pair.second});
  }
}

std::optional<Field> MapFields::Optional(const std::string& key) const {
  for (const Field& field : fields_) {
    if (field.key.Scalar() == key) return field;
  }
  return std::nullopt;
}

std::optional<Field> MapFields::Required(const std::string& key) const {
  std::optional<Field> field = Optional(key);
  if (!field) reader_.Error(map_, "missing field '" + key + "'");
  return field;
}

std::string MapFields::Prefix() const { return map_.path.empty() ? "" : map_.path + ": "; }

std::string MapFields::Suggestion(const std::string& name, const std::vector<std::string>& allowed) {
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

// Documents and files ------------------------------------------------------------------------

YAML::Node ParseDocument(const std::string& text, const std::string& file_name, const std::string& what) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    Diagnostic d{file_name, 0, 0, "invalid YAML: " + Printable(e.msg)};
    if (!e.mark.is_null()) {
      d.line = e.mark.line + 1;
      d.column = e.mark.column + 1;
    }
    throw InputError({d});
  }
  if (!root.IsDefined() || root.IsNull()) throw InputError({Diagnostic{file_name, 0, 0, "the " + what + " is empty"}});
  return root;
}


std::optional<mechanics::ObjectShape> ParseShape(Reader& reader, const MapFields& fields) {
  const std::optional<Field> type = fields.Required("type");
  std::optional<mechanics::ObjectShape::Kind> kind;
  if (type) {
    if (type->value.IsScalar() && type->value.Scalar() == "box") {
      kind = mechanics::ObjectShape::Kind::kBox;
    } else if (type->value.IsScalar() && type->value.Scalar() == "cylinder") {
      kind = mechanics::ObjectShape::Kind::kCylinder;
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
  const bool box = *kind == mechanics::ObjectShape::Kind::kBox;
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
    ok = reader.CheckIn(Element(*dimensions, i, dimensions->value[i]), (*sizes)[i], kObjectSize, names[i]) && ok;
  }
  if (!ok) return std::nullopt;
  if (box) return mechanics::ObjectShape::Box((*sizes)[0], (*sizes)[1], (*sizes)[2]);
  return mechanics::ObjectShape::Cylinder((*sizes)[1], (*sizes)[0]);
}

}  // namespace pushgrasp::planner::yaml

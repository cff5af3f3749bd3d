#include "planner/io/hand_file.hpp"

#include <yaml-cpp/yaml.h>

#include <optional>
#include <stdexcept>
#include <utility>
#include <vector>

#include "geometry/errors/contract.hpp"
#include "geometry/errors/input_file.hpp"
#include "planner/io/internal/yaml_reader.hpp"

namespace pushgrasp::planner {


namespace {

using yaml::Describe;
using yaml::Element;
using yaml::Field;
using yaml::FormatNumber;
using yaml::MapFields;
using yaml::Reader;

/// A length field as read: the field (to point at for limits that involve other fields) and its
/// value, nullopt when missing or bad (reported).
struct Length {
  std::optional<Field> field;
  std::optional<double> value;
};

Length ReadLength(Reader& reader, const MapFields& fields, const std::string& key) {
  Length length{fields.Required(key), std::nullopt};
  if (length.field) length.value = reader.ReadNumberIn(*length.field, yaml::kHandSize);
  return length;
}

/// The apertures: a non-empty sequence of lengths in kHandSize, strictly increasing, each within the limits
/// HandGeometry::Validate() and PushGraspProfile() put on an aperture (tested only when
/// finger_radius and palm_width were read). The comparisons are Validate's, operand for operand,
/// so that a list that passes here passes there.
std::optional<std::vector<double>> ParseApertures(Reader& reader, const Field& field,
                                                  const std::optional<double>& finger_radius,
                                                  const std::optional<double>& palm_width) {
  if (!field.value.IsSequence()) {
    reader.Error(field, "expected a sequence of apertures (numbers), got " + Describe(field.value));
    return std::nullopt;
  }
  if (field.value.size() == 0) {
    reader.Error(field, "expected at least one aperture, got an empty sequence");
    return std::nullopt;
  }
  std::vector<double> apertures;
  bool ok = true;
  // The element before, when it was read (a plain pair: GCC 12 warns on an optional here).
  bool have_previous = false;
  double previous = 0;
  for (std::size_t i = 0; i < field.value.size(); ++i) {
    const Field element = Element(field, i, field.value[i]);
    const std::optional<double> aperture = reader.ReadNumberIn(element, yaml::kHandSize);
    if (!aperture) {
      ok = false;
      have_previous = false;
      continue;
    }
    const double a = *aperture;
    if (have_previous && !(a > previous)) {
      reader.Error(element, "must be greater than the aperture before it (apertures[" + std::to_string(i - 1) +
                                "] = " + FormatNumber(previous) + "), got " + FormatNumber(a));
      ok = false;
    }
    if (finger_radius && !(a > 2 * *finger_radius)) {
      reader.Error(element, "must be > 2 finger_radius = " + FormatNumber(2 * *finger_radius) +
                                " (the fingers would overlap), got " + FormatNumber(a));
      ok = false;
    }
    if (finger_radius && palm_width && !(a / 2 + *finger_radius <= *palm_width / 2)) {
      reader.Error(element, "must be <= palm_width - 2 finger_radius = " +
                                FormatNumber(*palm_width - 2 * *finger_radius) +
                                " (the fingers must lie on the palm: aperture/2 + finger_radius <= "
                                "palm_width/2), got " + FormatNumber(a));
      ok = false;
    }
    apertures.push_back(a);
    have_previous = true;
    previous = a;
  }
  if (!ok) return std::nullopt;
  return apertures;
}

}  // namespace

mechanics::HandGeometry ParseHand(const std::string& text, const std::string& file_name) {
  const YAML::Node root = yaml::ParseDocument(text, file_name, "hand file");

  Reader reader(file_name);
  const Field top{"", YAML::Node(), root};
  if (!root.IsMap()) {
    reader.Error(top, "expected a map of hand fields (name, palm_width, finger_radius, finger_length, wrist_length, "
                      "pushing_height, apertures), got " + Describe(root));
    throw InputError(reader.TakeDiagnostics());
  }
  const MapFields fields(reader, top,
                         {"name", "palm_width", "finger_radius", "finger_length", "wrist_length", "pushing_height",
                          "apertures"});
  std::optional<std::string> name;
  if (const std::optional<Field> name_field = fields.Required("name")) name = reader.ReadName(*name_field);
  const Length palm_width = ReadLength(reader, fields, "palm_width");
  const Length finger_radius = ReadLength(reader, fields, "finger_radius");
  const Length finger_length = ReadLength(reader, fields, "finger_length");
  const Length wrist_length = ReadLength(reader, fields, "wrist_length");
  const Length pushing_height = ReadLength(reader, fields, "pushing_height");
  const std::optional<Field> apertures_field = fields.Required("apertures");
  const std::optional<std::vector<double>> apertures =
      apertures_field ? ParseApertures(reader, *apertures_field, finger_radius.value, palm_width.value) : std::nullopt;

  if (finger_length.value && finger_radius.value && !(*finger_length.value > 2 * *finger_radius.value)) {
    reader.Error(*finger_length.field, "must be > 2 finger_radius = " + FormatNumber(2 * *finger_radius.value) +
                                           ", got " + FormatNumber(*finger_length.value));
  }

  std::vector<Diagnostic> diagnostics = reader.TakeDiagnostics();
  if (!diagnostics.empty()) throw InputError(std::move(diagnostics));
  // Every read above reports before giving up on a value, so nothing can be missing here.
  if (!name || !palm_width.value || !finger_radius.value || !finger_length.value || !wrist_length.value ||
      !pushing_height.value || !apertures) {
    throw std::logic_error("ParseHand: '" + file_name + "' lost a value without a diagnostic");
  }
  mechanics::HandGeometry hand;
  hand.name = *name;
  hand.palm_width = *palm_width.value;
  hand.finger_radius = *finger_radius.value;
  hand.finger_length = *finger_length.value;
  hand.wrist_length = *wrist_length.value;
  hand.pushing_height = *pushing_height.value;
  hand.apertures = *apertures;
  // The checks above are meant to cover Validate's; if they ever miss one, that is a bug here.
  try {
    hand.Validate();
  } catch (const ContractViolation& e) {
    throw std::logic_error("ParseHand: '" + file_name + "' passed every check but HandGeometry::Validate() says: " +
                           e.message());
  }
  return hand;
}

mechanics::HandGeometry LoadHand(const std::string& path) {
  return ParseHand(ReadInputFile(path, "hand file", kMaxHandFileBytes), path);
}

}  // namespace pushgrasp::planner

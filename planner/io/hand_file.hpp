#pragma once
/// The hand description file loader: a YAML file (data/hands/*.yaml) giving the
/// mechanics::HandGeometry the pushing mechanics use. The format is documented in
/// planner/README.md ("Hand description files").

#include <cstddef>
#include <string>

#include "geometry/errors/diagnostics.hpp"
#include "regions/mechanics/hand_profile.hpp"

namespace pushgrasp::planner {

/// Parses a hand description from YAML text. `file_name` is used only to locate diagnostics.
/// Throws InputError listing every problem found, each located at file:line:column of
/// the offending node: YAML syntax errors; missing, unknown (a misspelt key is never ignored) or
/// duplicate fields; values of the wrong type; lengths and apertures that are not finite or
/// outside [limits::kMinHandSize, limits::kMaxHandSize] (geometry/physical_limits.hpp); an empty
/// or not strictly increasing aperture list; and the limits of HandGeometry::Validate() that tie
/// fields together, each reported at the field that breaks it: finger_length > 2 finger_radius
/// (at finger_length), and every aperture a with 2 finger_radius < a <= palm_width - 2
/// finger_radius, i.e. a/2 + finger_radius <= palm_width/2 (at the aperture). The result
/// satisfies HandGeometry::Validate().
mechanics::HandGeometry ParseHand(const std::string& text, const std::string& file_name);

/// Reads and parses the hand file at `path` (diagnostics name `path`). Throws
/// InputError as ParseHand does, and also when the file cannot be read or exceeds
/// kMaxHandFileBytes.
mechanics::HandGeometry LoadHand(const std::string& path);

/// Hand files larger than this are rejected unread (a hand file is a few hundred bytes).
inline constexpr std::size_t kMaxHandFileBytes = 1u << 20;

}  // namespace pushgrasp::planner

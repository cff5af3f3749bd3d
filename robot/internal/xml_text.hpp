#pragma once
/// What the XML loaders of robot/ (URDF, SRDF) share about tinyxml2's view of a file: its parse
/// errors in words, and the cut, one-line excerpts of user text that messages quote. Private to
/// robot/.

#include <tinyxml2.h>

#include <algorithm>
#include <cctype>
#include <cstddef>
#include <string>
#include <string_view>

#include "geometry/errors/diagnostics.hpp"

namespace pushgrasp::robot::internal {

/// tinyxml2's error as words ("mismatched element (XMLElement name=link)"), without the error
/// number and line it also prints; the detail tinyxml2 quotes from the file is cut to 60
/// characters and made printable (it quotes from the error on, newlines and all).
inline std::string XmlErrorText(const tinyxml2::XMLDocument& doc) {
  std::string name = doc.ErrorName();
  if (name.rfind("XML_ERROR_", 0) == 0) name = name.substr(10);
  std::transform(name.begin(), name.end(), name.begin(),
                 [](char c) { return c == '_' ? ' ' : static_cast<char>(std::tolower(static_cast<unsigned char>(c))); });
  const std::string full = doc.ErrorStr() ? doc.ErrorStr() : "";
  const std::size_t line = full.find("Line number=");
  const std::size_t detail = line == std::string::npos ? std::string::npos : full.find(": ", line);
  constexpr std::size_t kMaxDetail = 60;
  if (detail != std::string::npos && detail + 2 < full.size()) {
    const std::string quoted = full.substr(detail + 2);
    name += " (" + Printable(quoted.substr(0, kMaxDetail)) + (quoted.size() > kMaxDetail ? "...)" : ")");
  }
  return name;
}

/// `text` for a message: at most 60 characters ("..." marks the cut), since attribute values and
/// names in a hostile file can be megabytes long, and on one line (control characters escaped).
inline std::string XmlExcerpt(std::string_view text) {
  constexpr std::size_t kMax = 60;
  return text.size() <= kMax ? Printable(text) : Printable(text.substr(0, kMax - 3)) + "...";
}

}  // namespace pushgrasp::robot::internal

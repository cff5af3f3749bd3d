#pragma once
/// Located diagnostics for untrusted input (scene, hand, robot and simulation files, URDFs,
/// meshes, command lines), shared by every loader so that tools print them the same way
/// (STYLE.md, Errors, rule 2). It sits in the bottom layer because every layer above has loaders.

#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace pushgrasp {

/// `text` with every ASCII control character (below 0x20, or DEL) shown as an escape ("\\n",
/// "\\x1b"), so that a diagnostic quoting user text stays on one line whatever the text holds.
inline std::string Printable(std::string_view text) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string printable;
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte >= 0x20 && byte != 0x7f) {
      printable += c;
    } else if (c == '\n') {
      printable += "\\n";
    } else {
      printable += "\\x";
      printable += kHex[byte >> 4];
      printable += kHex[byte & 0xf];
    }
  }
  return printable;
}

/// One problem found in an input: where it is and what is wrong.
struct Diagnostic {
  std::string file;
  int line = 0;    ///< 1-based; 0 = unknown (the whole file)
  int column = 0;  ///< 1-based; 0 = unknown
  std::string message;

  /// "file:line:column: error: message"; the column is omitted when 0, and line and column both
  /// when line is 0 ("file: error: message").
  std::string ToString() const {
    // Appended piece by piece: `"literal" + std::string&&` trips GCC 12's bogus -Wrestrict
    // (bug 105329) wherever this gets inlined.
    std::string located = file;
    if (line > 0) {
      located += ':';
      located += std::to_string(line);
      if (column > 0) {
        located += ':';
        located += std::to_string(column);
      }
    }
    located += ": error: ";
    located += message;
    return located;
  }

  friend bool operator==(const Diagnostic&, const Diagnostic&) = default;
};

/// Thrown by loaders of untrusted input with every problem they found (not just the first), in
/// the order found. what() is the diagnostics' ToString() joined by newlines.
class InputError : public std::runtime_error {
 public:
  /// Throws std::invalid_argument if `diagnostics` is empty: an input error must say what is wrong.
  explicit InputError(std::vector<Diagnostic> diagnostics)
      : std::runtime_error(Join(diagnostics)), diagnostics_(std::move(diagnostics)) {}

  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

 private:
  static std::string Join(const std::vector<Diagnostic>& diagnostics) {
    if (diagnostics.empty()) throw std::invalid_argument("InputError: no diagnostics given");
    std::string joined;
    for (const Diagnostic& d : diagnostics) {
      if (!joined.empty()) joined += '\n';
      joined += d.ToString();
    }
    return joined;
  }

  std::vector<Diagnostic> diagnostics_;
};

}  // namespace pushgrasp

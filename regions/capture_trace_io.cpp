#include "regions/capture_trace_io.hpp"

#include <charconv>
#include <initializer_list>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include "geometry/errors/contract.hpp"
#include "regions/capture_model_version.hpp"

namespace pushgrasp::regions {

namespace {

// The key must name every field of what a trace depends on: a field added to one of these
// structs changes its size and stops the build here, until CaptureTraceInputs writes it too
// (then update the size, and kCaptureModelVersion if old traces are wrong for the new field's
// default). BoxCaptureOptions::parallel_orientations is left out on purpose: it changes the
// schedule, not the trace (box_capture.hpp).
static_assert(sizeof(BoxCaptureOptions) == 128, "BoxCaptureOptions changed: add the field to CaptureTraceInputs");
static_assert(sizeof(SimulationOptions) == 56, "SimulationOptions changed: add the field to CaptureTraceInputs");
static_assert(sizeof(HandGeometry) == 96, "HandGeometry changed: add the field to CaptureTraceInputs");
static_assert(sizeof(PushParameterRanges) == 56, "PushParameterRanges changed: add the field to CaptureTraceInputs");
static_assert(sizeof(mechanics::RoundedSegment) == 48, "RoundedSegment changed: add the field to CaptureTraceInputs");

constexpr std::string_view kMagic = "pushgrasp capture trace";
constexpr std::size_t kMaxSamples = 1'000'000;

/// The shortest text that reads back as `value` ("-inf" for minus infinity).
std::string Number(double value) {
  char buffer[64];
  const std::to_chars_result r = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, r.ptr);
}

/// Parses all of `text` as a double; nullopt for anything else (empty, trailing text).
std::optional<double> ReadNumber(std::string_view text) {
  double value = 0;
  const std::from_chars_result r = std::from_chars(text.data(), text.data() + text.size(), value);
  if (r.ec != std::errc() || r.ptr != text.data() + text.size() || text.empty()) return std::nullopt;
  return value;
}

std::optional<long long> ReadCount(std::string_view text) {
  long long value = 0;
  const std::from_chars_result r = std::from_chars(text.data(), text.data() + text.size(), value);
  if (r.ec != std::errc() || r.ptr != text.data() + text.size() || text.empty() || value < 0) return std::nullopt;
  return value;
}

const char* ActionName(PushAction action) { return action == PushAction::kSweep ? "sweep" : "push-grasp"; }

const char* PartName(mechanics::RoundedSegment::Part part) {
  switch (part) {
    case mechanics::RoundedSegment::Part::kPalm: return "palm";
    case mechanics::RoundedSegment::Part::kFinger: return "finger";
    case mechanics::RoundedSegment::Part::kWrist: return "wrist";
    case mechanics::RoundedSegment::Part::kPusher: return "pusher";
  }
  return "unknown";
}

/// Splits `text` into lines at '\n'; the last line (after the final newline) is left out, so
/// text not ending in a newline loses its unterminated tail, which the caller detects.
std::vector<std::string_view> Lines(std::string_view text) {
  std::vector<std::string_view> lines;
  std::size_t start = 0;
  for (std::size_t at = text.find('\n'); at != std::string_view::npos; at = text.find('\n', start)) {
    lines.push_back(text.substr(start, at - start));
    start = at + 1;
  }
  return lines;
}

/// The text after "`field` " in `line`, or nullopt if the line is not that field.
std::optional<std::string_view> Field(std::string_view line, std::string_view field) {
  if (line.size() <= field.size() || line.substr(0, field.size()) != field || line[field.size()] != ' ') {
    return std::nullopt;
  }
  return line.substr(field.size() + 1);
}

/// Two numbers separated by one space.
std::optional<std::pair<double, double>> ReadPair(std::string_view text) {
  const std::size_t space = text.find(' ');
  if (space == std::string_view::npos) return std::nullopt;
  const std::optional<double> a = ReadNumber(text.substr(0, space)), b = ReadNumber(text.substr(space + 1));
  if (!a || !b) return std::nullopt;
  return std::pair{*a, *b};
}

/// Why `trace` cannot be written (and would not be read back), or empty.
std::string TraceProblem(const CaptureTrace& trace) {
  if (trace.x.empty()) return "no sample";
  if (trace.x.size() != trace.top.size()) return "x and top differ in size";
  if (trace.x.size() > kMaxSamples) return "more than " + std::to_string(kMaxSamples) + " samples";
  if (!std::isfinite(trace.theta.lo) || !std::isfinite(trace.theta.hi) || !(trace.theta.lo < trace.theta.hi)) {
    return "theta is not a finite interval lo < hi";
  }
  if (trace.simulations < 0) return "simulations is negative";
  if (trace.motion.size() != trace.x.size()) return "x and motion differ in size";
  for (std::size_t i = 0; i < trace.x.size(); ++i) {
    if (!std::isfinite(trace.x[i])) return "sample " + std::to_string(i + 1) + ": x is not finite";
    if (i > 0 && !(trace.x[i - 1] < trace.x[i])) return "sample " + std::to_string(i + 1) + ": x is not increasing";
    const double t = trace.top[i];
    if (std::isnan(t) || t == std::numeric_limits<double>::infinity()) {
      return "sample " + std::to_string(i + 1) + ": top is NaN or +inf";
    }
    const SweptMotion& m = trace.motion[i];
    if (!(m.drift_lo <= 0 && 0 <= m.drift_hi && m.theta_lo <= m.theta_hi) || !std::isfinite(m.drift_lo) ||
        !std::isfinite(m.drift_hi) || !std::isfinite(m.theta_lo) || !std::isfinite(m.theta_hi)) {
      return "sample " + std::to_string(i + 1) + ": the motion is not finite intervals with drift_lo <= 0 <= drift_hi";
    }
  }
  return {};
}

}  // namespace

std::uint64_t Fnv1a64(std::string_view bytes) {
  std::uint64_t hash = 0xcbf29ce484222325ull;
  for (const char c : bytes) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 0x100000001b3ull;
  }
  return hash;
}

std::string Hex64(std::uint64_t value) {
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string text(16, '0');
  for (int i = 15; i >= 0; --i, value >>= 4) text[static_cast<std::size_t>(i)] = kDigits[value & 0xf];
  return text;
}

std::string CaptureTraceInputs(const ObjectShape& shape, const HandGeometry& hand, double aperture,
                               const PushParameterRanges& ranges, const BoxCaptureOptions& options,
                               PushAction action) {
  const bool grasp = action == PushAction::kPushGrasp;
  const mechanics::PusherProfile profile = grasp ? hand.PushGraspProfile(aperture) : hand.SweepProfile(aperture);
  std::string s;
  // Appends in place (GCC 12 warns falsely about "literal" + std::string temporaries).
  const auto add = [&s](std::initializer_list<std::string_view> parts) {
    for (const std::string_view part : parts) s.append(part);
  };
  add({"action=", ActionName(action)});
  if (shape.kind() == ObjectShape::Kind::kBox) {
    add({" box=", Number(shape.size_x()), ",", Number(shape.size_y())});
  } else {
    add({" cylinder=", Number(shape.radius())});
  }
  // Not the pushing height: traces are planar, so it changes nothing in them.
  add({" hand=", Number(hand.palm_width), ",", Number(hand.finger_radius), ",", Number(hand.finger_length), ",",
       Number(hand.wrist_length)});
  if (grasp) add({" aperture=", Number(aperture)});
  add({" profile="});
  for (std::size_t i = 0; i < profile.parts.size(); ++i) {
    const mechanics::RoundedSegment& p = profile.parts[i];
    add({i > 0 ? ";" : "", PartName(p.part), ":", Number(p.a.x()), ",", Number(p.a.y()), ",", Number(p.b.x()), ",",
         Number(p.b.y()), ",", Number(p.radius)});
  }
  add({" strip=", Number(profile.capture_x_lo), ",", Number(profile.capture_x_hi)});
  add({" mu=", Number(ranges.mu_lo), ",", Number(ranges.mu_hi), " c=", Number(ranges.c_lo), ",", Number(ranges.c_hi),
       " cof="});
  for (std::size_t i = 0; i < ranges.cof_offsets.size(); ++i) {
    add({i > 0 ? ";" : "", Number(ranges.cof_offsets[i].x()), ",", Number(ranges.cof_offsets[i].y())});
  }
  const SimulationOptions& sim = options.simulation;
  add({" theta_step=", Number(options.theta_step), " theta_resolution=", Number(options.theta_resolution),
       " x_grid=", Number(options.x_grid), " x_resolution=", Number(options.x_resolution), " y_tolerance=",
       Number(options.y_tolerance), " max_travel_after_contact=", Number(options.max_travel_after_contact),
       " theta_margin=", options.theta_margin ? Number(*options.theta_margin) : std::string("default")});
  add({" sim=", Number(sim.step), ",", Number(sim.contact_tolerance), ",", Number(sim.max_travel), ",",
       sim.record_trajectory ? "1" : "0", ",", Number(sim.max_step), ",", Number(sim.step_error), ",",
       Number(sim.max_travel_after_contact)});
  return s;
}

std::filesystem::path TraceFileName(const std::string& inputs, const ThetaInterval& theta) {
  const std::string model = "model " + std::to_string(kCaptureModelVersion) + "\n";
  // The readable part of the folder name: the action, the shape and the aperture fields.
  std::string readable;
  for (const std::string_view field : {"action=", "box=", "cylinder=", "aperture="}) {
    const std::size_t at = inputs.find(field);
    if (at != 0 && (at == std::string::npos || inputs[at - 1] != ' ')) continue;
    const std::size_t end = inputs.find(' ', at);
    std::string value = inputs.substr(at + field.size(), end == std::string::npos ? end : end - at - field.size());
    for (char& c : value) {
      if (c == ',') c = 'x';
    }
    if (field == "box=" || field == "cylinder=") value = std::string(field.substr(0, field.size() - 1)) + "-" + value;
    if (field == "aperture=") value = "a" + value;
    readable += value + "_";
  }
  const auto nano = [](double t) { return std::to_string(std::llround(t * 1e9)); };
  return std::filesystem::path(readable + Hex64(Fnv1a64(model + inputs))) /
         ("theta_" + nano(theta.lo) + "_" + nano(theta.hi) + ".trace");
}

std::string TraceFileText(const std::string& inputs, const CaptureTrace& trace) {
  PUSHGRASP_REQUIRE(inputs.find('\n') == std::string::npos && !inputs.empty(), "inputs must be one non-empty line");
  const std::string problem = TraceProblem(trace);
  PUSHGRASP_REQUIRE(problem.empty(), "cannot store this trace: " + problem);
  std::string text;
  text += std::string(kMagic) + "\n";
  text += "model " + std::to_string(kCaptureModelVersion) + "\n";
  text += "inputs " + inputs + "\n";
  text += "theta " + Number(trace.theta.lo) + " " + Number(trace.theta.hi) + "\n";
  text += "simulations " + std::to_string(trace.simulations) + "\n";
  text += "samples " + std::to_string(trace.x.size()) + "\n";
  for (std::size_t i = 0; i < trace.x.size(); ++i) {
    const SweptMotion& m = trace.motion[i];
    text += Number(trace.x[i]) + " " + Number(trace.top[i]) + " " + Number(m.drift_lo) + " " + Number(m.drift_hi) + " " +
            Number(m.theta_lo) + " " + Number(m.theta_hi) + "\n";
  }
  text += "checksum " + Hex64(Fnv1a64(text)) + "\n";
  return text;
}

std::optional<TraceFile> ParseTraceFile(std::string_view text, std::string* problem) {
  const auto fail = [&](const std::string& why) -> std::optional<TraceFile> {
    if (problem) *problem = why;
    return std::nullopt;
  };
  if (text.empty()) return fail("empty");
  if (text.back() != '\n') return fail("truncated: no final newline");
  const std::size_t last = text.rfind('\n', text.size() - 2);
  const std::size_t body_size = last == std::string_view::npos ? 0 : last + 1;
  const std::optional<std::string_view> sum = Field(text.substr(body_size, text.size() - body_size - 1), "checksum");
  if (!sum) return fail("truncated: no checksum line");
  if (*sum != Hex64(Fnv1a64(text.substr(0, body_size)))) return fail("checksum mismatch");

  const std::vector<std::string_view> lines = Lines(text.substr(0, body_size));
  const auto at = [&](std::size_t i) { return "line " + std::to_string(i + 1) + ": "; };
  if (lines.size() < 6) return fail("truncated: " + std::to_string(lines.size()) + " lines before the checksum");
  if (lines[0] != kMagic) return fail(at(0) + "not a pushgrasp capture trace");
  TraceFile file;
  const std::optional<std::string_view> model = Field(lines[1], "model");
  const std::optional<long long> version = model ? ReadCount(*model) : std::nullopt;
  if (!version || *version > std::numeric_limits<int>::max()) return fail(at(1) + "expected 'model N'");
  file.model = static_cast<int>(*version);
  const std::optional<std::string_view> inputs = Field(lines[2], "inputs");
  if (!inputs) return fail(at(2) + "expected 'inputs ...'");
  file.inputs = std::string(*inputs);
  const std::optional<std::string_view> theta = Field(lines[3], "theta");
  const std::optional<std::pair<double, double>> ends = theta ? ReadPair(*theta) : std::nullopt;
  if (!ends) return fail(at(3) + "expected 'theta LO HI'");
  file.trace.theta = {ends->first, ends->second};
  const std::optional<std::string_view> sims = Field(lines[4], "simulations");
  const std::optional<long long> simulations = sims ? ReadCount(*sims) : std::nullopt;
  if (!simulations || *simulations > std::numeric_limits<int>::max()) return fail(at(4) + "expected 'simulations N'");
  file.trace.simulations = static_cast<int>(*simulations);
  const std::optional<std::string_view> count_text = Field(lines[5], "samples");
  const std::optional<long long> count = count_text ? ReadCount(*count_text) : std::nullopt;
  if (!count || *count > static_cast<long long>(kMaxSamples)) return fail(at(5) + "expected 'samples N'");
  if (lines.size() != 6 + static_cast<std::size_t>(*count)) {
    return fail("expected " + std::to_string(*count) + " samples, found " + std::to_string(lines.size() - 6) + " lines");
  }
  for (std::size_t i = 6; i < lines.size(); ++i) {
    // X TOP DRIFT_LO DRIFT_HI THETA_LO THETA_HI: six numbers, one space apart.
    std::vector<double> numbers;
    std::string_view rest = lines[i];
    bool ok = true;
    while (ok && numbers.size() < 6) {
      const std::size_t space = rest.find(' ');
      const std::optional<double> value = ReadNumber(rest.substr(0, space));
      ok = value.has_value() && (numbers.size() == 5) == (space == std::string_view::npos);
      if (ok) numbers.push_back(*value);
      rest = space == std::string_view::npos ? std::string_view() : rest.substr(space + 1);
    }
    if (!ok) return fail(at(i) + "expected 'X TOP DRIFT_LO DRIFT_HI THETA_LO THETA_HI'");
    file.trace.x.push_back(numbers[0]);
    file.trace.top.push_back(numbers[1]);
    file.trace.motion.push_back({numbers[2], numbers[3], numbers[4], numbers[5]});
  }
  const std::string bad = TraceProblem(file.trace);
  if (!bad.empty()) return fail(bad);
  return file;
}

}  // namespace pushgrasp::regions

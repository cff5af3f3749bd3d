#pragma once
/// Box capture traces (box_capture.hpp, CaptureTrace) as files: the canonical text of what a
/// trace depends on (its key), the file format, and its strict parser. The on-disk cache
/// (capture_library.hpp) is built on these; nothing here touches the file system.
///
/// A trace file is text, one field per line, every number in the shortest form that reads back
/// to the same double (std::to_chars), so a stored trace is bit-identical to the traced one:
///
///   pushgrasp capture trace
///   model 1                          kCaptureModelVersion when written
///   inputs <CaptureTraceInputs>      what the trace depends on, one line
///   theta <lo> <hi>                  the (representative) slice traced
///   simulations <n>                  simulations the trace took (informative)
///   samples <n>
///   <x> <top> <motion>               n lines: x increasing and finite, top finite or -inf, and
///                                    the SweptMotion as drift_lo drift_hi theta_lo theta_hi
///                                    (finite, drift_lo <= 0 <= drift_hi; 0 for push-grasps)
///   checksum <16 hex digits>         Fnv1a64 of every byte before this line
///
/// and nothing after the checksum line's newline.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

#include "regions/box_capture.hpp"

namespace pushgrasp::regions {

/// FNV-1a, 64 bits (offset basis 0xcbf29ce484222325, prime 0x100000001b3), of `bytes`: the
/// checksum of trace files and the hash naming their folders. Detects corruption, not forgery.
std::uint64_t Fnv1a64(std::string_view bytes);

/// `value` as 16 lowercase hex digits.
std::string Hex64(std::uint64_t value);

/// Every input a box trace depends on, as one line of `name=value` fields in a fixed order,
/// numbers exact (shortest round-trip form): the shape's kind and footprint sizes (not its
/// height: traces are planar), every geometric field of the hand (not its name or its list of
/// apertures, which change no trace), for push-grasps the aperture, the pusher profile the
/// simulator is given (HandGeometry::PushGraspProfile or SweepProfile: the sweep profile does
/// not depend on the aperture, so neither does a sweep's key), every range including the COF
/// offsets in order, the action and every BoxCaptureOptions field. Any shape kind (cylinders
/// give the radius; the library keys its memory cache with this too). Throws
/// std::invalid_argument as the profile functions do for an aperture the hand cannot take.
std::string CaptureTraceInputs(const ObjectShape& shape, const HandGeometry& hand, double aperture,
                               const PushParameterRanges& ranges, const BoxCaptureOptions& options,
                               PushAction action);

/// The file of the trace of `theta` for `inputs`, relative to a cache folder:
/// "<action>_<shape>[_a<aperture>]_<hash>/theta_<lo>_<hi>.trace", the hash Hex64(Fnv1a64) of the
/// model version and `inputs`, lo and hi the slice's ends in nanoradians (rounded). Readable
/// for people; the file's own fields are what a reader trusts.
std::filesystem::path TraceFileName(const std::string& inputs, const ThetaInterval& theta);

/// The text of a trace file (format above) for `trace` traced with `inputs`, at
/// kCaptureModelVersion. Throws std::invalid_argument for a trace the parser would refuse
/// (a NaN, +infinity or non-finite x, x not increasing, sizes differing, no sample) or inputs
/// holding a newline.
std::string TraceFileText(const std::string& inputs, const CaptureTrace& trace);

/// What a trace file holds.
struct TraceFile {
  int model = 0;
  std::string inputs;
  CaptureTrace trace;
};

/// Parses a trace file strictly: nullopt, with the first problem in `*problem` when non-null
/// ("checksum mismatch", "line 7: top is not a number or +inf", "truncated: no checksum line"),
/// for anything but exactly the format above. Throws nothing. Does not judge the model version
/// or the inputs: the caller compares them with what it wants.
std::optional<TraceFile> ParseTraceFile(std::string_view text, std::string* problem = nullptr);

}  // namespace pushgrasp::regions

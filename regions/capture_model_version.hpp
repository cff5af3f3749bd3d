#pragma once
/// The version of everything a traced capture region depends on besides its inputs: the pushing
/// model, the simulator and the tracer. Stored capture traces (capture_library.hpp) carry it,
/// and a trace of another version is never used: it is traced again.
///
/// CHANGE IT (increment by one) whenever a change to regions/mechanics/ (pushing model, contact
/// geometry, quasi-static solver, simulator), to BoxCapture::Trace or what it calls, or to the
/// meaning of an option can change a single traced number. Then regenerate the shipped traces
/// (scripts/precompute_captures.sh). A change that only makes tracing faster with bit-identical
/// results may keep it, once a test has shown the results identical.

namespace pushgrasp::regions {

inline constexpr int kCaptureModelVersion = 5;

}  // namespace pushgrasp::regions

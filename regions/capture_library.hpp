#pragma once
/// The capture-region library: every capture region computed once and kept, as the paper does
/// offline. A capture region depends on the object's shape, the hand, the aperture, the
/// parameter ranges and the action, never on where the object is, so one PushGraspCapture or
/// SweepCapture serves every object of that kind in every scene.
///
/// Two levels:
///  - memory: one capture object per set of inputs, for the library's life (cylinders: only
///    this; their closed form takes microseconds);
///  - disk, for box traces (40-100 s of CPU per aperture): one file per traced representative
///    slice (capture_trace_io.hpp), in a folder named by a hash of every input and
///    kCaptureModelVersion, in a writable cache folder (default DefaultCacheDir()) and then in
///    read-only folders (the shipped data/captures). Slices are traced lazily, when a query needs
///    them; a file is read when its slice is first needed.
///
/// A file is trusted only if it parses strictly, its checksum matches and its model version,
/// inputs and slice are exactly those asked for; anything else (corrupt, truncated, stale,
/// mismatched) is counted and the slice traced again, and the writable copy replaced. Writes are
/// atomic (a temporary created O_EXCL in the target's folder, then renamed), so readers in other
/// processes see a whole file or none. A folder that cannot be written only costs time: the
/// failure is counted and reported once through Options::warn. The library prints nothing.

#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "regions/capture_region.hpp"
#include "regions/mechanics/hand_profile.hpp"
#include "regions/mechanics/object_shape.hpp"
#include "regions/mechanics/parameter_ranges.hpp"
#include "regions/sweep_capture.hpp"

namespace pushgrasp::regions {

/// The default writable cache folder: $XDG_CACHE_HOME/pushgrasp if XDG_CACHE_HOME is set to an
/// absolute path, else $HOME/.cache/pushgrasp if HOME is set (non-empty), else the empty path
/// (no writable cache). Reads the environment only; creates nothing.
std::filesystem::path DefaultCacheDir();

/// What a CaptureLibrary has done so far. Counts of calls and of box slices (representative
/// slices, each looked up once per library).
struct CaptureLibraryStats {
  long long memory_hits = 0;    ///< PushGrasp / Sweep calls answered with an object already made
  long long memory_misses = 0;  ///< calls that made a new capture object
  long long disk_hits = 0;      ///< box slices read from a trusted file (writable or read-only folder)
  long long disk_misses = 0;    ///< box slices with no trusted file anywhere: traced
  long long corrupt_files = 0;  ///< files refused: unreadable, truncated, bad checksum or numbers
  long long stale_files = 0;    ///< files refused: written at another kCaptureModelVersion
  long long mismatched_files = 0;  ///< files refused: other inputs or slice than their name says
  long long writes = 0;            ///< trace files written to the writable folder
  long long write_failures = 0;    ///< trace files that could not be written (read-only, full, ...)

  /// corrupt_files + stale_files + mismatched_files.
  long long RejectedFiles() const { return corrupt_files + stale_files + mismatched_files; }
};

/// Where and how a CaptureLibrary keeps capture regions.
struct CaptureLibraryOptions {
  /// The writable cache folder (created when first written). nullopt: DefaultCacheDir();
  /// the empty path: no writable folder (nothing is written).
  std::optional<std::filesystem::path> cache_dir;
  /// Read after the writable folder misses, in order: the shipped traces. Never written.
  std::vector<std::filesystem::path> read_only_dirs;
  /// False: memory only (no folder is read or written).
  bool disk = true;
  /// Options of every capture object made (slices, tolerance, box tracing resolution).
  CaptureOptions capture;
  /// Called at most once per library for the first write failure and at most once for the
  /// first refused file, with one line saying what happened (the path and the reason); may
  /// be called from any thread, one call at a time. Empty: silent.
  std::function<void(const std::string&)> warn;
};

/// Capture objects by their inputs, made once and kept. Thread-safe: any method may be called
/// from several threads at once; a capture object is made once, and each of its slices traced
/// (or read) once, by the first thread that needs it. References returned stay valid, and the
/// objects they name unchanged, for the library's life.
class CaptureLibrary {
 public:
  using Options = CaptureLibraryOptions;

  /// Throws std::invalid_argument if options.capture.slices < 1.
  explicit CaptureLibrary(Options options = {});
  ~CaptureLibrary();
  CaptureLibrary(const CaptureLibrary&) = delete;
  CaptureLibrary& operator=(const CaptureLibrary&) = delete;

  /// The push-grasp capture of `shape` by `hand` at `aperture` under `ranges`, made on first
  /// use (PushGraspCapture's constructor: throws std::invalid_argument as it does, e.g. for an
  /// aperture the object cannot pass, and keeps nothing). Box traces go through the disk cache.
  const PushGraspCapture& PushGrasp(const ObjectShape& shape, const HandGeometry& hand, double aperture,
                                    const PushParameterRanges& ranges);
  /// The sweep capture, likewise (SweepCapture's constructor and its throws). The sweep profile
  /// does not depend on the aperture, so box sweep traces are shared between apertures on disk.
  const SweepCapture& Sweep(const ObjectShape& shape, const HandGeometry& hand, double aperture,
                            const PushParameterRanges& ranges);

  /// The counts so far (each read atomically; not one snapshot while other threads work).
  CaptureLibraryStats stats() const;
  /// The writable folder in use; empty when there is none (or Options::disk is false).
  const std::filesystem::path& cache_dir() const;
  const Options& options() const { return options_; }

  struct Shared;  ///< counters and the warning state, shared with the disk stores (internal)

 private:
  Options options_;
  std::filesystem::path cache_dir_;
  std::vector<std::filesystem::path> read_only_dirs_;  ///< options_' less the writable folder
  std::shared_ptr<Shared> shared_;
  mutable std::mutex mutex_;
  std::map<std::string, std::unique_ptr<PushGraspCapture>> push_grasps_;
  std::map<std::string, std::unique_ptr<SweepCapture>> sweeps_;
};

}  // namespace pushgrasp::regions

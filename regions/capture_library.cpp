#include "regions/capture_library.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <bit>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>
#include <utility>

#include "geometry/errors/contract.hpp"
#include "regions/box_capture.hpp"
#include "regions/capture_model_version.hpp"
#include "regions/capture_trace_io.hpp"

namespace pushgrasp::regions {

namespace fs = std::filesystem;

namespace {

/// Whether a stored trace's slice is the one asked for. A representative slice is reached from
/// several slices by a half turn or a mirror, each adding pi or negating in floating point, so
/// its ends can differ in the last bits depending on which slice asked first (the file name
/// rounds them to 1e-9 rad); ends within 1e-12 rad are the same slice.
bool SameSlice(const ThetaInterval& a, const ThetaInterval& b) {
  return std::abs(a.lo - b.lo) <= 1e-12 && std::abs(a.hi - b.hi) <= 1e-12;
}

/// Trace files are tens of kilobytes; anything much larger is not one.
constexpr std::uintmax_t kMaxTraceFileBytes = 64u << 20;

/// The whole of the regular file at `path`: nullopt with `*why` set if it is not one, is too
/// large or cannot be read; nullopt with `*why` empty if it does not exist.
std::optional<std::string> ReadTraceFile(const fs::path& path, std::string* why) {
  why->clear();
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (ec || status.type() == fs::file_type::not_found) {
    if (ec && ec != std::errc::no_such_file_or_directory && ec != std::errc::not_a_directory) *why = ec.message();
    return std::nullopt;
  }
  if (status.type() != fs::file_type::regular) {
    *why = "not a regular file";
    return std::nullopt;
  }
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec || size > kMaxTraceFileBytes) {
    *why = ec ? ec.message() : "larger than " + std::to_string(kMaxTraceFileBytes) + " bytes";
    return std::nullopt;
  }
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in && !in.eof()) {
    *why = "cannot be read";
    return std::nullopt;
  }
  return text.str();
}

/// Writes `text` to `target` atomically: a temporary in the same folder, created with O_EXCL
/// (never someone else's file), written and closed with every call checked, then renamed over
/// the target. Creates missing folders. Empty on success, else the reason; never leaves the
/// temporary behind.
std::string WriteAtomically(const fs::path& target, const std::string& text) {
  static std::atomic<unsigned long> counter{0};
  std::error_code ec;
  fs::create_directories(target.parent_path(), ec);
  if (ec) return "cannot create " + target.parent_path().string() + ": " + ec.message();
  fs::path temporary;
  int fd = -1;
  for (int attempt = 0; attempt < 100 && fd < 0; ++attempt) {
    temporary = target;
    temporary += ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter.fetch_add(1));
    fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    if (fd < 0 && errno != EEXIST) return "cannot create " + temporary.string() + ": " + std::strerror(errno);
  }
  if (fd < 0) return "cannot create a temporary next to " + target.string();
  std::string error;
  for (std::size_t done = 0; done < text.size() && error.empty();) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      error = "cannot write " + temporary.string() + ": " + (n < 0 ? std::strerror(errno) : "wrote nothing");
    } else {
      done += static_cast<std::size_t>(n);
    }
  }
  if (::close(fd) != 0 && error.empty()) error = "cannot close " + temporary.string() + ": " + std::strerror(errno);
  if (error.empty() && ::rename(temporary.c_str(), target.c_str()) != 0) {
    error = "cannot rename " + temporary.string() + " to " + target.string() + ": " + std::strerror(errno);
  }
  if (!error.empty()) ::unlink(temporary.c_str());
  return error;
}

}  // namespace

struct CaptureLibrary::Shared {
  std::atomic<long long> memory_hits{0}, memory_misses{0}, disk_hits{0}, disk_misses{0};
  std::atomic<long long> corrupt{0}, stale{0}, mismatched{0}, writes{0}, write_failures{0};
  std::function<void(const std::string&)> warn;
  std::mutex warn_mutex;
  bool warned_write = false, warned_read = false;

  void Warn(bool& warned, const std::string& message) {
    const std::lock_guard<std::mutex> lock(warn_mutex);
    if (warned || !warn) return;
    warned = true;
    warn(message);
  }
};

namespace {

/// The disk store of one set of inputs: the writable folder first, then the read-only ones.
class DiskTraceStore final : public CaptureTraceStore {
 public:
  DiskTraceStore(std::string inputs, fs::path writable, std::vector<fs::path> read_only,
                 std::shared_ptr<CaptureLibrary::Shared> shared)
      : inputs_(std::move(inputs)), writable_(std::move(writable)), read_only_(std::move(read_only)),
        shared_(std::move(shared)) {}

  std::optional<CaptureTrace> Load(const ThetaInterval& theta) const override {
    const fs::path name = TraceFileName(inputs_, theta);
    bool repair = false;  // the writable folder holds a refused file: replace it
    std::vector<fs::path> folders;
    if (!writable_.empty()) folders.push_back(writable_);
    folders.insert(folders.end(), read_only_.begin(), read_only_.end());
    for (std::size_t i = 0; i < folders.size(); ++i) {
      const fs::path path = folders[i] / name;
      std::string why;
      const std::optional<std::string> text = ReadTraceFile(path, &why);
      std::optional<TraceFile> file;
      std::atomic<long long>* refused = &shared_->corrupt;
      if (text) {
        file = ParseTraceFile(*text, &why);
        if (file && file->model != kCaptureModelVersion) {
          why = "model version " + std::to_string(file->model) + ", not " + std::to_string(kCaptureModelVersion);
          refused = &shared_->stale;
          file.reset();
        } else if (file && (file->inputs != inputs_ || !SameSlice(file->trace.theta, theta))) {
          why = file->inputs != inputs_ ? "other inputs" : "another slice";
          refused = &shared_->mismatched;
          file.reset();
        } else if (file) {
          file->trace.theta = theta;  // the slice asked for, to the last bit
        }
      } else if (why.empty()) {
        continue;  // no file here
      }
      if (file) {
        shared_->disk_hits.fetch_add(1);
        if (repair) Write(file->trace);
        return std::move(file->trace);
      }
      refused->fetch_add(1);
      shared_->Warn(shared_->warned_read, "capture cache: ignored " + path.string() + " (" + why + "); traced again");
      if (i == 0 && !writable_.empty()) repair = true;
    }
    shared_->disk_misses.fetch_add(1);
    return std::nullopt;
  }

  void Save(const CaptureTrace& trace) const override { Write(trace); }

 private:
  void Write(const CaptureTrace& trace) const {
    if (writable_.empty()) return;
    const fs::path path = writable_ / TraceFileName(inputs_, trace.theta);
    const std::string error = WriteAtomically(path, TraceFileText(inputs_, trace));
    if (error.empty()) {
      shared_->writes.fetch_add(1);
      return;
    }
    shared_->write_failures.fetch_add(1);
    shared_->Warn(shared_->warned_write,
                  "capture cache: " + error + "; traces are kept in memory only (computed again next time)");
  }

  std::string inputs_;
  fs::path writable_;
  std::vector<fs::path> read_only_;
  std::shared_ptr<CaptureLibrary::Shared> shared_;
};

/// The memory key: the disk key's inputs and the aperture asked for (a sweep's inputs leave it
/// out, but its regions report it). The library's CaptureOptions are the same for every key.
std::string MemoryKey(const ObjectShape& shape, const HandGeometry& hand, double aperture,
                      const PushParameterRanges& ranges, const CaptureOptions& options, PushAction action) {
  const BoxCaptureOptions box = options.box ? *options.box : BoxCaptureOptions{};
  return CaptureTraceInputs(shape, hand, aperture, ranges, box, action) +
         " asked_aperture=" + Hex64(std::bit_cast<std::uint64_t>(aperture));
}

}  // namespace

fs::path DefaultCacheDir() {
  const char* xdg = std::getenv("XDG_CACHE_HOME");
  if (xdg != nullptr && xdg[0] == '/') return fs::path(xdg) / "pushgrasp";
  const char* home = std::getenv("HOME");
  if (home != nullptr && home[0] != '\0') return fs::path(home) / ".cache" / "pushgrasp";
  return {};
}

CaptureLibrary::CaptureLibrary(Options options) : options_(std::move(options)), shared_(std::make_shared<Shared>()) {
  PUSHGRASP_REQUIRE(options_.capture.slices >= 1, "capture slices must be >= 1, got " +
                                                      std::to_string(options_.capture.slices));
  shared_->warn = options_.warn;
  if (!options_.disk) return;
  cache_dir_ = options_.cache_dir ? *options_.cache_dir : DefaultCacheDir();
  // A read-only folder that is the writable one is read as the writable one, once.
  const auto same = [](const fs::path& a, const fs::path& b) {
    std::error_code ec;
    return !a.empty() && !b.empty() && fs::weakly_canonical(a, ec) == fs::weakly_canonical(b, ec) && !ec;
  };
  for (const fs::path& dir : options_.read_only_dirs) {
    if (!same(dir, cache_dir_)) read_only_dirs_.push_back(dir);
  }
}

CaptureLibrary::~CaptureLibrary() = default;

const fs::path& CaptureLibrary::cache_dir() const { return cache_dir_; }

const PushGraspCapture& CaptureLibrary::PushGrasp(const ObjectShape& shape, const HandGeometry& hand, double aperture,
                                                  const PushParameterRanges& ranges) {
  const std::string key = MemoryKey(shape, hand, aperture, ranges, options_.capture, PushAction::kPushGrasp);
  const std::lock_guard<std::mutex> lock(mutex_);
  if (const auto found = push_grasps_.find(key); found != push_grasps_.end()) {
    shared_->memory_hits.fetch_add(1);
    return *found->second;
  }
  std::shared_ptr<const CaptureTraceStore> store;
  if (options_.disk && shape.kind() == ObjectShape::Kind::kBox) {
    const BoxCaptureOptions box = options_.capture.box ? *options_.capture.box : BoxCaptureOptions{};
    store = std::make_shared<DiskTraceStore>(CaptureTraceInputs(shape, hand, aperture, ranges, box, PushAction::kPushGrasp),
                                             cache_dir_, read_only_dirs_, shared_);
  }
  auto made = std::make_unique<PushGraspCapture>(shape, hand, aperture, ranges, options_.capture, std::move(store));
  shared_->memory_misses.fetch_add(1);
  return *push_grasps_.emplace(key, std::move(made)).first->second;
}

const SweepCapture& CaptureLibrary::Sweep(const ObjectShape& shape, const HandGeometry& hand, double aperture,
                                          const PushParameterRanges& ranges) {
  const std::string key = MemoryKey(shape, hand, aperture, ranges, options_.capture, PushAction::kSweep);
  const std::lock_guard<std::mutex> lock(mutex_);
  if (const auto found = sweeps_.find(key); found != sweeps_.end()) {
    shared_->memory_hits.fetch_add(1);
    return *found->second;
  }
  std::shared_ptr<const CaptureTraceStore> store;
  if (options_.disk && shape.kind() == ObjectShape::Kind::kBox) {
    const BoxCaptureOptions box = options_.capture.box ? *options_.capture.box : BoxCaptureOptions{};
    store = std::make_shared<DiskTraceStore>(CaptureTraceInputs(shape, hand, aperture, ranges, box, PushAction::kSweep),
                                             cache_dir_, read_only_dirs_, shared_);
  }
  auto made = std::make_unique<SweepCapture>(shape, hand, aperture, ranges, options_.capture, std::move(store));
  shared_->memory_misses.fetch_add(1);
  return *sweeps_.emplace(key, std::move(made)).first->second;
}

CaptureLibraryStats CaptureLibrary::stats() const {
  const Shared& s = *shared_;
  return {.memory_hits = s.memory_hits.load(),
          .memory_misses = s.memory_misses.load(),
          .disk_hits = s.disk_hits.load(),
          .disk_misses = s.disk_misses.load(),
          .corrupt_files = s.corrupt.load(),
          .stale_files = s.stale.load(),
          .mismatched_files = s.mismatched.load(),
          .writes = s.writes.load(),
          .write_failures = s.write_failures.load()};
}

}  // namespace pushgrasp::regions

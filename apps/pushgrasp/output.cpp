#include "apps/pushgrasp/output.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <system_error>
#include <utility>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace pushgrasp::apps {

namespace fs = std::filesystem;

std::string Fixed(double value, int digits) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", digits, value);
  return text;
}

std::string General(double value) {
  char text[64];
  std::snprintf(text, sizeof text, "%.4g", value);
  return text;
}

std::string Count(int n, const std::string& noun) { return std::to_string(n) + " " + noun + (n == 1 ? "" : "s"); }

Json RingJson(const geometry::Ring2d& ring) {
  Json points = Json::array();
  for (const geometry::Vec2& p : ring) points.push_back({p.x(), p.y()});
  return points;
}

Json PolygonsJson(const geometry::PolygonSet& set) {
  Json polygons = Json::array();
  for (const geometry::PolygonWithHoles2d& polygon : set.ToDoubles()) {
    Json holes = Json::array();
    for (const geometry::Ring2d& hole : polygon.holes) holes.push_back(RingJson(hole));
    polygons.push_back({{"outer", RingJson(polygon.outer)}, {"holes", std::move(holes)}});
  }
  return polygons;
}

Json SlicedJson(const regions::SlicedRegion& region, const char* bound) {
  Json slices = Json::array();
  for (const regions::Slice& slice : region.slices()) {
    slices.push_back({{"theta", {slice.theta.lo, slice.theta.hi}}, {"polygons", PolygonsJson(slice.xy)}});
  }
  return {{"bound", bound}, {"slices", std::move(slices)}};
}

namespace {

/// Throws std::logic_error naming the first non-finite number in `json` ("slices[0].area").
void RequireFiniteNumbers(const Json& json, const std::string& where) {
  if (json.is_number_float()) {
    const double value = json.get<double>();
    if (!std::isfinite(value)) {
      throw std::logic_error("JSON output: '" + (where.empty() ? std::string("(top)") : where) + "' is " +
                             (std::isnan(value) ? "nan" : value > 0 ? "inf" : "-inf") +
                             ", not a number JSON can hold (a bug: valid input must never reach this)");
    }
  } else if (json.is_object()) {
    for (const auto& [key, value] : json.items()) RequireFiniteNumbers(value, where.empty() ? key : where + "." + key);
  } else if (json.is_array()) {
    for (std::size_t i = 0; i < json.size(); ++i) RequireFiniteNumbers(json[i], where + "[" + std::to_string(i) + "]");
  }
}

}  // namespace

std::string JsonFileText(const Json& json) {
  RequireFiniteNumbers(json, "");
  return json.dump(1, ' ', false, Json::error_handler_t::replace) + "\n";
}

namespace {

/// Symbolic links followed before giving up (Linux's own limit).
constexpr int kMaxSymlinkHops = 40;
/// Temporaries tried next to a file before giving up: PATH.tmp, PATH.tmp.1, ...
constexpr int kMaxTemporaryNames = 100;

std::string Quoted(const fs::path& path) { return "'" + path.string() + "'"; }

/// What a file that is not a regular one is, for messages.
std::string KindOf(fs::file_type type) {
  switch (type) {
    case fs::file_type::directory: return "a directory";
    case fs::file_type::fifo: return "a FIFO";
    case fs::file_type::socket: return "a socket";
    case fs::file_type::block:
    case fs::file_type::character: return "a device";
    default: return "a special file";
  }
}

/// The file the output `option` (for messages; may be empty) at `path` writes: the path or,
/// through symbolic links, their final target. Throws UsageError unless that is a regular file
/// or does not exist yet (then it is created). Never opens anything, so a FIFO cannot block.
fs::path OutputTarget(const std::string& option, const std::string& path) {
  const std::string prefix = option.empty() ? "" : option + ": ";
  const fs::path named(path);
  const std::string name = named.filename().string();
  if (name.empty() || name == "." || name == "..") {
    throw UsageError(prefix + Quoted(named) + " names a directory, not a file");
  }
  fs::path target = named;
  for (int hops = 0;; ++hops) {
    std::error_code error;
    const fs::file_status status = fs::symlink_status(target, error);
    // Missing (even under a missing parent) or not inspectable: writing creates it or says why not.
    if (error || status.type() == fs::file_type::regular) return target;
    if (status.type() != fs::file_type::symlink) {
      throw UsageError(prefix + Quoted(named) + (target == named ? " is " : " links to " + Quoted(target) + ", ") +
                       KindOf(status.type()) + ", not a regular file (outputs are only written to regular files)");
    }
    if (hops == kMaxSymlinkHops) throw UsageError(prefix + Quoted(named) + ": too many levels of symbolic links");
    const fs::path link = fs::read_symlink(target, error);
    if (error) throw UsageError(prefix + "cannot read the link " + Quoted(target) + ": " + error.message());
    target = link.is_absolute() ? link : target.parent_path() / link;
  }
}

bool SameFile(const fs::path& a, const fs::path& b) {
  if (fs::absolute(a).lexically_normal() == fs::absolute(b).lexically_normal()) return true;
  std::error_code error;
  return fs::equivalent(a, b, error);  // false (with an error) unless both exist
}

/// Writes all of `contents` to `fd` and closes it; returns the errno of the first failure, or 0.
int WriteAndClose(int fd, const std::string& contents) {
  const char* data = contents.data();
  std::size_t left = contents.size();
  int failure = 0;
  while (left > 0) {
    const ssize_t written = ::write(fd, data, left);
    if (written < 0) {
      if (errno == EINTR) continue;
      failure = errno;
      break;
    }
    data += written;
    left -= static_cast<std::size_t>(written);
  }
  // Some file systems (NFS, quotas) report a failed write only when the file is closed.
  if (::close(fd) != 0 && failure == 0 && errno != EINTR) failure = errno;
  return failure;
}

/// Creates a new temporary next to `target` (never an existing file: O_EXCL, which also refuses
/// links and FIFOs), with the target's permissions if it exists. Returns the descriptor.
int CreateTemporary(const fs::path& target, std::string& tmp) {
  struct stat existing {};
  const bool replacing = ::stat(target.c_str(), &existing) == 0;
  for (int n = 0; n < kMaxTemporaryNames; ++n) {
    tmp = target.string() + ".tmp";
    if (n > 0) tmp.append(".").append(std::to_string(n));
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0) {
      if (replacing) ::fchmod(fd, existing.st_mode & 07777);
      return fd;
    }
    if (errno != EEXIST) {
      throw OutputError("cannot write " + Quoted(target) + ": cannot create " + Quoted(tmp) + ": " +
                        std::strerror(errno));
    }
  }
  throw OutputError("cannot write " + Quoted(target) + ": " + Quoted(tmp) + " and the names before it exist");
}

}  // namespace

void CheckOutputPaths(const std::vector<OutputPath>& outputs) {
  std::string options;
  bool any_empty = false;
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    options += (i == 0 ? "" : i + 1 == outputs.size() ? " and " : ", ") + outputs[i].option;
    any_empty = any_empty || outputs[i].path.empty();
  }
  if (any_empty) throw UsageError(options + (outputs.size() == 1 ? " needs" : " need") + " a file name");
  std::vector<fs::path> targets;
  for (const OutputPath& output : outputs) targets.push_back(OutputTarget(output.option, output.path));
  for (std::size_t j = 0; j < outputs.size(); ++j) {
    for (std::size_t i = 0; i < j; ++i) {
      if (SameFile(targets[i], targets[j])) {
        throw UsageError(outputs[i].option + " and " + outputs[j].option + " name the same file '" +
                         outputs[i].path + "'");
      }
    }
  }
}

void WriteFilesAtomically(const std::vector<OutputFile>& files) {
  // The targets again, as the files may have changed since CheckOutputPaths.
  std::vector<fs::path> targets;
  for (const OutputFile& output : files) targets.push_back(OutputTarget("", output.path));
  std::vector<std::string> temporaries;
  const auto discard = [&] {
    for (const std::string& tmp : temporaries) ::unlink(tmp.c_str());
  };
  for (std::size_t i = 0; i < files.size(); ++i) {
    const fs::path parent = targets[i].parent_path();
    std::error_code error;
    if (!parent.empty()) fs::create_directories(parent, error);
    if (error) {
      discard();
      throw OutputError("cannot create directory '" + parent.string() + "': " + error.message());
    }
    std::string tmp;
    int fd = -1;
    try {
      fd = CreateTemporary(targets[i], tmp);
    } catch (const OutputError&) {
      discard();
      throw;
    }
    temporaries.push_back(tmp);
    if (const int failure = WriteAndClose(fd, files[i].contents)) {
      discard();
      throw OutputError("cannot write " + Quoted(files[i].path) + ": " + std::strerror(failure));
    }
  }
  for (std::size_t i = 0; i < files.size(); ++i) {
    if (::rename(temporaries[i].c_str(), targets[i].c_str()) != 0) {
      const int failure = errno;
      discard();
      throw OutputError("cannot rename '" + temporaries[i] + "' to " + Quoted(targets[i]) + ": " +
                        std::strerror(failure));
    }
  }
}

void PrintWritten(const std::vector<OutputFile>& files, std::ostream& out) {
  for (const OutputFile& file : files) out << "wrote " << file.path << "\n";
}

}  // namespace pushgrasp::apps

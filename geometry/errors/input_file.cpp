#include "geometry/errors/input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "geometry/errors/diagnostics.hpp"

namespace pushgrasp {

namespace {

std::string KindOf(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

std::string MebibytesText(std::size_t bytes) {
  const std::size_t mib = (bytes + (std::size_t{1} << 20) - 1) >> 20;
  return std::to_string(mib) + " MiB";
}

/// Closes the descriptor on every path out.
class Descriptor {
 public:
  explicit Descriptor(int fd) : fd_(fd) {}
  ~Descriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  int get() const { return fd_; }

 private:
  int fd_;
};

[[noreturn]] void Fail(const std::string& path, const std::string& message) {
  throw InputError({Diagnostic{path, 0, 0, message}});
}

/// Opens `path` without blocking and checks that it is a regular file within the limit.
int OpenChecked(const std::string& path, const std::string& what, std::size_t max_bytes) {
  if (path.empty()) Fail(path, "the " + what + " name is empty");
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY);
  if (fd < 0) {
    const int code = errno;
    Fail(path, "cannot open the " + what + ": " + std::strerror(code));
  }
  struct stat status {};
  if (::fstat(fd, &status) != 0) {
    const int code = errno;
    ::close(fd);
    Fail(path, "cannot read the " + what + ": " + std::strerror(code));
  }
  if (!S_ISREG(status.st_mode)) {
    ::close(fd);
    Fail(path, "cannot read the " + what + ": it is " + KindOf(status.st_mode));
  }
  if (static_cast<unsigned long long>(status.st_size) > max_bytes) {
    ::close(fd);
    Fail(path, "the " + what + " is larger than " + MebibytesText(max_bytes));
  }
  return fd;
}

}  // namespace

std::string ReadInputFile(const std::string& path, const std::string& what, std::size_t max_bytes) {
  const Descriptor fd(OpenChecked(path, what, max_bytes));
  std::string text;
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd.get(), buffer, sizeof buffer);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int code = errno;
      Fail(path, "cannot read the " + what + ": " + std::strerror(code));
    }
    if (n == 0) break;
    text.append(buffer, static_cast<std::size_t>(n));
    // The file may have grown since fstat (a log being written): the limit holds for what is read.
    if (text.size() > max_bytes) Fail(path, "the " + what + " is larger than " + MebibytesText(max_bytes));
  }
  return text;
}

void CheckInputFile(const std::string& path, const std::string& what, std::size_t max_bytes) {
  const Descriptor fd(OpenChecked(path, what, max_bytes));
}

}  // namespace pushgrasp

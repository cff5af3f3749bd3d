#pragma once
// Files that are not files, for the loaders' tests (issue 10, item 10): a scratch folder, FIFOs in
// it, and a watchdog, so that a loader that blocks on a FIFO makes its test fail instead of hang.

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <string>
#include <thread>
#include <utility>

namespace pushgrasp::testing {

/// A fresh folder under the test's temporary directory, removed at the end.
class ScratchFolder {
 public:
  explicit ScratchFolder(const std::string& name)
      : path_(std::filesystem::path(::testing::TempDir()) / (name + "_" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchFolder() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ScratchFolder(const ScratchFolder&) = delete;
  ScratchFolder& operator=(const ScratchFolder&) = delete;

  const std::filesystem::path& path() const { return path_; }
  /// Writes `text` to the file `name` in the folder and returns its path.
  std::string Write(const std::string& name, const std::string& text) const {
    std::ofstream(path_ / name, std::ios::binary) << text;
    return (path_ / name).string();
  }

 private:
  std::filesystem::path path_;
};

/// A FIFO at `path` while it lives. If something opens it for reading and blocks (nobody writes),
/// the watchdog opens the writing end after `patience`, so the reader sees an empty file and the
/// test fails on its expectations instead of hanging.
class Fifo {
 public:
  explicit Fifo(std::string path, std::chrono::seconds patience = std::chrono::seconds(10)) : path_(std::move(path)) {
    if (::mkfifo(path_.c_str(), 0600) != 0) ADD_FAILURE() << "mkfifo " << path_ << " failed";
    watchdog_ = std::thread([this, patience] {
      std::unique_lock<std::mutex> lock(mutex_);
      if (done_.wait_for(lock, patience, [this] { return finished_; })) return;
      const int fd = ::open(path_.c_str(), O_WRONLY | O_NONBLOCK);  // fails (ENXIO) if nobody reads
      if (fd >= 0) ::close(fd);
    });
  }
  ~Fifo() {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      finished_ = true;
    }
    done_.notify_one();
    watchdog_.join();
    ::unlink(path_.c_str());
  }
  Fifo(const Fifo&) = delete;
  Fifo& operator=(const Fifo&) = delete;

  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::mutex mutex_;
  std::condition_variable done_;
  bool finished_ = false;
  std::thread watchdog_;
};

/// How long `load()` took, in seconds (refusing a FIFO or a device must take no time).
template <class Load>
double SecondsTaken(Load load) {
  const auto start = std::chrono::steady_clock::now();
  load();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace pushgrasp::testing

// The capture-region library: memory hits return the same object; box traces written by one
// library are read by the next without simulating; corrupt, truncated, stale and mismatched
// files are refused, counted, traced again and replaced; an unwritable folder costs only time;
// shipped traces (data/captures) equal fresh ones and are read without simulating. The trace
// file format round-trips exactly and its parser refuses every damaged file.

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "regions/box_capture.hpp"
#include "regions/capture_library.hpp"
#include "regions/capture_model_version.hpp"
#include "regions/capture_trace_io.hpp"
#include "support/hand.hpp"

namespace pushgrasp::regions {
namespace {

namespace fs = std::filesystem;

HandGeometry Hand() { return testing::BarrettLikeHand(); }

/// A small box: cheap to trace.
const ObjectShape kBox = ObjectShape::Box(0.06, 0.04, 0.1);
const ObjectShape kCan = ObjectShape::Cylinder(0.033, 0.12);
constexpr double kAperture = 0.12;
constexpr double kDistance = 0.1;
/// Inside the first of 6 slices ([-pi, -2pi/3]); the symmetries of the box and the push-grasp
/// profile (a half turn, the mirror) map the 6 onto two representative slices, this one and
/// kOtherSlice's ([-2pi/3, -pi/3]).
const ThetaInterval kOneSlice{-2.5, -2.5};
const ThetaInterval kOtherSlice{-1.5, -1.5};

/// Coarse tracing and 6 slices: these tests are about storage, not accuracy.
CaptureOptions Coarse() {
  auto box = std::make_shared<BoxCaptureOptions>();
  box->theta_step = M_PI / 18;
  box->theta_resolution = M_PI / 36;
  box->x_grid = 0.02;
  box->x_resolution = 4e-3;
  box->y_tolerance = 1e-2;
  CaptureOptions options;
  options.slices = 6;
  options.box = box;
  return options;
}

/// A fresh folder for one test, removed after it (made writable again first).
class TemporaryFolder {
 public:
  TemporaryFolder() {
    static std::atomic<int> counter{0};
    const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = fs::temp_directory_path() / ("pushgrasp_capture_library_" + std::string(info->name()) + "_" +
                                         std::to_string(::getpid()) + "_" + std::to_string(counter++));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TemporaryFolder() {
    std::error_code ec;
    fs::permissions(path_, fs::perms::owner_all, fs::perm_options::add, ec);
    fs::remove_all(path_, ec);
  }
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

CaptureLibrary::Options DiskOptions(const fs::path& cache, std::vector<fs::path> read_only = {}) {
  CaptureLibrary::Options options;
  options.cache_dir = cache;
  options.read_only_dirs = std::move(read_only);
  options.capture = Coarse();
  return options;
}

/// Every trace file under `folder`.
std::vector<fs::path> TraceFiles(const fs::path& folder) {
  std::vector<fs::path> files;
  if (!fs::exists(folder)) return files;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(folder)) {
    if (e.is_regular_file() && e.path().extension() == ".trace") files.push_back(e.path());
  }
  return files;
}

std::string ReadText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

void WriteText(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
}

/// `text` with its checksum line recomputed (a file damaged on purpose, but consistently).
std::string Resealed(const std::string& text) {
  const std::size_t at = text.rfind("checksum ");
  const std::string body = text.substr(0, at);
  return body + "checksum " + Hex64(Fnv1a64(body)) + "\n";
}

/// The measure of C(a, d) on kOneSlice, and the simulations that took, from `library`.
struct Answer {
  double measure = 0;
  long long simulations = 0;
};
Answer PushGraspOnOneSlice(CaptureLibrary& library) {
  const PushGraspCapture& capture =
      library.PushGrasp(kBox, Hand(), kAperture, PushParameterRanges::Defaults(kBox));
  return {capture.RegionOver(kDistance, kOneSlice).region.Measure(), capture.Simulations()};
}

/// The answer without any cache: what every cached answer must equal.
double Uncached() {
  CaptureLibrary::Options options;
  options.disk = false;
  options.capture = Coarse();
  CaptureLibrary library(options);
  return PushGraspOnOneSlice(library).measure;
}

TEST(CaptureLibraryTest, MemoryHitReturnsTheSameObject) {
  CaptureLibrary::Options options;
  options.disk = false;
  options.capture = Coarse();
  CaptureLibrary library(options);
  const PushParameterRanges ranges = PushParameterRanges::Defaults(kCan);
  const PushGraspCapture& first = library.PushGrasp(kCan, Hand(), 0.16, ranges);
  const PushGraspCapture& again = library.PushGrasp(kCan, Hand(), 0.16, ranges);
  EXPECT_EQ(&first, &again);
  EXPECT_NE(&first, &library.PushGrasp(kCan, Hand(), 0.18, ranges)) << "another aperture is another region";
  PushParameterRanges other = ranges;
  other.mu_hi = 0.5;
  EXPECT_NE(&first, &library.PushGrasp(kCan, Hand(), 0.16, other)) << "other ranges are another region";
  const SweepCapture& sweep = library.Sweep(kCan, Hand(), 0.16, ranges);
  EXPECT_EQ(&sweep, &library.Sweep(kCan, Hand(), 0.16, ranges));
  const CaptureLibraryStats stats = library.stats();
  EXPECT_EQ(stats.memory_misses, 4);
  EXPECT_EQ(stats.memory_hits, 2);
  EXPECT_EQ(stats.writes + stats.disk_hits + stats.disk_misses, 0) << "cylinders never touch the disk";
}

TEST(CaptureLibraryTest, BadApertureThrowsAndKeepsNothing) {
  CaptureLibrary::Options options;
  options.disk = false;
  CaptureLibrary library(options);
  const ObjectShape wide = ObjectShape::Box(0.2, 0.15, 0.25);
  EXPECT_THROW(library.PushGrasp(wide, Hand(), 0.12, PushParameterRanges::Defaults(wide)), std::invalid_argument);
  EXPECT_EQ(library.stats().memory_misses, 0);
}

TEST(CaptureLibraryTest, ConcurrentRequestsShareOneObject) {
  CaptureLibrary::Options options;
  options.disk = false;
  options.capture = Coarse();
  CaptureLibrary library(options);
  std::vector<const PushGraspCapture*> seen(6);
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < seen.size(); ++i) {
    threads.emplace_back(
        [&, i] { seen[i] = &library.PushGrasp(kBox, Hand(), kAperture, PushParameterRanges::Defaults(kBox)); });
  }
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(std::set<const PushGraspCapture*>(seen.begin(), seen.end()).size(), 1u);
  EXPECT_EQ(library.stats().memory_misses, 1);
  EXPECT_EQ(library.stats().memory_hits, 5);
}

TEST(CaptureLibraryTest, DiskMissThenHitInAFreshLibrary) {
  const TemporaryFolder cache;
  Answer traced;
  {
    CaptureLibrary library(DiskOptions(cache.path()));
    traced = PushGraspOnOneSlice(library);
    EXPECT_GT(traced.simulations, 0);
    EXPECT_EQ(library.stats().disk_misses, 1) << "one representative slice asked for";
    EXPECT_EQ(library.stats().writes, 1);
    EXPECT_EQ(library.stats().disk_hits, 0);
  }
  ASSERT_EQ(TraceFiles(cache.path()).size(), 1u);
  CaptureLibrary fresh(DiskOptions(cache.path()));
  const Answer read = PushGraspOnOneSlice(fresh);
  EXPECT_EQ(read.simulations, 0) << "read from disk, not traced";
  EXPECT_EQ(read.measure, traced.measure) << "the stored trace is the traced one, exactly";
  EXPECT_EQ(read.measure, Uncached());
  EXPECT_EQ(fresh.stats().disk_hits, 1);
  EXPECT_EQ(fresh.stats().disk_misses, 0);
  EXPECT_EQ(fresh.stats().writes, 0);
}

TEST(CaptureLibraryTest, SweepTracesAreStoredAndSharedBetweenApertures) {
  const TemporaryFolder cache;
  const PushParameterRanges ranges = PushParameterRanges::Defaults(kBox);
  double measure = 0;
  {
    CaptureLibrary library(DiskOptions(cache.path()));
    const SweepCapture& sweep = library.Sweep(kBox, Hand(), 0.12, ranges);
    measure = sweep.RegionOver(0.1, kOneSlice).region.Measure();
    EXPECT_GT(sweep.Simulations(), 0);
  }
  CaptureLibrary fresh(DiskOptions(cache.path()));
  // The sweep profile does not depend on the aperture: another aperture reads the same traces.
  const SweepCapture& sweep = fresh.Sweep(kBox, Hand(), 0.20, ranges);
  EXPECT_EQ(sweep.RegionOver(0.1, kOneSlice).region.Measure(), measure);
  EXPECT_EQ(sweep.Simulations(), 0);
  EXPECT_EQ(fresh.stats().disk_hits, 1);
}

/// Writes the one-slice trace into `cache`, damages its file with `damage`, and checks that a
/// fresh library refuses it (counted by `counted`), traces again with the right answer and
/// replaces the file, so that the next library reads it.
void ExpectRefusedAndRepaired(const std::function<void(const fs::path&)>& damage,
                              long long CaptureLibraryStats::*counted, const std::string& what) {
  SCOPED_TRACE(what);
  const TemporaryFolder cache;
  {
    CaptureLibrary library(DiskOptions(cache.path()));
    PushGraspOnOneSlice(library);
  }
  const std::vector<fs::path> files = TraceFiles(cache.path());
  ASSERT_EQ(files.size(), 1u);
  damage(files.front());
  std::vector<std::string> warnings;
  CaptureLibrary::Options options = DiskOptions(cache.path());
  options.warn = [&](const std::string& line) { warnings.push_back(line); };
  CaptureLibrary library(options);
  const Answer answer = PushGraspOnOneSlice(library);
  EXPECT_GT(answer.simulations, 0) << "traced again";
  EXPECT_EQ(answer.measure, Uncached());
  const CaptureLibraryStats stats = library.stats();
  EXPECT_EQ(stats.*counted, 1);
  EXPECT_EQ(stats.RejectedFiles(), 1);
  EXPECT_EQ(stats.disk_hits, 0);
  EXPECT_EQ(stats.writes, 1) << "the refused file is replaced";
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings.front().find(files.front().string()), std::string::npos) << warnings.front();
  CaptureLibrary after(DiskOptions(cache.path()));
  EXPECT_EQ(PushGraspOnOneSlice(after).simulations, 0) << "the replaced file is read";
  EXPECT_EQ(after.stats().RejectedFiles(), 0);
}

TEST(CaptureLibraryTest, CorruptFilesAreDetectedCountedAndRecomputed) {
  const auto corrupt = &CaptureLibraryStats::corrupt_files;
  ExpectRefusedAndRepaired(
      [](const fs::path& f) {
        std::string text = ReadText(f);
        text[text.size() / 2] ^= 0x01;
        WriteText(f, text);
      },
      corrupt, "one bit flipped in the middle");
  ExpectRefusedAndRepaired(
      [](const fs::path& f) {
        const std::string text = ReadText(f);
        WriteText(f, text.substr(0, text.size() * 2 / 3));
      },
      corrupt, "truncated");
  ExpectRefusedAndRepaired([](const fs::path& f) { WriteText(f, ""); }, corrupt, "empty");
  ExpectRefusedAndRepaired([](const fs::path& f) { WriteText(f, ReadText(f) + "extra\n"); }, corrupt,
                           "text after the checksum");
  ExpectRefusedAndRepaired(
      [](const fs::path& f) {
        // A top value replaced by NaN, with a checksum that matches: the numbers are checked.
        std::string text = ReadText(f);
        const std::size_t samples = text.find("\n", text.find("samples ")) + 1;
        const std::size_t space = text.find(' ', samples), end = text.find('\n', samples);
        text.replace(space + 1, end - space - 1, "nan");
        WriteText(f, Resealed(text));
      },
      corrupt, "a NaN top");
}

TEST(CaptureLibraryTest, AFolderInAFilesPlaceIsRefusedAndCostsOnlyTime) {
  const TemporaryFolder cache;
  {
    CaptureLibrary library(DiskOptions(cache.path()));
    PushGraspOnOneSlice(library);
  }
  const fs::path file = TraceFiles(cache.path()).front();
  fs::remove(file);
  fs::create_directory(file);
  CaptureLibrary library(DiskOptions(cache.path()));
  const Answer answer = PushGraspOnOneSlice(library);
  EXPECT_GT(answer.simulations, 0);
  EXPECT_EQ(answer.measure, Uncached());
  EXPECT_EQ(library.stats().corrupt_files, 1);
  EXPECT_EQ(library.stats().write_failures, 1) << "a file cannot be renamed over a folder";
}

TEST(CaptureLibraryTest, OtherModelVersionOrInputsAreRecomputed) {
  ExpectRefusedAndRepaired(
      [](const fs::path& f) {
        std::string text = ReadText(f);
        const std::string model = "model " + std::to_string(kCaptureModelVersion) + "\n";
        text.replace(text.find(model), model.size(), "model " + std::to_string(kCaptureModelVersion + 1) + "\n");
        WriteText(f, Resealed(text));
      },
      &CaptureLibraryStats::stale_files, "another model version");
  ExpectRefusedAndRepaired(
      [](const fs::path& f) {
        std::string text = ReadText(f);
        text.replace(text.find("mu=0,1"), 6, "mu=0,2");
        WriteText(f, Resealed(text));
      },
      &CaptureLibraryStats::mismatched_files, "other inputs");
}

TEST(CaptureLibraryTest, UnwritableFolderOnlyCostsTime) {
  const TemporaryFolder root;
  fs::path cache = root.path() / "cache";
  fs::create_directory(cache);
  if (::geteuid() == 0) {
    // root writes through chmod 0555: a folder path under a regular file cannot be created.
    WriteText(root.path() / "file", "x");
    cache = root.path() / "file" / "cache";
  } else {
    fs::permissions(cache, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read |
                               fs::perms::group_exec | fs::perms::others_read | fs::perms::others_exec);
  }
  int warnings = 0;
  CaptureLibrary::Options options = DiskOptions(cache);
  options.warn = [&](const std::string&) { ++warnings; };
  CaptureLibrary library(options);
  const PushGraspCapture& capture = library.PushGrasp(kBox, Hand(), kAperture, PushParameterRanges::Defaults(kBox));
  EXPECT_EQ(capture.RegionOver(kDistance, kOneSlice).region.Measure(), Uncached());
  capture.Region(kDistance);  // every slice: two representative slices, two failed writes
  const CaptureLibraryStats stats = library.stats();
  EXPECT_EQ(stats.write_failures, 2);
  EXPECT_EQ(stats.writes, 0);
  EXPECT_EQ(warnings, 1) << "warned once";
  EXPECT_TRUE(TraceFiles(cache).empty());
  EXPECT_TRUE(::geteuid() == 0 || fs::is_empty(cache)) << "no temporary left behind";
}

TEST(CaptureLibraryTest, ReadOnlyFoldersAreReadAfterTheWritableOneAndNeverWritten) {
  const TemporaryFolder shipped, cache;
  {
    CaptureLibrary library(DiskOptions(shipped.path()));
    PushGraspOnOneSlice(library);
  }
  const std::string before = ReadText(TraceFiles(shipped.path()).front());
  CaptureLibrary library(DiskOptions(cache.path(), {shipped.path()}));
  const Answer answer = PushGraspOnOneSlice(library);
  EXPECT_EQ(answer.simulations, 0);
  EXPECT_EQ(answer.measure, Uncached());
  EXPECT_EQ(library.stats().disk_hits, 1);
  EXPECT_TRUE(TraceFiles(cache.path()).empty()) << "a read-only hit is not copied";
  EXPECT_EQ(ReadText(TraceFiles(shipped.path()).front()), before);
  // A slice the read-only folder lacks is traced and written to the writable one only.
  library.PushGrasp(kBox, Hand(), kAperture, PushParameterRanges::Defaults(kBox)).RegionOver(kDistance, kOtherSlice);
  EXPECT_EQ(TraceFiles(cache.path()).size(), 1u);
  EXPECT_EQ(TraceFiles(shipped.path()).size(), 1u);
}

TEST(CaptureLibraryTest, DefaultCacheDirFollowsXdgThenHome) {
  const char* xdg = std::getenv("XDG_CACHE_HOME");
  const char* home = std::getenv("HOME");
  const std::string saved_xdg = xdg ? xdg : "", saved_home = home ? home : "";
  ::setenv("XDG_CACHE_HOME", "/x/cache", 1);
  ::setenv("HOME", "/h", 1);
  EXPECT_EQ(DefaultCacheDir(), fs::path("/x/cache/pushgrasp"));
  ::setenv("XDG_CACHE_HOME", "relative", 1);
  EXPECT_EQ(DefaultCacheDir(), fs::path("/h/.cache/pushgrasp")) << "a relative XDG_CACHE_HOME is ignored";
  ::unsetenv("XDG_CACHE_HOME");
  EXPECT_EQ(DefaultCacheDir(), fs::path("/h/.cache/pushgrasp"));
  ::unsetenv("HOME");
  EXPECT_EQ(DefaultCacheDir(), fs::path());
  xdg ? ::setenv("XDG_CACHE_HOME", saved_xdg.c_str(), 1) : ::unsetenv("XDG_CACHE_HOME");
  home ? ::setenv("HOME", saved_home.c_str(), 1) : ::unsetenv("HOME");
}

// ---------------------------------------------------------------------------------------------
// The file format and the key.

CaptureTrace SampleTrace() {
  return {{-0.3, 0.1}, {-0.12, 0.0, 0.12, 1.0 / 3}, {-std::numeric_limits<double>::infinity(), 0.1 + 0.2, -1e-300, 5e-324}, 42,
          {{0, 0, 0, 0}, {-0.1 - 0.2, 1e-3, 0.25, 0.5}, {0, 0, -1e-300, 0.1}, {-5e-324, 0, 0, 0}}};
}

TEST(CaptureTraceIoTest, Fnv1aMatchesTheReferenceValues) {
  EXPECT_EQ(Fnv1a64(""), 0xcbf29ce484222325ull);
  EXPECT_EQ(Fnv1a64("a"), 0xaf63dc4c8601ec8cull);
  EXPECT_EQ(Fnv1a64("foobar"), 0x85944171f73967e8ull);
  EXPECT_EQ(Hex64(0xaf63dc4c8601ec8cull), "af63dc4c8601ec8c");
}

TEST(CaptureTraceIoTest, TraceFilesRoundTripExactly) {
  const CaptureTrace trace = SampleTrace();
  std::string problem;
  const std::optional<TraceFile> file = ParseTraceFile(TraceFileText("inputs here", trace), &problem);
  ASSERT_TRUE(file) << problem;
  EXPECT_EQ(file->model, kCaptureModelVersion);
  EXPECT_EQ(file->inputs, "inputs here");
  EXPECT_EQ(file->trace.theta, trace.theta);
  EXPECT_EQ(file->trace.x, trace.x);
  EXPECT_EQ(file->trace.top, trace.top) << "bit-identical, -inf included";
  EXPECT_EQ(file->trace.simulations, 42);
  ASSERT_EQ(file->trace.motion.size(), trace.motion.size());
  for (std::size_t i = 0; i < trace.motion.size(); ++i) {
    const SweptMotion &a = file->trace.motion[i], &b = trace.motion[i];
    EXPECT_EQ(std::vector<double>({a.drift_lo, a.drift_hi, a.theta_lo, a.theta_hi}),
              std::vector<double>({b.drift_lo, b.drift_hi, b.theta_lo, b.theta_hi}))
        << "sample " << i;
  }
}

TEST(CaptureTraceIoTest, ParserRefusesEveryDamagedFile) {
  const std::string good = TraceFileText("in", SampleTrace());
  std::vector<std::pair<std::string, std::string>> bad = {
      {"", "empty"},
      {good.substr(0, good.size() - 1), "no final newline"},
      {good.substr(0, good.rfind("checksum")), "no checksum line"},
  };
  for (std::size_t i = 0; i + 1 < good.size(); ++i) {
    std::string flipped = good;
    flipped[i] ^= 0x20;
    bad.push_back({flipped, "byte " + std::to_string(i) + " flipped"});
  }
  for (std::size_t n = 0; n < good.size(); ++n) bad.push_back({good.substr(0, n), "cut to " + std::to_string(n)});
  const auto resealed_with = [&](const std::string& from, const std::string& to) {
    std::string text = good;
    text.replace(text.find(from), from.size(), to);
    return Resealed(text);
  };
  bad.push_back({resealed_with("samples 4", "samples 5"), "sample count too large"});
  bad.push_back({resealed_with("samples 4", "samples 3"), "sample count too small"});
  bad.push_back({resealed_with("-0.12 -inf", "-0.12 inf"), "+inf top"});
  bad.push_back({resealed_with("-0.12 -inf", "nan -inf"), "NaN x"});
  bad.push_back({resealed_with("-0.12 -inf", "0.5 -inf"), "x not increasing"});
  bad.push_back({resealed_with("-0.12 -inf", "-0.12  -inf"), "two spaces"});
  bad.push_back({resealed_with("-0.12 -inf", "-0.12 -inf x"), "trailing text"});
  bad.push_back({resealed_with("theta -0.3 0.1", "theta 0.1 -0.3"), "empty slice"});
  bad.push_back({resealed_with("0 0.30000000000000004 -0.30000000000000004 0.001", "0 0.30000000000000004 0.1 0.001"),
                 "drift_lo above 0"});
  bad.push_back({resealed_with("-0.30000000000000004 0.001 0.25 0.5", "-0.30000000000000004 0.001 0.5 0.25"),
                 "theta interval reversed"});
  bad.push_back({resealed_with("-0.30000000000000004 0.001 0.25 0.5", "-0.30000000000000004 0.001 0.25 inf"),
                 "infinite theta"});
  bad.push_back({resealed_with("-0.30000000000000004 0.001 0.25 0.5", "-0.30000000000000004 0.001 0.25"),
                 "five numbers"});
  bad.push_back({resealed_with("-0.30000000000000004 0.001 0.25 0.5", "-0.30000000000000004 0.001 0.25 0.5 1"),
                 "seven numbers"});
  bad.push_back({resealed_with("pushgrasp capture trace", "pushgrasp capture trac"), "magic"});
  for (const auto& [text, what] : bad) EXPECT_FALSE(ParseTraceFile(text)) << what;
  EXPECT_TRUE(ParseTraceFile(Resealed(good))) << "resealing alone keeps a file good";
}

TEST(CaptureTraceIoTest, TheKeyNamesEveryInputButTheHeight) {
  const PushParameterRanges ranges = PushParameterRanges::Defaults(kBox);
  const BoxCaptureOptions options;
  const std::string base = CaptureTraceInputs(kBox, Hand(), kAperture, ranges, options, PushAction::kPushGrasp);
  std::set<std::string> keys = {base};
  const auto differs = [&](const std::string& key, const std::string& what) {
    EXPECT_TRUE(keys.insert(key).second) << what << " does not change the key";
  };
  differs(CaptureTraceInputs(ObjectShape::Box(0.06, 0.041, 0.1), Hand(), kAperture, ranges, options,
                             PushAction::kPushGrasp),
          "size_y");
  differs(CaptureTraceInputs(kBox, Hand(), kAperture + 1e-9, ranges, options, PushAction::kPushGrasp), "aperture");
  differs(CaptureTraceInputs(kBox, Hand(), kAperture, ranges, options, PushAction::kSweep), "action");
  for (double HandGeometry::*field : {&HandGeometry::palm_width, &HandGeometry::finger_radius,
                                      &HandGeometry::finger_length, &HandGeometry::wrist_length}) {
    HandGeometry hand = Hand();
    hand.*field *= 1.001;
    differs(CaptureTraceInputs(kBox, hand, kAperture, ranges, options, PushAction::kPushGrasp), "a hand field");
  }
  for (double PushParameterRanges::*field : {&PushParameterRanges::mu_lo, &PushParameterRanges::mu_hi,
                                             &PushParameterRanges::c_lo, &PushParameterRanges::c_hi}) {
    PushParameterRanges r = ranges;
    r.*field = r.*field * 0.999 + 1e-6;
    differs(CaptureTraceInputs(kBox, Hand(), kAperture, r, options, PushAction::kPushGrasp), "a range");
  }
  PushParameterRanges cof = ranges;
  cof.cof_offsets.push_back(Vec2(0.001, 0));
  differs(CaptureTraceInputs(kBox, Hand(), kAperture, cof, options, PushAction::kPushGrasp), "a COF offset");
  for (double BoxCaptureOptions::*field :
       {&BoxCaptureOptions::theta_step, &BoxCaptureOptions::theta_resolution, &BoxCaptureOptions::x_grid,
        &BoxCaptureOptions::x_resolution, &BoxCaptureOptions::y_tolerance, &BoxCaptureOptions::max_travel_after_contact}) {
    BoxCaptureOptions o = options;
    o.*field *= 0.5;
    differs(CaptureTraceInputs(kBox, Hand(), kAperture, ranges, o, PushAction::kPushGrasp), "a tracing option");
  }
  BoxCaptureOptions o = options;
  o.theta_margin = 1e-4;
  differs(CaptureTraceInputs(kBox, Hand(), kAperture, ranges, o, PushAction::kPushGrasp), "theta_margin");
  for (double SimulationOptions::*field :
       {&SimulationOptions::step, &SimulationOptions::contact_tolerance, &SimulationOptions::max_travel,
        &SimulationOptions::max_step, &SimulationOptions::step_error, &SimulationOptions::max_travel_after_contact}) {
    BoxCaptureOptions s = options;
    s.simulation.*field = std::isfinite(s.simulation.*field) ? s.simulation.*field * 0.5 : 0.3;
    differs(CaptureTraceInputs(kBox, Hand(), kAperture, ranges, s, PushAction::kPushGrasp), "a simulation option");
  }
  BoxCaptureOptions record = options;
  record.simulation.record_trajectory = !record.simulation.record_trajectory;
  differs(CaptureTraceInputs(kBox, Hand(), kAperture, ranges, record, PushAction::kPushGrasp), "record_trajectory");
  // The object's height changes no trace (traces are planar), and neither do the hand's name
  // and pushing height.
  HandGeometry renamed = Hand();
  renamed.name = "other";
  renamed.pushing_height *= 2;
  EXPECT_EQ(CaptureTraceInputs(ObjectShape::Box(0.06, 0.04, 0.5), renamed, kAperture, ranges, options,
                               PushAction::kPushGrasp),
            base);
  // Different keys, different file names.
  std::set<fs::path> names;
  for (const std::string& key : keys) names.insert(TraceFileName(key, {0, 0.1}));
  EXPECT_EQ(names.size(), keys.size());
}

// ---------------------------------------------------------------------------------------------
// The shipped traces (data/captures, scripts/precompute_captures.sh).

const fs::path kShipped = fs::path(PUSHGRASP_SOURCE_DATA_DIR) / "captures";
/// What the shipped data holds at least: the juice box of data/scenes/tabletop.yaml.
const ObjectShape kJuiceBox = ObjectShape::Box(0.10, 0.06, 0.20);
constexpr double kShippedAperture = 0.16;
/// Its ranges there: the scene's friction [0.1, 0.6] (options.mu), the shape's default c.
PushParameterRanges ShippedRanges() {
  PushParameterRanges ranges = PushParameterRanges::Defaults(kJuiceBox);
  ranges.mu_lo = 0.1;
  ranges.mu_hi = 0.6;
  return ranges;
}

std::string ShippedInputs(PushAction action) {
  return CaptureTraceInputs(kJuiceBox, Hand(), kShippedAperture, ShippedRanges(),
                            BoxCaptureOptions{}, action);
}

/// The shipped file of `action` with the fewest simulations (the cheapest to trace again).
std::optional<TraceFile> CheapestShipped(PushAction action, fs::path* path) {
  const fs::path folder = kShipped / TraceFileName(ShippedInputs(action), {0, 1}).parent_path();
  std::optional<TraceFile> best;
  for (const fs::path& file : TraceFiles(folder)) {
    std::optional<TraceFile> parsed = ParseTraceFile(ReadText(file));
    if (parsed && (!best || parsed->trace.simulations < best->trace.simulations)) {
      best = std::move(parsed);
      *path = file;
    }
  }
  return best;
}

TEST(ShippedCapturesTest, AShippedSliceEqualsAFreshTrace) {
  for (const PushAction action : {PushAction::kPushGrasp, PushAction::kSweep}) {
    fs::path path;
    const std::optional<TraceFile> shipped = CheapestShipped(action, &path);
    ASSERT_TRUE(shipped) << "no shipped trace of the juice box; run scripts/precompute_captures.sh";
    SCOPED_TRACE(path.string());
    EXPECT_EQ(shipped->model, kCaptureModelVersion) << "stale: run scripts/precompute_captures.sh";
    EXPECT_EQ(shipped->inputs, ShippedInputs(action));
    EXPECT_EQ(path.filename(), TraceFileName(shipped->inputs, shipped->trace.theta).filename());
    const BoxCapture capture(kJuiceBox, Hand(), kShippedAperture, ShippedRanges(), {},
                             action);
    const CaptureTrace fresh = capture.Trace(shipped->trace.theta);
    EXPECT_EQ(fresh.x, shipped->trace.x);
    EXPECT_EQ(fresh.top, shipped->trace.top);
    // Not the simulation count: an upper bound that depends on the schedule (parallel
    // orientations count every grid line of an uncaptured sample).
  }
}

TEST(ShippedCapturesTest, AFreshLibraryReadsEveryShippedSliceWithoutSimulating) {
  const TemporaryFolder cache;
  CaptureLibrary::Options options;
  options.cache_dir = cache.path();
  options.read_only_dirs = {kShipped};
  CaptureLibrary library(options);
  const PushParameterRanges ranges = ShippedRanges();
  const PushGraspCapture& grasp = library.PushGrasp(kJuiceBox, Hand(), kShippedAperture, ranges);
  EXPECT_FALSE(grasp.Region(0.1).region.IsEmpty());
  EXPECT_EQ(grasp.Simulations(), 0);
  const SweepCapture& sweep = library.Sweep(kJuiceBox, Hand(), kShippedAperture, ranges);
  EXPECT_FALSE(sweep.Region(0.1).region.IsEmpty());
  EXPECT_EQ(sweep.Simulations(), 0);
  EXPECT_EQ(library.stats().disk_misses, 0);
  EXPECT_EQ(library.stats().disk_hits, 9 + 18) << "9 push-grasp and 18 sweep representative slices";
  EXPECT_TRUE(TraceFiles(cache.path()).empty());
}

}  // namespace
}  // namespace pushgrasp::regions

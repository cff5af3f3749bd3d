// Output files (apps/pushgrasp/output.hpp): only regular files are written, symbolic links are
// written through to their targets, every write failure is an OutputError with its reason, and
// JSON never holds a non-finite number (issue 10, items 4 and 9). Files that cannot live in git
// (FIFOs, sockets, devices, a full disk) are made here.

#include "apps/pushgrasp/output.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include "apps/pushgrasp/cli.hpp"

namespace pushgrasp::apps {
namespace {

namespace fs = std::filesystem;

std::string ReadText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

class OutputTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("pushgrasp_output_test_" + std::string(info->name()) + "_" +
                                        std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  /// The UsageError CheckOutputPaths throws for --json at `path` ("" if none).
  static std::string Refusal(const fs::path& path) {
    try {
      CheckOutputPaths({{"--json", path.string()}});
    } catch (const UsageError& e) {
      return e.what();
    }
    return "";
  }
  fs::path Fifo(const std::string& name) const {
    const fs::path path = dir_ / name;
    EXPECT_EQ(::mkfifo(path.c_str(), 0644), 0);
    return path;
  }
  /// A listening Unix socket at dir_/name (closed in the destructor of the test).
  fs::path Socket(const std::string& name) {
    const fs::path path = dir_ / name;
    socket_ = ::socket(AF_UNIX, SOCK_STREAM, 0);
    sockaddr_un address{};
    address.sun_family = AF_UNIX;
    EXPECT_LT(path.string().size(), sizeof address.sun_path);
    path.string().copy(address.sun_path, sizeof address.sun_path - 1);
    EXPECT_EQ(::bind(socket_, reinterpret_cast<const sockaddr*>(&address), sizeof address), 0);
    return path;
  }
  std::vector<std::string> Listing() const {
    std::vector<std::string> names;
    for (const fs::directory_entry& entry : fs::recursive_directory_iterator(dir_)) {
      names.push_back(entry.path().lexically_relative(dir_).string());
    }
    std::sort(names.begin(), names.end());
    return names;
  }
  ~OutputTest() override {
    if (socket_ >= 0) ::close(socket_);
  }

  fs::path dir_;
  int socket_ = -1;
};

TEST_F(OutputTest, JsonWithANonFiniteNumberIsAnInternalErrorNamingTheField) {
  EXPECT_EQ(JsonFileText(Json{{"a", 1.5}, {"b", {1, 2}}}), "{\n \"a\": 1.5,\n \"b\": [\n  1,\n  2\n ]\n}\n");
  const auto error_of = [](const Json& json) {
    try {
      JsonFileText(json);
    } catch (const std::logic_error& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  EXPECT_EQ(error_of(Json{{"tolerance", INFINITY}}).rfind("JSON output: 'tolerance' is inf", 0), 0u);
  EXPECT_EQ(error_of(Json{{"slices", {{{"area", 1.0}}, {{"area", NAN}}}}}).rfind("JSON output: 'slices[1].area' is nan", 0),
            0u);
  EXPECT_EQ(error_of(Json::array({0.0, -INFINITY})).rfind("JSON output: '[1]' is -inf", 0), 0u);
  EXPECT_EQ(error_of(Json(NAN)).rfind("JSON output: '(top)' is nan", 0), 0u);
}

TEST_F(OutputTest, OnlyRegularFilesOrNewNamesAreAccepted) {
  EXPECT_EQ(Refusal(dir_ / "new.json"), "");
  EXPECT_EQ(Refusal(dir_ / "missing/dir/new.json"), "");
  std::ofstream(dir_ / "old.json") << "old";
  EXPECT_EQ(Refusal(dir_ / "old.json"), "");

  const fs::path fifo = Fifo("fifo");
  EXPECT_EQ(Refusal(fifo), "--json: '" + fifo.string() +
                               "' is a FIFO, not a regular file (outputs are only written to regular files)");
  const fs::path socket = Socket("socket");
  EXPECT_EQ(Refusal(socket), "--json: '" + socket.string() +
                                 "' is a socket, not a regular file (outputs are only written to regular files)");
  EXPECT_EQ(Refusal("/dev/null"), "--json: '/dev/null' is a device, not a regular file (outputs are only written to "
                                  "regular files)");
  EXPECT_EQ(Refusal(dir_), "--json: '" + dir_.string() +
                               "' is a directory, not a regular file (outputs are only written to regular files)");
  EXPECT_EQ(Refusal(dir_.string() + "/"), "--json: '" + dir_.string() + "/' names a directory, not a file");
  EXPECT_EQ(Refusal(dir_ / ".."), "--json: '" + (dir_ / "..").string() + "' names a directory, not a file");
  // Each is left as it was.
  EXPECT_TRUE(fs::is_fifo(fifo));
  EXPECT_TRUE(fs::is_socket(socket));
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
}

TEST_F(OutputTest, SymbolicLinksAreFollowedToATargetThatMustBeARegularFileOrNew) {
  std::ofstream(dir_ / "target.json") << "old";
  fs::create_symlink("target.json", dir_ / "link.json");
  fs::create_symlink("link.json", dir_ / "chain.json");
  fs::create_symlink("nowhere.json", dir_ / "dangling.json");
  EXPECT_EQ(Refusal(dir_ / "link.json"), "");
  EXPECT_EQ(Refusal(dir_ / "chain.json"), "");
  EXPECT_EQ(Refusal(dir_ / "dangling.json"), "");

  const fs::path fifo = Fifo("fifo");
  fs::create_symlink(fifo, dir_ / "to_fifo.json");
  EXPECT_EQ(Refusal(dir_ / "to_fifo.json"), "--json: '" + (dir_ / "to_fifo.json").string() + "' links to '" +
                                                fifo.string() +
                                                "', a FIFO, not a regular file (outputs are only written to regular files)");
  fs::create_symlink("/dev/null", dir_ / "to_null.json");
  EXPECT_NE(Refusal(dir_ / "to_null.json").find("links to '/dev/null', a device"), std::string::npos);
  fs::create_symlink(dir_, dir_ / "to_dir.json");
  EXPECT_NE(Refusal(dir_ / "to_dir.json").find("a directory"), std::string::npos);
  fs::create_symlink("loop_b", dir_ / "loop_a");
  fs::create_symlink("loop_a", dir_ / "loop_b");
  EXPECT_EQ(Refusal(dir_ / "loop_a"), "--json: '" + (dir_ / "loop_a").string() + "': too many levels of symbolic links");
  // Two names for one file.
  try {
    CheckOutputPaths({{"--svg", (dir_ / "chain.json").string()}, {"--json", (dir_ / "target.json").string()}});
    ADD_FAILURE() << "accepted";
  } catch (const UsageError& e) {
    EXPECT_EQ(std::string(e.what()), "--svg and --json name the same file '" + (dir_ / "chain.json").string() + "'");
  }
}

TEST_F(OutputTest, WritingThroughALinkReplacesItsTargetAndKeepsTheLink) {
  fs::create_directories(dir_ / "real");
  std::ofstream(dir_ / "real/target.json") << "old";
  fs::permissions(dir_ / "real/target.json", fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  fs::create_symlink("real/target.json", dir_ / "link.json");
  fs::create_symlink("link.json", dir_ / "chain.json");
  fs::create_symlink("real/new.svg", dir_ / "dangling.svg");
  WriteFilesAtomically({{(dir_ / "chain.json").string(), "new"}, {(dir_ / "dangling.svg").string(), "<svg/>"}});
  EXPECT_TRUE(fs::is_symlink(dir_ / "chain.json"));
  EXPECT_TRUE(fs::is_symlink(dir_ / "link.json"));
  EXPECT_TRUE(fs::is_symlink(dir_ / "dangling.svg"));
  EXPECT_EQ(ReadText(dir_ / "real/target.json"), "new");
  EXPECT_EQ(ReadText(dir_ / "real/new.svg"), "<svg/>");
  // The replaced file keeps its permissions.
  EXPECT_EQ(fs::status(dir_ / "real/target.json").permissions(),
            fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  EXPECT_EQ(Listing(), (std::vector<std::string>{"chain.json", "dangling.svg", "link.json", "real", "real/new.svg",
                                                 "real/target.json"}));
}

TEST_F(OutputTest, AStaleTemporaryIsNeitherOpenedNorReplaced) {
  // A FIFO where the temporary would go: opening it for writing would block.
  const fs::path fifo = Fifo("out.json.tmp");
  WriteFilesAtomically({{(dir_ / "out.json").string(), "{}\n"}});
  EXPECT_EQ(ReadText(dir_ / "out.json"), "{}\n");
  EXPECT_TRUE(fs::is_fifo(fifo));
  EXPECT_EQ(Listing(), (std::vector<std::string>{"out.json", "out.json.tmp"}));
}

/// Files larger than `bytes` cannot be written while it lives (RLIMIT_FSIZE: write() fails with
/// EFBIG, as it fails with ENOSPC on a full disk, once the limit is reached).
class FileSizeLimit {
 public:
  explicit FileSizeLimit(rlim_t bytes) {
    ::getrlimit(RLIMIT_FSIZE, &previous_);
    previous_handler_ = std::signal(SIGXFSZ, SIG_IGN);
    rlimit limit = previous_;
    limit.rlim_cur = bytes;
    ::setrlimit(RLIMIT_FSIZE, &limit);
  }
  ~FileSizeLimit() {
    ::setrlimit(RLIMIT_FSIZE, &previous_);
    std::signal(SIGXFSZ, previous_handler_);
  }
  FileSizeLimit(const FileSizeLimit&) = delete;
  FileSizeLimit& operator=(const FileSizeLimit&) = delete;

 private:
  rlimit previous_{};
  void (*previous_handler_)(int) = nullptr;
};

TEST_F(OutputTest, AFailedWriteIsAnOutputErrorWithItsReasonAndWritesNothing) {
  const std::string small(100, 'a'), large(100000, 'b');
  std::ofstream(dir_ / "old.svg") << "old";
  try {
    const FileSizeLimit limit(4096);
    WriteFilesAtomically({{(dir_ / "old.svg").string(), small}, {(dir_ / "new.json").string(), large}});
    ADD_FAILURE() << "a write past the limit succeeded";
  } catch (const OutputError& e) {
    EXPECT_EQ(std::string(e.what()), "cannot write '" + (dir_ / "new.json").string() + "': File too large");
  }
  // Neither file is written, the old one is intact, and no temporary is left.
  EXPECT_EQ(Listing(), std::vector<std::string>{"old.svg"});
  EXPECT_EQ(ReadText(dir_ / "old.svg"), "old");
}

TEST_F(OutputTest, AFailedWriteThroughTheCommandLineIsExit1WithTheReason) {
  const fs::path svg = dir_ / "r.svg", json = dir_ / "r.json";
  std::ostringstream out, err;
  int code = 0;
  {
    const FileSizeLimit limit(4096);  // the region report's SVG and JSON are larger
    code = RunPushgrasp({"regions", std::string(PUSHGRASP_SOURCE_DATA_DIR) + "/scenes/tabletop.yaml", "--svg",
                         svg.string(), "--json", json.string()},
                        out, err);
  }
  EXPECT_EQ(code, kExitFailure);
  EXPECT_EQ(err.str(), "pushgrasp: error: cannot write '" + svg.string() + "': File too large\n");
  EXPECT_TRUE(Listing().empty());
}

TEST_F(OutputTest, TheCommandLineRefusesSpecialFilesBeforeAnyWork) {
  const fs::path fifo = Fifo("fifo.svg");
  const fs::path socket = Socket("socket.json");
  fs::create_symlink(fifo, dir_ / "link.svg");
  const std::string scene = std::string(PUSHGRASP_SOURCE_DATA_DIR) + "/scenes/tabletop.yaml";
  const std::string hand = std::string(PUSHGRASP_SOURCE_DATA_DIR) + "/hands/barrett.yaml";
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{"regions", scene, "--svg", fifo.string(), "--json", (dir_ / "r.json").string()},
       "pushgrasp: error: --svg: '" + fifo.string() +
           "' is a FIFO, not a regular file (outputs are only written to regular files)\n"},
      {{"capture", "--hand", hand, "--cylinder", "0.033", "--aperture", "0.16", "--distance", "0.1", "--json",
        socket.string(), "--svg", (dir_ / "c.svg").string()},
       "pushgrasp: error: --json: '" + socket.string() +
           "' is a socket, not a regular file (outputs are only written to regular files)\n"},
      {{"regions", scene, "--svg", (dir_ / "link.svg").string(), "--json", dir_.string()},
       "pushgrasp: error: --svg: '" + (dir_ / "link.svg").string() + "' links to '" + fifo.string() +
           "', a FIFO, not a regular file (outputs are only written to regular files)\n"},
  };
  for (const auto& [args, message] : cases) {
    std::ostringstream out, err;
    EXPECT_EQ(RunPushgrasp(args, out, err), kExitBadInput) << message;
    EXPECT_EQ(err.str(), message);
    EXPECT_EQ(out.str(), "");
  }
  EXPECT_TRUE(fs::is_fifo(fifo));
  EXPECT_TRUE(fs::is_socket(socket));
  EXPECT_TRUE(fs::is_symlink(dir_ / "link.svg"));
  EXPECT_EQ(Listing(), (std::vector<std::string>{"fifo.svg", "link.svg", "socket.json"}));
}

}  // namespace
}  // namespace pushgrasp::apps

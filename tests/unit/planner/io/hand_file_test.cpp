#include "planner/io/hand_file.hpp"
#include "support/diagnostics.hpp"
#include "unit/planner/io/special_files.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace pushgrasp::planner {
namespace {

namespace fs = std::filesystem;

fs::path DataDir() {
  const char* env = std::getenv("PUSHGRASP_DATA_DIR");
  return env != nullptr ? fs::path(env) : fs::path(PUSHGRASP_SOURCE_DATA_DIR);
}

std::string ReadText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// A valid hand; the bad-input cases below edit it. Lines and columns in the expectations refer
/// to it (values start at column 7, 13, 16, 16, 15, 17 and 12; the apertures at 13, 19, 25).
constexpr const char* kBase =
    "name: test_hand\n"                  // 1
    "palm_width: 0.28\n"                 // 2
    "finger_radius: 0.012\n"             // 3
    "finger_length: 0.09\n"              // 4
    "wrist_length: 0.12\n"               // 5
    "pushing_height: 0.03\n"             // 6
    "apertures: [0.08, 0.10, 0.12]\n";   // 7

/// kBase with the single occurrence of `from` replaced by `to`.
using testing::Joined;

std::string Edited(const std::string& from, const std::string& to) {
  return testing::EditedOnce(kBase, from, to, "hand");
}

/// The diagnostics ParseHand reports for `text` (empty if it loads).
std::vector<Diagnostic> Problems(const std::string& text) {
  return testing::DiagnosticsOf([&] { ParseHand(text, "hand.yaml"); });
}


TEST(LoadHand, BarrettHand) {
  const mechanics::HandGeometry hand = LoadHand((DataDir() / "hands/barrett.yaml").string());
  EXPECT_EQ(hand.name, "barrett_like");
  EXPECT_DOUBLE_EQ(hand.palm_width, 0.28);
  EXPECT_DOUBLE_EQ(hand.finger_radius, 0.012);
  EXPECT_DOUBLE_EQ(hand.finger_length, 0.09);
  EXPECT_DOUBLE_EQ(hand.wrist_length, 0.12);
  EXPECT_DOUBLE_EQ(hand.pushing_height, 0.06);
  ASSERT_EQ(hand.apertures.size(), 9u);
  for (std::size_t i = 0; i < hand.apertures.size(); ++i) {
    EXPECT_DOUBLE_EQ(hand.apertures[i], 0.08 + 0.02 * static_cast<double>(i)) << i;
  }
  EXPECT_NO_THROW(hand.Validate());
  for (const double aperture : hand.apertures) EXPECT_TRUE(hand.PushGraspProfile(aperture).Captures()) << aperture;
  // Issue 14, item 2: the sweeping surface runs from the fingertip to the wrist end and not
  // beyond it (its round stayed a radius past the wrist end before).
  for (const double aperture : hand.apertures) {
    const mechanics::PusherProfile sweep = hand.SweepProfile(aperture);
    double x_lo = INFINITY, x_hi = -INFINITY;
    for (const mechanics::RoundedSegment& part : sweep.parts) {
      x_lo = std::min({x_lo, part.a.x() - part.radius, part.b.x() - part.radius});
      x_hi = std::max({x_hi, part.a.x() + part.radius, part.b.x() + part.radius});
    }
    EXPECT_NEAR(x_hi, hand.wrist_length, 1e-12) << aperture;
    EXPECT_NEAR(x_lo, -hand.finger_length, 1e-12) << aperture;
    EXPECT_FALSE(sweep.Captures());
  }
}

TEST(ParseHand, BaseHandLoads) {
  const mechanics::HandGeometry hand = ParseHand(kBase, "hand.yaml");
  EXPECT_EQ(hand.name, "test_hand");
  EXPECT_DOUBLE_EQ(hand.palm_width, 0.28);
  EXPECT_EQ(hand.apertures, (std::vector<double>{0.08, 0.10, 0.12}));
  // One aperture is enough; comments and block sequences are fine.
  const mechanics::HandGeometry one = ParseHand(Edited("[0.08, 0.10, 0.12]", "# one\n  - 0.1"), "hand.yaml");
  EXPECT_EQ(one.apertures, std::vector<double>{0.1});
}

TEST(LoadHand, UnreadableFiles) {
  const std::string missing = (DataDir() / "hands/no_such_hand.yaml").string();
  try {
    LoadHand(missing);
    FAIL() << "loaded a missing file";
  } catch (const InputError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u);
    EXPECT_EQ(e.diagnostics()[0].ToString(), missing + ": error: cannot open the hand file: No such file or directory");
  }
  const std::string directory = (DataDir() / "hands").string();
  try {
    LoadHand(directory);
    FAIL() << "loaded a directory";
  } catch (const InputError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u);
    EXPECT_EQ(e.diagnostics()[0].ToString(), directory + ": error: cannot read the hand file: it is a directory");
  }
}

// Issue 10, item 10: a FIFO or an endless stream as the hand file is refused at once.
TEST(LoadHand, FilesThatAreNotFilesAreRefusedAtOnce) {
  const testing::ScratchFolder folder("pushgrasp_hand_special");
  const testing::Fifo fifo((folder.path() / "hand.yaml").string());
  for (const auto& [path, kind] : std::vector<std::pair<std::string, std::string>>{
           {fifo.path(), "it is a FIFO"}, {"/dev/zero", "it is a character device"}}) {
    std::string errors;
    const double seconds = testing::SecondsTaken([&, p = path] { errors = Joined(testing::DiagnosticsOf([&] { LoadHand(p); })); });
    EXPECT_EQ(errors, path + ": error: cannot read the hand file: " + kind + "\n");
    EXPECT_LT(seconds, 1.0) << path;
  }
}

TEST(LoadHand, OversizedFileIsRefused) {
  const fs::path path = fs::path(::testing::TempDir()) / "pushgrasp_oversized_hand.yaml";
  {
    std::ofstream out(path, std::ios::binary);
    out << kBase << '#' << std::string(kMaxHandFileBytes, 'x') << '\n';
  }
  try {
    LoadHand(path.string());
    ADD_FAILURE() << "loaded an oversized file";
  } catch (const InputError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u);
    EXPECT_EQ(e.diagnostics()[0].ToString(), path.string() + ": error: the hand file is larger than 1 MiB");
  }
  fs::remove(path);
}

TEST(LoadHand, DiagnosticsNameThePath) {
  const fs::path path = fs::path(::testing::TempDir()) / "pushgrasp_bad_hand.yaml";
  {
    std::ofstream out(path, std::ios::binary);
    out << Edited("finger_radius: 0.012", "finger_radius: -0.012");
  }
  try {
    LoadHand(path.string());
    ADD_FAILURE() << "loaded a bad hand";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), path.string() + ":3:16: error: finger_radius: must be in [0.001, 1] m, got -0.012");
  }
  fs::remove(path);
}

// Full diagnostics for a few cases: file, line, column and text.
TEST(ParseHandErrors, FullDiagnosticText) {
  EXPECT_EQ(Joined(Problems(Edited("palm_width: 0.28", "palm_width: [0.28]"))),
            "hand.yaml:2:13: error: palm_width: expected a number, got a sequence\n");
  EXPECT_EQ(Joined(Problems(Edited("pushing_height: 0.03\n", ""))),
            "hand.yaml:1:1: error: missing field 'pushing_height'\n");
  EXPECT_EQ(Joined(Problems(std::string(kBase) + "colour: red\n")),
            "hand.yaml:8:1: error: unknown field 'colour' (allowed fields: name, palm_width, finger_radius, "
            "finger_length, wrist_length, pushing_height, apertures)\n");
  // A misspelt key: the typo, with a suggestion, and the field it failed to give.
  EXPECT_EQ(Joined(Problems(Edited("palm_width:", "palm_widht:"))),
            "hand.yaml:1:1: error: missing field 'palm_width'\n"
            "hand.yaml:2:1: error: unknown field 'palm_widht' (did you mean 'palm_width'?)\n");
  EXPECT_EQ(Joined(Problems(Edited("[0.08, 0.10, 0.12]", "[0.08, 0.12, 0.10]"))),
            "hand.yaml:7:25: error: apertures[2]: must be greater than the aperture before it (apertures[1] = 0.12), "
            "got 0.1\n");
  EXPECT_EQ(Joined(Problems(Edited("[0.08, 0.10, 0.12]", "[0.08, 0.10, 0.26]"))),
            "hand.yaml:7:25: error: apertures[2]: must be <= palm_width - 2 finger_radius = 0.256 (the fingers must "
            "lie on the palm: aperture/2 + finger_radius <= palm_width/2), got 0.26\n");
  EXPECT_EQ(Joined(Problems(Edited("[0.08, 0.10, 0.12]", "[0.02, 0.10, 0.12]"))),
            "hand.yaml:7:13: error: apertures[0]: must be > 2 finger_radius = 0.024 (the fingers would overlap), got "
            "0.02\n");
  EXPECT_EQ(Joined(Problems(Edited("finger_length: 0.09", "finger_length: 0.02"))),
            "hand.yaml:4:16: error: finger_length: must be > 2 finger_radius = 0.024, got 0.02\n");
}

struct BadCase {
  const char* name;
  std::string text;
  int line;
  int column;
  const char* message;  // a substring of the diagnostic's message
};

TEST(ParseHandErrors, EachProblemIsLocatedAndNamed) {
  const std::vector<BadCase> cases = {
      {"not a number", Edited("palm_width: 0.28", "palm_width: wide"), 2, 13,
       "palm_width: expected a number, got 'wide'"},
      {"quoted number", Edited("palm_width: 0.28", "palm_width: \"0.28\""), 2, 13,
       "palm_width: expected a number, got the quoted string '0.28'"},
      {"infinite", Edited("finger_length: 0.09", "finger_length: .inf"), 4, 16,
       "finger_length: expected a finite number, got '.inf'"},
      {"not a number (nan)", Edited("wrist_length: 0.12", "wrist_length: .nan"), 5, 15,
       "wrist_length: expected a finite number, got '.nan'"},
      {"null value", Edited("pushing_height: 0.03", "pushing_height:"), 6, 1,
       "pushing_height: expected a number, got nothing (null)"},
      {"map value", Edited("finger_radius: 0.012", "finger_radius: {r: 0.012}"), 3, 16,
       "finger_radius: expected a number, got a map"},
      {"zero length", Edited("finger_radius: 0.012", "finger_radius: 0"), 3, 16, "finger_radius: must be in [0.001, 1] m, got 0"},
      {"negative length", Edited("wrist_length: 0.12", "wrist_length: -0.12"), 5, 15,
       "wrist_length: must be in [0.001, 1] m, got -0.12"},
      {"zero pushing height", Edited("pushing_height: 0.03", "pushing_height: 0"), 6, 17,
       "pushing_height: must be in [0.001, 1] m, got 0"},
      {"negative palm", Edited("palm_width: 0.28", "palm_width: -1e-9"), 2, 13, "palm_width: must be in [0.001, 1] m, got -1e-09"},
      // Issue 10, item 7: huge or tiny lengths reached the geometry as internal errors.
      {"huge palm", Edited("palm_width: 0.28", "palm_width: 1e308"), 2, 13, "palm_width: must be in [0.001, 1] m, got 1e+308"},
      {"huge wrist", Edited("wrist_length: 0.12", "wrist_length: 1e308"), 5, 15,
       "wrist_length: must be in [0.001, 1] m, got 1e+308"},
      {"huge finger", Edited("finger_length: 0.09", "finger_length: 1.5"), 4, 16,
       "finger_length: must be in [0.001, 1] m, got 1.5"},
      {"tiny finger radius", Edited("finger_radius: 0.012", "finger_radius: 1e-300"), 3, 16,
       "finger_radius: must be in [0.001, 1] m, got 1e-300"},
      {"huge pushing height", Edited("pushing_height: 0.03", "pushing_height: 2"), 6, 17,
       "pushing_height: must be in [0.001, 1] m, got 2"},
      {"missing name", Edited("name: test_hand\n", ""), 1, 1, "missing field 'name'"},
      {"missing apertures", Edited("apertures: [0.08, 0.10, 0.12]\n", ""), 1, 1, "missing field 'apertures'"},
      {"unknown field", std::string(kBase) + "thumb: true\n", 8, 1, "unknown field 'thumb' (allowed fields: name, "},
      {"misspelt field", Edited("finger_radius:", "finger_raduis:"), 3, 1,
       "unknown field 'finger_raduis' (did you mean 'finger_radius'?)"},
      {"duplicate field", std::string(kBase) + "finger_radius: 0.01\n", 8, 1,
       "duplicate field 'finger_radius' (first given at line 3)"},
      {"non-scalar key", std::string(kBase) + "[a, b]: 1\n", 8, 1, "expected a field name, got a sequence"},
      {"empty name", Edited("name: test_hand", "name: ''"), 1, 7, "name: expected a non-empty name"},
      {"name with a newline", Edited("name: test_hand", "name: \"te\\nst\""), 1, 7,
       "name: a name must not contain control characters, got 'te\\nst'"},
      {"name not UTF-8", Edited("name: test_hand", "name: \"t\xc3x\""), 1, 7, "name: a name must be valid UTF-8"},
      {"apertures not a sequence", Edited("[0.08, 0.10, 0.12]", "0.08"), 7, 12,
       "apertures: expected a sequence of apertures (numbers), got '0.08'"},
      {"apertures empty", Edited("[0.08, 0.10, 0.12]", "[]"), 7, 12,
       "apertures: expected at least one aperture, got an empty sequence"},
      {"aperture not a number", Edited("[0.08, 0.10, 0.12]", "[0.08, wide, 0.12]"), 7, 19,
       "apertures[1]: expected a number, got 'wide'"},
      {"aperture not positive", Edited("[0.08, 0.10, 0.12]", "[0.08, -0.1, 0.12]"), 7, 19,
       "apertures[1]: must be in [0.001, 1] m, got -0.1"},
      {"aperture huge", Edited("[0.08, 0.10, 0.12]", "[0.08, 0.10, 1e308]"), 7, 25,
       "apertures[2]: must be in [0.001, 1] m, got 1e+308"},
      {"apertures decreasing", Edited("[0.08, 0.10, 0.12]", "[0.10, 0.08, 0.12]"), 7, 19,
       "apertures[1]: must be greater than the aperture before it (apertures[0] = 0.1), got 0.08"},
      {"apertures repeated", Edited("[0.08, 0.10, 0.12]", "[0.08, 0.10, 0.10]"), 7, 25,
       "apertures[2]: must be greater than the aperture before it (apertures[1] = 0.1), got 0.1"},
      {"fingers overlap", Edited("[0.08, 0.10, 0.12]", "[0.024, 0.10, 0.12]"), 7, 13,
       "apertures[0]: must be > 2 finger_radius = 0.024 (the fingers would overlap), got 0.024"},
      {"fingers beyond the palm", Edited("[0.08, 0.10, 0.12]", "[0.08, 0.10, 0.3]"), 7, 25,
       "apertures[2]: must be <= palm_width - 2 finger_radius = 0.256"},
      {"palm too narrow for an aperture", Edited("palm_width: 0.28", "palm_width: 0.13"), 7, 25,
       "apertures[2]: must be <= palm_width - 2 finger_radius = 0.106"},
      {"fingers too short", Edited("finger_length: 0.09", "finger_length: 0.024"), 4, 16,
       "finger_length: must be > 2 finger_radius = 0.024, got 0.024"},
      {"syntax error", Edited("[0.08, 0.10, 0.12]", "[0.08, 0.10, 0.12"), 8, 1,
       "invalid YAML: end of sequence flow not found"},
      {"top level not a map", "- a\n- b\n", 1, 1,
       "expected a map of hand fields (name, palm_width, finger_radius, finger_length, wrist_length, pushing_height, "
       "apertures), got a sequence"},
      {"top level a scalar", "barrett\n", 1, 1, "expected a map of hand fields"},
  };
  for (const BadCase& c : cases) {
    const std::vector<Diagnostic> problems = Problems(c.text);
    const std::string all = Joined(problems);
    bool found = false;
    for (const Diagnostic& d : problems) {
      found = found || (d.message.find(c.message) != std::string::npos && d.line == c.line && d.column == c.column);
      EXPECT_EQ(d.file, "hand.yaml") << c.name;
    }
    EXPECT_TRUE(found) << c.name << ": expected " << c.line << ":" << c.column << ": " << c.message << "\ngot:\n"
                       << all;
  }
}

TEST(ParseHandErrors, EmptyFileHasNoLocation) {
  for (const std::string text : {"", "\n", "# only a comment\n", "~\n"}) {
    EXPECT_EQ(Joined(Problems(text)), "hand.yaml: error: the hand file is empty\n") << "'" << text << "'";
  }
}

TEST(ParseHandErrors, EveryProblemIsReportedInFileOrder) {
  std::string text = Edited("palm_width: 0.28", "palm_width: wide");
  text.replace(text.find("wrist_length: 0.12"), 18, "wrist_length: 0");
  text.replace(text.find("[0.08, 0.10, 0.12]"), 18, "[0.08, 0.06, 0.02]");
  text += "wrist_lenght: 0.1\n";
  const std::vector<Diagnostic> problems = Problems(text);
  // apertures[2] = 0.02 is also below 2 finger_radius; the palm limit is not checked (no palm_width).
  ASSERT_EQ(problems.size(), 6u) << Joined(problems);
  EXPECT_EQ(problems[0].ToString(), "hand.yaml:2:13: error: palm_width: expected a number, got 'wide'");
  EXPECT_EQ(problems[1].ToString(), "hand.yaml:5:15: error: wrist_length: must be in [0.001, 1] m, got 0");
  EXPECT_EQ(problems[2].ToString(),
            "hand.yaml:7:19: error: apertures[1]: must be greater than the aperture before it (apertures[0] = 0.08), "
            "got 0.06");
  EXPECT_EQ(problems[3].line, 7);
  EXPECT_EQ(problems[3].column, 25);
  EXPECT_NE(problems[3].message.find("apertures[2]: must be greater than"), std::string::npos);
  EXPECT_EQ(problems[4].line, 7);
  EXPECT_EQ(problems[4].column, 25);
  EXPECT_NE(problems[4].message.find("apertures[2]: must be > 2 finger_radius"), std::string::npos);
  EXPECT_EQ(problems[5].ToString(),
            "hand.yaml:8:1: error: unknown field 'wrist_lenght' (did you mean 'wrist_length'?)");
}

TEST(ParseHandErrors, LimitsInvolvingABadFieldAreNotChecked) {
  // With finger_radius unreadable, neither finger_length nor the apertures can be judged against it.
  EXPECT_EQ(Joined(Problems(Edited("finger_radius: 0.012", "finger_radius: thick"))),
            "hand.yaml:3:16: error: finger_radius: expected a number, got 'thick'\n");
  // With a bad aperture, its neighbour is not compared with it.
  EXPECT_EQ(Joined(Problems(Edited("[0.08, 0.10, 0.12]", "[0.08, x, 0.09]"))),
            "hand.yaml:7:19: error: apertures[1]: expected a number, got 'x'\n");
}

std::string Number(double value) {
  std::ostringstream text;
  text << std::setprecision(17) << value;
  return text.str();
}

// Oracle: the loader's located checks accept exactly the hands HandGeometry::Validate() accepts,
// on a grid that straddles every limit (including values exactly on them).
TEST(ParseHand, AcceptsExactlyWhatValidateAccepts) {
  const double r = 0.012;
  const std::vector<double> palms = {0.28, 0.256 + 2 * r, 0.1, 0.0};
  const std::vector<double> finger_lengths = {0.09, 2 * r, 2 * r + 1e-12, -0.09};
  const std::vector<std::vector<double>> aperture_lists = {
      {0.08, 0.10},        {2 * r, 0.1},  {2 * r + 1e-12, 0.1}, {0.1, 0.1}, {0.1, 0.08},
      {0.08, 0.28 - 2 * r}, {0.08, 0.256}, {0.08, 0.2560000001},  {0.3},      {0.05, -0.1},
  };
  int accepted = 0, rejected = 0;
  for (const double palm : palms) {
    for (const double finger_length : finger_lengths) {
      for (const std::vector<double>& apertures : aperture_lists) {
        mechanics::HandGeometry hand;
        hand.name = "grid";
        hand.palm_width = palm;
        hand.finger_radius = r;
        hand.finger_length = finger_length;
        hand.wrist_length = 0.12;
        hand.pushing_height = 0.03;
        hand.apertures = apertures;
        bool valid = true;
        try {
          hand.Validate();
        } catch (const std::invalid_argument&) {
          valid = false;
        }
        std::string list;
        for (const double a : apertures) list += (list.empty() ? "" : ", ") + Number(a);
        const std::string text = "name: grid\npalm_width: " + Number(palm) + "\nfinger_radius: " + Number(r) +
                                 "\nfinger_length: " + Number(finger_length) +
                                 "\nwrist_length: 0.12\npushing_height: 0.03\napertures: [" + list + "]\n";
        const std::vector<Diagnostic> problems = Problems(text);
        EXPECT_EQ(problems.empty(), valid) << text << Joined(problems);
        for (const Diagnostic& d : problems) EXPECT_GE(d.line, 2) << d.ToString();
        if (problems.empty()) {
          const mechanics::HandGeometry parsed = ParseHand(text, "grid.yaml");
          EXPECT_EQ(parsed.palm_width, palm);
          EXPECT_EQ(parsed.finger_length, finger_length);
          EXPECT_EQ(parsed.apertures, apertures);
        }
        (valid ? accepted : rejected) += 1;
      }
    }
  }
  EXPECT_GT(accepted, 5);
  EXPECT_GT(rejected, 5);
}

/// Parses `text` and fails the test unless it loads or throws an InputError whose diagnostics
/// are located inside the text.
void ExpectLoadsOrDiagnoses(const std::string& text, const std::string& what) {
  const int lines = static_cast<int>(std::count(text.begin(), text.end(), '\n')) + 1;
  try {
    ParseHand(text, "fuzz.yaml");
  } catch (const InputError& e) {
    ASSERT_FALSE(e.diagnostics().empty()) << what;
    for (const Diagnostic& d : e.diagnostics()) {
      ASSERT_EQ(d.file, "fuzz.yaml") << what;
      ASSERT_GE(d.line, 0) << what;
      ASSERT_LE(d.line, lines + 1) << what << ": " << d.ToString();
      ASSERT_FALSE(d.message.empty()) << what;
      ASSERT_EQ(d.message.find('\n'), std::string::npos) << what << ": " << d.message;
    }
  } catch (const std::exception& e) {
    FAIL() << what << ": unexpected " << e.what();
  }
}

TEST(ParseHandRobustness, EveryTruncationAndByteMutationLoadsOrDiagnoses) {
  const std::string text = ReadText(DataDir() / "hands/barrett.yaml");
  ASSERT_GT(text.size(), 300u);
  for (std::size_t length = 0; length <= text.size(); ++length) {
    ExpectLoadsOrDiagnoses(text.substr(0, length), "prefix of " + std::to_string(length) + " bytes");
    if (HasFatalFailure()) return;
  }
  using namespace std::string_literals;
  const std::string replacements = ":-[]{},#&*!|>'\"%@` \n\t0.e\0\xff"s;
  for (std::size_t at = 0; at < text.size(); at += 3) {
    for (const char c : replacements) {
      std::string mutated = text;
      mutated[at] = c;
      ExpectLoadsOrDiagnoses(mutated, "byte " + std::to_string(at) + " set to " + std::to_string(int(c)));
      if (HasFatalFailure()) return;
    }
    ExpectLoadsOrDiagnoses(std::string(text).erase(at, 1), "byte " + std::to_string(at) + " deleted");
  }
}

}  // namespace
}  // namespace pushgrasp::planner

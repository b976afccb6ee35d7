// The output policy and the strict readers, tried as a careless user and a hostile input would
// try them: each case is an input, the command, the exit code and a fragment of the
// message it must give, and every file of the work folder must be as it was afterwards. The cases
// that are accepted because they are right say so and check what they wrote.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cstdio>
#include <filesystem>
#include <functional>
#include <map>
#include <regex>

#include "calib/test/testing.h"
#include "dataset/dataset.h"
#include "dataset/files.h"
#include "scenarios/synthetic_cell.h"

namespace rigidcal {
namespace {

namespace fs = std::filesystem;

struct ProgramRun {
  int exit_code;
  std::string output;  // stdout and stderr together
};

// Every file under `folder` with its content (links with their target, never followed), to prove
// "untouched".
void AddSnapshot(const fs::path& root, const fs::path& folder,
                 std::map<std::string, std::string>* files) {
  for (const fs::directory_entry& entry : fs::directory_iterator(folder)) {
    const std::string name = entry.path().lexically_relative(root).generic_string();
    const fs::file_type type = fs::symlink_status(entry.path()).type();
    if (type == fs::file_type::symlink) {
      (*files)[name] = "-> " + fs::read_symlink(entry.path()).string();
    } else if (type == fs::file_type::regular) {
      (*files)[name] = dataset::ReadTextFile(entry.path());
    } else if (type == fs::file_type::directory) {
      (*files)[name + "/"] = "";
      AddSnapshot(root, entry.path(), files);
    }
  }
}

std::map<std::string, std::string> Snapshot(const fs::path& folder) {
  std::map<std::string, std::string> files;
  AddSnapshot(folder, folder, &files);
  return files;
}

class Work {
 public:
  Work() : folder_(testing::TestTempPath("safety")) {
    fs::remove_all(folder_);
    fs::create_directories(folder_);
    dataset::WriteDataset(scenarios::MakeSyntheticDataset(scenarios::SyntheticCellConfig{}, 3),
                          Data());
  }
  ~Work() { fs::remove_all(folder_); }

  fs::path Data() const { return folder_ / "data"; }
  const fs::path& folder() const { return folder_; }

  void Write(const fs::path& relative, const std::string& text) const {
    fs::create_directories((folder_ / relative).parent_path());
    dataset::WriteFileAtomically(folder_ / relative, text);
  }
  std::string Read(const fs::path& relative) const {
    return dataset::ReadTextFile(folder_ / relative);
  }
  void Edit(const fs::path& relative, const std::string& pattern,
            const std::string& replacement) const {
    const std::string text = Read(relative);
    const std::string edited = std::regex_replace(text, std::regex(pattern), replacement,
                                                  std::regex_constants::format_first_only);
    ASSERT_NE(text, edited) << "pattern not found: " << pattern;
    Write(relative, edited);
  }
  // A calibration of the synthetic dataset, at work/cal/calibration.yaml.
  void Calibrate() const {
    fs::create_directories(folder_ / "cal");
    ASSERT_EQ(Run("{rigidcal} calibrate {data} -q -o {work}/cal/calibration.yaml").exit_code, 0);
  }

  // Runs a shell command line with {rigidcal}, {work} and {data} filled in.
  ProgramRun Run(std::string command) const {
    const auto fill = [&command](const std::string& key, const std::string& value) {
      for (size_t at; (at = command.find(key)) != std::string::npos;)
        command.replace(at, key.size(), value);
    };
    fill("{rigidcal}", RIGIDCAL_BINARY);
    fill("{work}", folder_.string());
    fill("{data}", Data().string());
    const fs::path log = folder_.string() + ".log";
    const int status = std::system(("(" + command + ") > " + log.string() + " 2>&1").c_str());
    ProgramRun run{WEXITSTATUS(status), dataset::ReadTextFile(log)};
    fs::remove(log);
    return run;
  }

 private:
  fs::path folder_;
};

struct Case {
  const char* name;
  std::function<void(const Work&)> prepare;  ///< Sets the stage; may be empty.
  const char* command;
  int exit_code;
  const char* message;  ///< A fragment of what the run prints.
};

// Writes a PNG header declaring `width` x `height` pixels and nothing to decode after it.
std::string PngHeaderOnly(std::uint32_t width, std::uint32_t height) {
  std::string bytes = "\x89PNG\r\n\x1A\n";
  bytes += std::string("\0\0\0\x0D", 4) + "IHDR";
  for (std::uint32_t v : {width, height}) {
    for (int shift = 24; shift >= 0; shift -= 8) bytes += static_cast<char>((v >> shift) & 0xFF);
  }
  bytes += std::string("\x10\x00\x00\x00\x00", 5);
  return bytes;
}

// Row 0 of captures.csv names a colour image (the synthetic dataset has none).
void NameColourImage(const Work& work, const std::string& file) {
  work.Edit("data/captures.csv", "\n0,([^,]*,[^,]*,[^,]*,[^,]*,[^,]*,[^,]*,[^,]*),,",
            "\n0,$1," + file + ",");
}

const Case kCases[] = {
    // Outputs: never over an input, a device, a folder, or twice.
    {"OutputOverItsOwnInput", nullptr, "{rigidcal} calibrate {data} -o {data}/touches.csv", 2,
     "is an input of this run"},
    {"OutputOverADeviceNode", nullptr, "{rigidcal} calibrate {data} -o /dev/full", 2,
     "it is a character device"},
    {"OutputOverAFolder", [](const Work& w) { fs::create_directories(w.folder() / "isdir"); },
     "{rigidcal} calibrate {data} -o {work}/isdir", 2, "it is a folder"},
    {"ReportAndResultNamedTheSame", nullptr,
     "{rigidcal} calibrate {data} -o {work}/x.yaml --report {work}/x.yaml", 2, "twice"},
    {"MissingParentsAreNotCreatedUnasked", nullptr,
     "{rigidcal} calibrate {data} -o {work}/no/such/cal.yaml", 2, "--parents"},
    {"FolderOfTheUsersFilesIsNotReplaced",
     [](const Work& w) { w.Write("mine/thesis.tex", "months of work"); },
     "{rigidcal} synthesize --out {work}/mine", 2, "did not write there (thesis.tex)"},
    {"SimulateRefusesBeforeSimulating",
     [](const Work& w) { w.Write("mine/sub/notes.txt", "mine"); },
     "{rigidcal} simulate --out {work}/mine", 2, "pass --force"},
    {"ExportToAFullDiskThroughStandardOutput", [](const Work& w) { w.Calibrate(); },
     "{rigidcal} export {work}/cal/calibration.yaml --format dvrk-2.4 > /dev/full", 2,
     "cannot write to standard output"},
    // Readers that refuse rather than guess.
    {"TransformFormsThatDisagree",
     [](const Work& w) {
       w.Edit("data/dataset.yaml", "translation_m: \\[0, 0, 0.012\\]",
              "translation_m: [0, 0, 0.5]");
     },
     "{rigidcal} calibrate {data} -o {work}/out.yaml", 2, "disagree"},
    {"TransformWithOnlyOneRedundantForm",
     [](const Work& w) {
       w.Edit("data/dataset.yaml", "\n    quaternion_xyzw: \\[0, 0, 0, 1\\]", "");
     },
     "{rigidcal} calibrate {data} -o {work}/out.yaml", 2, "give both"},
    {"SelectedTransformEditedByHand",
     [](const Work& w) {
       w.Calibrate();
       // The selected PSM1.X_WB moved by hand, in its one remaining form.
       w.Edit("cal/calibration.yaml",
              "(PSM1:\n    X_WB:\n)      matrix:\n(        - \\[[^\\]]*\\]\n){4}      "
              "translation_m: \\[[^,]*,",
              "$1      translation_m: [0.5,");
     },
     "{rigidcal} evaluate {work}/cal/calibration.yaml --json {work}/e.json", 2,
     "differs from by_method.rigidcal.X_WB"},
    {"SelectedTransformNaN",
     [](const Work& w) {
       w.Calibrate();
       w.Edit("cal/calibration.yaml", "(PSM1:\n    X_WB:\n      matrix:\n        - \\[)[^,]*,",
              "$1 .nan,");
     },
     "{rigidcal} export {work}/cal/calibration.yaml --format dvrk-2.4", 2,
     "is not a finite number"},
    {"CalibrationCutShort",
     [](const Work& w) {
       w.Calibrate();
       const std::string text = w.Read("cal/calibration.yaml");
       w.Write("cal/calibration.yaml", text.substr(0, text.find("\narms:")));
     },
     "{rigidcal} export {work}/cal/calibration.yaml --format dvrk-2.4", 2, "missing key 'arms'"},
    {"CalibrationOfAnUnknownVersion",
     [](const Work& w) {
       w.Calibrate();
       w.Edit("cal/calibration.yaml", "\nversion: 1\n", "\nversion: 7\n");
     },
     "{rigidcal} export {work}/cal/calibration.yaml --format dvrk-2.4", 2,
     "version 7 is not supported"},
    {"CalibrationWithAnUnknownKey",
     [](const Work& w) {
       w.Calibrate();
       w.Edit("cal/calibration.yaml", "\nhand_eye:", "\nhand_eyes: {}\nhand_eye:");
     },
     "{rigidcal} export {work}/cal/calibration.yaml --format dvrk-2.4", 2,
     "unknown key 'hand_eyes'"},
    {"CameraInfoReadsTheCalibrationToo",
     [](const Work& w) { w.Write("garbage.yaml", "format: something else\n"); },
     "{rigidcal} export {work}/garbage.yaml --format camera-info --camera {data}/camera.yaml", 2,
     "expected 'rigidcal-calibration'"},
    {"DuplicateKeyWithBothLines",
     [](const Work& w) {
       w.Edit("data/dataset.yaml", "\nversion: 1\n", "\nversion: 1\nversion: 1\n");
     },
     "{rigidcal} calibrate {data} -o {work}/out.yaml", 2, "appears twice (lines 2 and 3)"},
    {"StatedNoiseThatIsNotANumber",
     [](const Work& w) { w.Edit("data/dataset.yaml", "touch_fle_m: [^\n]*", "touch_fle_m: abc"); },
     "{rigidcal} calibrate {data} -o {work}/out.yaml", 2,
     "provenance.predicted.touch_fle_m: 'abc' is not a length"},
    {"NegativeSeed", nullptr, "{rigidcal} synthesize --out {work}/s --seed -1", 2,
     "non-negative integer"},
    {"ImageLinkLeadingOutOfTheDataset",
     [](const Work& w) {
       w.Write("outside.png", "x");
       fs::create_directories(w.Data() / "images");
       fs::create_symlink(w.folder() / "outside.png", w.Data() / "images" / "c.png");
       NameColourImage(w, "images/c.png");
     },
     "{rigidcal} calibrate {data} -o {work}/out.yaml", 2, "outside the dataset folder"},
    {"HugeImageRefusedBeforeDecoding",
     [](const Work& w) {
       w.Write("data/images/c.png", PngHeaderOnly(15000, 15000));
       NameColourImage(w, "images/c.png");
     },
     "{rigidcal} calibrate {data} -o {work}/out.yaml", 2, "declares 15000 x 15000 pixels"},
    {"MarkerIdOutsideItsDictionary",
     [](const Work& w) { w.Edit("data/dataset.yaml", "marker_id: 0", "marker_id: 999"); },
     "{rigidcal} calibrate {data} -o {work}/out.yaml", 2, "marker_id 999 is not in DICT_4X4_50"},
    {"CameraTooLargeToRender",
     [](const Work& w) {
       w.Write("cell.yaml", "camera: {width_px: 100000, height_px: 720, fovy_deg: 42}\n");
     },
     "{rigidcal} simulate --config {work}/cell.yaml --out {work}/sim", 2, "at most 8192"},
    {"TooManyEcmPoses",
     [](const Work& w) {
       std::string poses;
       for (int i = 0; i < 2000; ++i) poses += std::string(i ? ", " : "") + "[0, 0, 0, 0]";
       w.Write("cell.yaml", "procedure: {ecm_further_jp: [" + poses + "]}\n");
     },
     "{rigidcal} simulate --config {work}/cell.yaml --out {work}/sim", 2,
     "2000 poses; at most 100"},
    // Text that is not what it claims: named, with its line.
    {"ByteThatIsNotUtf8",
     [](const Work& w) {
       w.Edit("data/dataset.yaml", "\n  seed: 3",
              "\n  se\xFF"
              "ed: 3");
     },
     "{rigidcal} calibrate {data} -o {work}/out.yaml", 2, "a byte that is not UTF-8 (0xFF)"},
    {"ControlCharacterInTheProvenance",
     [](const Work& w) { w.Edit("data/dataset.yaml", "\n  seed: 3", "\n  seed: 3\x01"); },
     "{rigidcal} calibrate {data} -o {work}/out.yaml", 2, "a control character (0x01)"},
    {"NulByteShownNotCut",
     [](const Work& w) { w.Edit("data/touches.csv", "\nPSM1,1,", std::string("\nPS\0M1,1,", 9)); },
     "{rigidcal} calibrate {data} -o {work}/out.yaml", 2, "a control character (0x00)"},
    {"SymlinkLoopInTheProjectsWords",
     [](const Work& w) { fs::create_symlink(w.folder() / "loop", w.folder() / "loop"); },
     "{rigidcal} calibrate {work}/loop -o {work}/out.yaml", 2, "symbolic links"},
    {"DenormalSweepLevelBeforeAnyTrial",
     [](const Work& w) {
       w.Write("sweep.yaml",
               "sensor: analytic\nseed: 1\ntrials: 2\nbenchmarks: []\nsources:\n  depth_subpixel: "
               "[0, 5e-324]\n");
     },
     "{rigidcal} sweep --config {work}/sweep.yaml --out {work}/sw", 2, "too small to be a level"},
    {"EmptySweepTableIsNotPlotted", [](const Work& w) { w.Write("sw/rows.csv", ""); },
     "{rigidcal} plot {work}/sw", 2, ""},
};

class CliSafetyTest : public ::testing::TestWithParam<Case> {};

TEST_P(CliSafetyTest, RefusedWithItsMessageAndNothingTouched) {
  const Case& c = GetParam();
  Work work;
  if (c.prepare) c.prepare(work);
  const auto before = Snapshot(work.folder());
  const ProgramRun run = work.Run(c.command);
  EXPECT_EQ(run.exit_code, c.exit_code) << run.output;
  EXPECT_NE(run.output.find(c.message), std::string::npos) << run.output;
  EXPECT_EQ(run.output.find("filesystem error"), std::string::npos)
      << "a raw library message: " << run.output;
  EXPECT_EQ(run.output.find("Success"), std::string::npos) << run.output;
  EXPECT_EQ(Snapshot(work.folder()), before) << "the run changed files although it failed";
  EXPECT_TRUE(fs::is_character_file("/dev/full"));
}

INSTANTIATE_TEST_SUITE_P(Cases, CliSafetyTest, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<Case>& param_info) {
                           return param_info.param.name;
                         });

// --force writes into a folder of the user's files and replaces only rigidcal's own; a second run
// without --force is then still refused (the folder still holds the user's files).
TEST(CliSafetyAcceptedTest, ForceKeepsTheUsersFiles) {
  Work work;
  work.Write("mine/thesis.tex", "months of work");
  ASSERT_EQ(work.Run("{rigidcal} synthesize --out {work}/mine --force").exit_code, 0);
  EXPECT_EQ(work.Read("mine/thesis.tex"), "months of work");
  EXPECT_TRUE(fs::exists(work.folder() / "mine" / "touches.csv"));
  ASSERT_EQ(work.Run("{rigidcal} synthesize --out {work}/mine --force --seed 4").exit_code, 0);
  EXPECT_EQ(work.Read("mine/thesis.tex"), "months of work");
  EXPECT_EQ(work.Run("{rigidcal} synthesize --out {work}/mine").exit_code, 2);
}

// A folder that holds only what rigidcal wrote there is replaced whole (a rerun of the same job).
TEST(CliSafetyAcceptedTest, RerunReplacesItsOwnFolder) {
  Work work;
  ASSERT_EQ(work.Run("{rigidcal} synthesize --out {work}/s --seed 1").exit_code, 0);
  const std::string first = work.Read("s/touches.csv");
  ASSERT_EQ(work.Run("{rigidcal} synthesize --out {work}/s --seed 2").exit_code, 0);
  EXPECT_NE(work.Read("s/touches.csv"), first);
  EXPECT_TRUE(fs::exists(work.folder() / "s" / dataset::kManifestName));
}

TEST(CliSafetyAcceptedTest, ParentsCreatedWhenAsked) {
  Work work;
  const ProgramRun run =
      work.Run("{rigidcal} calibrate {data} -q -o {work}/a/b/cal.yaml --parents");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_TRUE(fs::is_regular_file(work.folder() / "a" / "b" / "cal.yaml"));
}

// A spreadsheet's byte-order mark says only that the text is UTF-8: accepted, and the same result.
TEST(CliSafetyAcceptedTest, ByteOrderMarkInACsvIsAccepted) {
  Work work;
  ASSERT_EQ(work.Run("{rigidcal} calibrate {data} -q -o {work}/plain.yaml").exit_code, 0);
  work.Write("data/touches.csv", "\xEF\xBB\xBF" + work.Read("data/touches.csv"));
  const ProgramRun run = work.Run("{rigidcal} calibrate {data} -q -o {work}/bom.yaml");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto body = [](const std::string& text) { return text.substr(text.find("\narms:")); };
  EXPECT_EQ(body(work.Read("bom.yaml")), body(work.Read("plain.yaml")));
}

// meta.dataset is relative to the calibration file: evaluate finds the board from any folder.
TEST(CliSafetyAcceptedTest, DatasetFoundFromTheCalibrationFile) {
  Work work;
  work.Calibrate();
  EXPECT_NE(work.Read("cal/calibration.yaml").find("dataset: \"../data\""), std::string::npos);
  const ProgramRun run =
      work.Run("cd / && {rigidcal} evaluate {work}/cal/calibration.yaml --json {work}/e.json");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_EQ(run.output.find("no dataset found"), std::string::npos) << run.output;
}

// Command-line paths are copied into every result's meta, whatever bytes they hold: a dataset in a
// folder whose name has a DEL and a byte that is not UTF-8 (a Latin-1 name) calibrates into a
// calibration.yaml that evaluate reads back, and evaluate's JSON is written (the DEL was
// written raw, and its own reader refused the file; the byte made the JSON writer throw).
TEST(CliSafetyAcceptedTest, HostilePathsInTheMetaReadBack) {
  Work work;
  const std::string name = "data \x7f caf\xe9 #: \"q\"";
  fs::rename(work.Data(), work.folder() / name);
  const std::string quoted = "'" + (work.folder() / name).string() + "'";
  ProgramRun run = work.Run("{rigidcal} calibrate " + quoted + " -q -o {work}/cal.yaml");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  run = work.Run("{rigidcal} evaluate {work}/cal.yaml --truth " +
                 quoted.substr(0, quoted.size() - 1) + "/truth.yaml' --json {work}/e.json");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const std::string json = work.Read("e.json");
  EXPECT_NE(json.find("caf\\\\xE9"), std::string::npos) << "the byte as its \\xNN text";
  // Written from the calibration folder, the dataset's path is in the meta too (relative to it).
  run = work.Run("cd {work} && {rigidcal} calibrate " + quoted + " -q -o " +
                 quoted.substr(0, quoted.size() - 1) + "/cal.yaml' && {rigidcal} evaluate " +
                 quoted.substr(0, quoted.size() - 1) + "/cal.yaml'");
  EXPECT_EQ(run.exit_code, 0) << run.output;
}

}  // namespace
}  // namespace rigidcal

// Every result format through its own reader with hostile text in each place a writer copies text
//: a dataset's provenance, its camera's name and its image file names; a
// calibration's meta (which holds command-line paths, whatever bytes they are), its reasons and its
// text diagnostics. Each writer must write a file its reader reads back to the same text, or write
// the text in a documented escaped form (bytes YAML cannot hold: not UTF-8, DEL), or refuse before
// writing anything. A file it writes that its reader refuses is the bug this test exists for.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "calib/test/testing.h"
#include "dataset/calibration_file.h"
#include "dataset/csv.h"
#include "dataset/dataset.h"
#include "dataset/files.h"
#include "dataset/yaml_io.h"

namespace rigidcal::dataset {
namespace {

namespace fs = std::filesystem;

// Text that a YAML or CSV writer gets wrong when it copies without escaping: YAML's indicators and
// keywords, quotes, comment and key markers, line ends, control characters, Unicode that some
// parsers treat as line breaks, and very long text.
std::vector<std::string> HostileTexts() {
  std::vector<std::string> texts = {
      "",
      " leading and trailing ",
      "colon: value",
      "key:value",
      "# not a comment",
      "value # not a comment either",
      "'single' and \"double\" quotes",
      "\"",
      "'",
      "- a list item",
      "[flow, sequence]",
      "{flow: map}",
      "&anchor *alias !tag",
      "%YAML 1.2",
      "---",
      "...",
      "@at `backtick` |pipe >fold",
      "null",
      "~",
      "true",
      "0x1F",
      "1e3",
      ".nan",
      "back\\slash and trailing backslash\\",
      "comma, separated",
      "tab\there",
      "line\nbreak",
      "ends with a line break\n",
      "carriage\rreturn",
      "crlf\r\nline",
      "\x01\x02 start of heading, \x1b[31m an ANSI escape",
      std::string("a NUL \0 byte", 12),
      "DEL \x7f",
      "NEL \xc2\x85 (U+0085)",
      "C1 \xc2\x9f (U+009F)",
      "byte-order mark \xef\xbb\xbf inside",
      "line separator \xe2\x80\xa8 paragraph separator \xe2\x80\xa9",
      "Unicode \xc3\xbc\xc3\xaf \xe2\x9c\x93 \xf0\x9d\x84\x9e",
      std::string(100000, 'x'),
  };
  std::string long_hostile;
  for (int i = 0; i < 2000; ++i) long_hostile += "a: #\"'\n- [x]\t";
  texts.push_back(long_hostile);
  return texts;
}

// Bytes that are not UTF-8 (a stray Latin-1 byte, a truncated sequence, an overlong encoding, a
// surrogate, a code point beyond U+10FFFF): YAML is Unicode text and cannot hold them.
std::vector<std::string> NotUtf8Texts() {
  return {"Latin-1 \xe9t\xe9",      "truncated \xc3",          "overlong \xc0\xaf",
          "surrogate \xed\xa0\x80", "beyond \xf5\x80\x80\x80", "lone continuation \x80"};
}

// What a writer of YAML makes of text it copies: the text itself, except for the bytes YAML cannot
// hold (not UTF-8, and DEL), which it writes as the four characters \xNN.
std::string AsWritten(const std::string& text) { return YamlSafeText(text); }

TEST(RoundTripTest, YamlSafeTextKeepsWhatYamlCanHoldAndEscapesTheRest) {
  for (const std::string& text : HostileTexts()) {
    if (text.find('\x7f') == std::string::npos) {
      EXPECT_EQ(YamlSafeText(text), text);
    }
  }
  EXPECT_EQ(YamlSafeText("DEL \x7f"), "DEL \\x7F");
  EXPECT_EQ(YamlSafeText("Latin-1 \xe9t\xe9"), "Latin-1 \\xE9t\\xE9");
  EXPECT_EQ(YamlSafeText("truncated \xc3"), "truncated \\xC3");
}

TEST(RoundTripTest, CalibrationFileReadsBackEveryCopiedText) {
  std::vector<std::string> texts = HostileTexts();
  for (const std::string& text : NotUtf8Texts()) texts.push_back(text);
  for (size_t i = 0; i < texts.size(); ++i) {
    const std::string& text = texts[i];
    SCOPED_TRACE("text " + std::to_string(i) + ": " + Printable(text.substr(0, 80)));
    CalibrationFile calibration;
    // The meta copies the command line (dataset path, output path) and the dataset's provenance.
    calibration.meta = {{"dataset", text}, {"provenance." + std::to_string(i), text}};
    if (!text.empty() && text.find('.') == std::string::npos)
      calibration.meta.emplace_back(text, "a key");
    EstimatesByMethod arm;
    arm.method = "rigidcal";
    arm.by_method.emplace_back("rigidcal",
                               Estimate{true, "", Eigen::Isometry3d::Identity(), {{"note", text}}});
    arm.by_method.emplace_back("tsai", Estimate{false, text, std::nullopt, {}});
    calibration.arms.emplace_back("PSM1", arm);
    calibration.hand_eye.emplace_back("rigidcal", Estimate{false, text, std::nullopt, {}});

    const fs::path file = testing::TestTempPath("calibration-" + std::to_string(i) + ".yaml");
    WriteFileAtomically(file, CalibrationYamlText(calibration));
    CalibrationFile read;
    try {
      read = ReadCalibrationFile(file);
    } catch (const InputError& e) {
      ADD_FAILURE() << "the writer wrote a file its reader refuses: " << e.what();
      continue;
    }
    ASSERT_EQ(read.meta.size(), calibration.meta.size());
    for (size_t m = 0; m < read.meta.size(); ++m) {
      EXPECT_EQ(read.meta[m].first, AsWritten(calibration.meta[m].first));
      EXPECT_EQ(read.meta[m].second, AsWritten(calibration.meta[m].second));
    }
    const Estimate* tsai = Find(read.arms.at(0).second.by_method, "tsai");
    ASSERT_NE(tsai, nullptr);
    EXPECT_EQ(tsai->reason, AsWritten(text));
    const Estimate* rigidcal = Find(read.arms.at(0).second.by_method, "rigidcal");
    ASSERT_NE(rigidcal, nullptr);
    ASSERT_EQ(rigidcal->diagnostics.size(), 1u);
    EXPECT_EQ(std::get<std::string>(rigidcal->diagnostics[0].second), AsWritten(text));
    EXPECT_EQ(read.hand_eye.at(0).second.reason, AsWritten(text));
    fs::remove(file);
  }
}

// A small dataset that reads: one arm's touches, one capture without images.
Dataset SmallDataset() {
  std::mt19937 rng(8);
  Dataset dataset;
  dataset.arms = {"PSM1"};
  for (int k = 1; k <= dataset.board.dot_count() + 1; ++k) {
    dataset.touches.push_back(
        {"PSM1", k % (dataset.board.dot_count() + 1), testing::RandomTransform(rng, 0.2), 0});
  }
  Capture capture;
  capture.X_BkK = testing::RandomTransform(rng, 0.2);
  capture.X_CM = testing::RandomTransform(rng, 0.3);
  dataset.captures.push_back(capture);
  CameraIntrinsics camera;
  camera.width = 640;
  camera.height = 480;
  camera.fx = camera.fy = 500;
  camera.cx = 320;
  camera.cy = 240;
  dataset.camera = camera;
  return dataset;
}

TEST(RoundTripTest, DatasetReadsBackItsProvenanceAndCameraName) {
  std::vector<std::string> texts = HostileTexts();
  for (const std::string& text : NotUtf8Texts()) texts.push_back(text);
  for (size_t i = 0; i < texts.size(); ++i) {
    const std::string& text = texts[i];
    SCOPED_TRACE("text " + std::to_string(i) + ": " + Printable(text.substr(0, 80)));
    Dataset dataset = SmallDataset();
    dataset.provenance = {{"generator", "round_trip_test"}, {"note", text}, {"nested.value", text}};
    dataset.camera->camera_name = text;
    const fs::path folder = testing::TestTempPath("dataset-" + std::to_string(i));
    fs::remove_all(folder);
    WriteDataset(dataset, folder);
    Dataset read;
    try {
      read = ReadDataset(folder);
    } catch (const InputError& e) {
      ADD_FAILURE() << "the writer wrote a dataset its reader refuses: " << e.what();
      continue;
    }
    ASSERT_EQ(read.provenance.size(), 3u);
    EXPECT_EQ(read.provenance[1].second, AsWritten(text));
    EXPECT_EQ(read.provenance[2].second, AsWritten(text));
    ASSERT_TRUE(read.camera.has_value());
    EXPECT_EQ(read.camera->camera_name, AsWritten(text));
    fs::remove_all(folder);
  }
}

// The CSV dialect has no quoting: a field it cannot hold is refused by the writer, before any file
// is written, rather than written as a row that reads differently or not at all.
TEST(RoundTripTest, CsvFieldsTheDialectCannotHoldAreRefusedByTheWriter) {
  std::vector<std::string> texts = HostileTexts();
  for (const std::string& text : NotUtf8Texts()) texts.push_back(text);
  for (size_t i = 0; i < texts.size(); ++i) {
    const std::string& text = texts[i];
    SCOPED_TRACE("text " + std::to_string(i) + ": " + Printable(text.substr(0, 80)));
    const fs::path file = testing::TestTempPath("table.csv");
    std::string line;
    try {
      line = CsvLine({"a", text, "b"});
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("cannot hold"), std::string::npos) << e.what();
      continue;
    }
    WriteFileAtomically(file, CsvLine({"first", "text", "last"}) + line);
    try {
      const CsvTable table = ReadCsv(file, {"first", "text", "last"});
      ASSERT_EQ(table.rows.size(), 1u);
      EXPECT_EQ(table.rows[0].fields[1], text);
    } catch (const InputError& e) {
      ADD_FAILURE() << "the writer wrote a row its reader refuses: " << e.what();
    }
  }

  // A dataset whose image file name the dialect cannot hold: refused, and no folder is left.
  Dataset dataset = SmallDataset();
  dataset.captures[0].color_file = "images/a,b.png";
  const fs::path folder = testing::TestTempPath("dataset-comma");
  fs::remove_all(folder);
  EXPECT_THROW(WriteDataset(dataset, folder), std::invalid_argument);
  EXPECT_FALSE(fs::exists(folder));
}

}  // namespace
}  // namespace rigidcal::dataset

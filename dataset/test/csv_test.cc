#include "dataset/csv.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "dataset/dataset.h"
#include "dataset/files.h"

namespace rigidcal::dataset {
namespace {

std::filesystem::path Write(const std::string& text) {
  const auto file = std::filesystem::temp_directory_path() / "rigidcal_csv_test.csv";
  WriteFileAtomically(file, text);
  return file;
}

// Runs `read` and returns the InputError's text, or "" when nothing was thrown.
template <class F>
std::string ErrorOf(F read) {
  try {
    read();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(CsvTest, ReadsRowsWithLineNumbersAndCrLf) {
  const CsvTable table = ReadCsv(Write("a,b\r\n1,2\r\n\r\n3,\r\n"), {"a", "b"});
  ASSERT_EQ(table.rows.size(), 2u);
  EXPECT_EQ(table.rows[1].line, 4);
  EXPECT_EQ(ParseNumber(table, table.rows[0], 1), 2.0);
  EXPECT_FALSE(ParseOptionalNumber(table, table.rows[1], 1).has_value());
}

TEST(CsvTest, BadInputNamesFileLineAndColumn) {
  EXPECT_NE(ErrorOf([] { ReadCsv(Write("a,c\n1,2\n"), {"a", "b"}); }).find(":1: the header is 'a,c'"), std::string::npos);
  EXPECT_NE(ErrorOf([] { ReadCsv(Write("a,b\n1,2,3\n"), {"a", "b"}); }).find(":2: has 3 fields"), std::string::npos);
  EXPECT_NE(ErrorOf([] {
              const CsvTable t = ReadCsv(Write("a,b\n1,x\n"), {"a", "b"});
              ParseNumber(t, t.rows[0], 1);
            }).find(":2: column 'b': 'x' is not a finite number"),
            std::string::npos);
  EXPECT_NE(ErrorOf([] {
              const CsvTable t = ReadCsv(Write("a,b\n1,nan\n"), {"a", "b"});
              ParseNumber(t, t.rows[0], 1);
            }).find("not a finite number"),
            std::string::npos);
  EXPECT_NE(ErrorOf([] { ReadCsv(Write(""), {"a"}); }).find("empty"), std::string::npos);
}

}  // namespace
}  // namespace rigidcal::dataset

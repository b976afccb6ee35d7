#pragma once
// The small CSV dialect of the dataset files: a header line, comma-separated fields, no quoting
// (no field of the format contains a comma), empty fields for absent values, '\n' or "\r\n" line
// ends. Every row remembers its line number for messages.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace rigidcal::dataset {

struct CsvRow {
  int line = 0;  ///< 1-based line in the file; the header is line 1.
  std::vector<std::string> fields;
};

struct CsvTable {
  std::filesystem::path file;
  std::vector<std::string> header;
  std::vector<CsvRow> rows;

  /// Column index of `name`; throws InputError (on line 1) when the header lacks it.
  int Column(const std::string& name) const;
};

/// Reads a CSV file whose header must be exactly `expected_header` (same names, same order).
/// Throws InputError for a missing file, a different header, or a row with the wrong field count.
/// Blank lines are skipped.
CsvTable ReadCsv(const std::filesystem::path& file,
                 const std::vector<std::string>& expected_header);

/// The value of a numeric field; throws InputError naming file, line, column and text.
double ParseNumber(const CsvTable& table, const CsvRow& row, int column);

/// Like ParseNumber, but an empty field is std::nullopt.
std::optional<double> ParseOptionalNumber(const CsvTable& table, const CsvRow& row, int column);

/// One CSV line (fields joined by commas, '\n' at the end). Throws std::invalid_argument for a field
/// the dialect cannot hold, so that no writer writes a row that reads back differently or not at
/// all: a comma, a line end, a control character other than tab, a byte that is not UTF-8 (the
/// reader refuses the last two with the line), or a row of one blank field (read as a blank line).
std::string CsvLine(const std::vector<std::string>& fields);

}  // namespace rigidcal::dataset

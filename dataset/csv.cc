#include "dataset/csv.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "dataset/dataset.h"
#include "dataset/files.h"

namespace rigidcal::dataset {
namespace {

std::vector<std::string> SplitFields(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream stream(line);
  while (std::getline(stream, field, ',')) fields.push_back(field);
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

std::string Join(const std::vector<std::string>& fields) {
  std::string text;
  for (size_t i = 0; i < fields.size(); ++i) text += (i ? "," : "") + fields[i];
  return text;
}

}  // namespace

int CsvTable::Column(const std::string& name) const {
  for (size_t i = 0; i < header.size(); ++i) {
    if (header[i] == name) return static_cast<int>(i);
  }
  throw InputError(file, 1, "the header has no column '" + name + "'");
}

CsvTable ReadCsv(const std::filesystem::path& file,
                 const std::vector<std::string>& expected_header) {
  std::string text = ReadTextFile(file);
  // A spreadsheet's "CSV UTF-8" starts with a byte-order mark: it says only that the text is
  // UTF-8, which it must be anyway.
  if (text.rfind("\xEF\xBB\xBF", 0) == 0) text.erase(0, 3);
  CheckTextIsUtf8(file, text);
  CsvTable table;
  table.file = file;
  std::istringstream stream(text);
  std::string line;
  int number = 0;
  while (std::getline(stream, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (number == 1) {
      table.header = SplitFields(line);
      if (table.header != expected_header) {
        throw InputError(file, 1,
                         "the header is '" + line + "'; expected '" + Join(expected_header) + "'");
      }
      continue;
    }
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    CsvRow row{number, SplitFields(line)};
    if (row.fields.size() != table.header.size()) {
      throw InputError(file, number,
                       "has " + std::to_string(row.fields.size()) + " fields; the header has " +
                           std::to_string(table.header.size()));
    }
    table.rows.push_back(std::move(row));
  }
  if (number == 0)
    throw InputError(file, 0,
                     "the file is empty; expected the header '" + Join(expected_header) + "'");
  return table;
}

std::optional<double> ParseOptionalNumber(const CsvTable& table, const CsvRow& row, int column) {
  std::string text = row.fields[static_cast<size_t>(column)];
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string::npos) return std::nullopt;
  text = text.substr(first, text.find_last_not_of(" \t") - first + 1);
  double value = 0;
  const char* begin = text.data();
  if (!text.empty() && text[0] == '+') ++begin;
  const auto result = std::from_chars(begin, text.data() + text.size(), value);
  if (result.ec != std::errc() || result.ptr != text.data() + text.size() ||
      !std::isfinite(value)) {
    throw InputError(table.file, row.line,
                     "column '" + table.header[static_cast<size_t>(column)] + "': '" + text +
                         "' is not a finite number");
  }
  return value;
}

double ParseNumber(const CsvTable& table, const CsvRow& row, int column) {
  const std::optional<double> value = ParseOptionalNumber(table, row, column);
  if (!value) {
    throw InputError(table.file, row.line,
                     "column '" + table.header[static_cast<size_t>(column)] + "' is empty");
  }
  return *value;
}

std::string CsvLine(const std::vector<std::string>& fields) {
  for (const std::string& field : fields) {
    const bool control = std::any_of(field.begin(), field.end(), [](char c) {
      const auto byte = static_cast<unsigned char>(c);
      return (byte < 0x20 && byte != '\t') || byte == 0x7F;
    });
    if (control || field.find(',') != std::string::npos || YamlSafeText(field) != field) {
      throw std::invalid_argument(
          "CsvLine: the CSV dialect (no quoting, UTF-8 text) cannot hold the field '" +
          Printable(field.substr(0, 200)) +
          "' (a comma, a line end, a control character or a byte that is not UTF-8)");
    }
  }
  const std::string line = Join(fields);
  if (line.find_first_not_of(" \t") == std::string::npos && !fields.empty() && fields.size() < 2) {
    throw std::invalid_argument(
        "CsvLine: the CSV dialect cannot hold a row of one blank field (read as a blank line)");
  }
  return line + "\n";
}

}  // namespace rigidcal::dataset

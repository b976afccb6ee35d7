#include "dataset/files.h"

#include <unistd.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "dataset/dataset.h"

namespace rigidcal::dataset {

void WriteFileAtomically(const std::filesystem::path& file, const std::string& text) {
  const std::filesystem::path parent = file.parent_path().empty() ? "." : file.parent_path();
  std::error_code error;
  std::filesystem::create_directories(parent, error);
  // Built with append: GCC 12 warns falsely (-Wrestrict) on "." + string + ... at -O3.
  std::string name = ".";
  name.append(file.filename().string()).append(".tmp-").append(std::to_string(::getpid()));
  const std::filesystem::path temporary = parent / name;
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    if (!out) {
      std::filesystem::remove(temporary, error);
      throw std::runtime_error("cannot write " + file.string());
    }
  }
  std::filesystem::rename(temporary, file, error);
  if (error) {
    std::filesystem::remove(temporary, error);
    throw std::runtime_error("cannot write " + file.string() + ": " + error.message());
  }
}

std::string ReadTextFile(const std::filesystem::path& file) {
  if (!std::filesystem::is_regular_file(file)) throw InputError(file, 0, "file not found");
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in && !in.eof()) throw InputError(file, 0, "cannot read the file");
  return text.str();
}

std::string FormatNumber(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  if (value == 0) return "0";  // also for -0: files should not say "-0"
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

}  // namespace rigidcal::dataset

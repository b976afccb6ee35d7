#include "dataset/files.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include "dataset/dataset.h"
#include "dataset/outputs.h"

namespace rigidcal::dataset {

void WriteFileAtomically(const std::filesystem::path& file, const std::string& text) {
  const std::filesystem::path parent = file.parent_path().empty() ? "." : file.parent_path();
  if (!std::filesystem::is_directory(parent)) {
    throw OutputError("cannot write '" + file.string() + "': the folder '" + parent.string() +
                      "' does not exist");
  }
  const std::filesystem::path temporary = MakeTemporaryFile(file);
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
  size_t written = 0;
  int error_number = fd < 0 ? errno : 0;
  while (fd >= 0 && written < text.size()) {
    const ssize_t n = ::write(fd, text.data() + written, text.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      error_number = n < 0 ? errno : EIO;
      break;
    }
    written += static_cast<size_t>(n);
  }
  if (fd >= 0 && ::close(fd) != 0 && error_number == 0) error_number = errno;
  if (error_number != 0) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    throw OutputError("cannot write '" + file.string() + "': " + std::strerror(error_number));
  }
  ReplaceFile(temporary, file);
}

std::string ReadTextFile(const std::filesystem::path& file) {
  if (!std::filesystem::is_regular_file(file)) throw InputError(file, 0, "file not found");
  std::ifstream in(file, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in && !in.eof()) throw InputError(file, 0, "cannot read the file");
  return text.str();
}

namespace {

// The length of the valid UTF-8 sequence at text[i] (RFC 3629: no overlong forms, surrogates or
// code points above U+10FFFF), or 0 when there is none.
size_t Utf8SequenceAt(const std::string& text, size_t i) {
  const auto c = static_cast<unsigned char>(text[i]);
  if (c < 0x80) return 1;
  size_t length = 0;
  unsigned char low = 0x80, high = 0xBF;
  if (c >= 0xC2 && c <= 0xDF) {
    length = 2;
  } else if (c >= 0xE0 && c <= 0xEF) {
    length = 3;
    if (c == 0xE0) low = 0xA0;
    if (c == 0xED) high = 0x9F;
  } else if (c >= 0xF0 && c <= 0xF4) {
    length = 4;
    if (c == 0xF0) low = 0x90;
    if (c == 0xF4) high = 0x8F;
  } else {
    return 0;
  }
  if (i + length > text.size()) return 0;
  for (size_t k = 1; k < length; ++k) {
    const auto next = static_cast<unsigned char>(text[i + k]);
    if (next < (k == 1 ? low : 0x80) || next > (k == 1 ? high : 0xBF)) return 0;
  }
  return length;
}

bool IsControl(unsigned char c) {
  return (c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7F;
}

std::string HexByte(unsigned char c) {
  char code[8];
  std::snprintf(code, sizeof code, "0x%02X", c);
  return code;
}

}  // namespace

void CheckTextIsUtf8(const std::filesystem::path& file, const std::string& text) {
  int line = 1;
  for (size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    const size_t length = Utf8SequenceAt(text, i);
    if (length == 0 || IsControl(c)) {
      throw InputError(
          file, line,
          std::string(length == 0 ? "a byte that is not UTF-8" : "a control character") + " (" +
              HexByte(c) + "): the file is corrupted or not UTF-8 text, which " +
              "is all rigidcal reads");
    }
    if (c == '\n') ++line;
    i += length;
  }
}

std::string YamlSafeText(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    const size_t length = Utf8SequenceAt(text, i);
    if (length == 0 || c == 0x7F) {
      out += "\\x" + HexByte(c).substr(2);
      ++i;
    } else {
      out.append(text, i, length);
      i += length;
    }
  }
  return out;
}

std::string Printable(const std::string& text) {
  std::string out;
  for (size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    const size_t length = Utf8SequenceAt(text, i);
    if (length == 0 || (c < 0x20 && c != '\n') || c == 0x7F) {
      out += "\\x" + HexByte(c).substr(2);
      ++i;
    } else {
      out.append(text, i, length);
      i += length;
    }
  }
  return out;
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

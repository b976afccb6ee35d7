#pragma once
// Writing result files so that a crash or an error never leaves one half-written: the text goes to
// a temporary file beside the target, is written whole, and is renamed over it. Where a command may
// write at all is dataset/outputs.h's policy.

#include <filesystem>
#include <string>

namespace rigidcal::dataset {

/// Writes `text` to `file` atomically (a uniquely named temporary sibling, then rename). The parent
/// folder must exist (dataset/outputs.h creates it when asked). Throws OutputError naming the file
/// and the system's reason when it cannot be written, or when `file` is not a regular file.
void WriteFileAtomically(const std::filesystem::path& file, const std::string& text);

/// Reads a whole file; throws InputError when it does not exist or cannot be read.
std::string ReadTextFile(const std::filesystem::path& file);

/// Throws InputError at the line of the first byte of `text` that is not valid UTF-8, or of a
/// control character other than tab, line feed and carriage return (a corrupted byte), naming it as
/// a hexadecimal code. A leading UTF-8 byte-order mark is valid.
void CheckTextIsUtf8(const std::filesystem::path& file, const std::string& text);

/// `text` for a message: control characters and bytes that are not printable ASCII as \xNN, so
/// that a message shows what a file holds and a NUL byte does not cut it.
std::string Printable(const std::string& text);

/// `text` as a YAML writer may copy it: unchanged, except for the bytes YAML cannot hold (those
/// that are not UTF-8, and DEL, which yaml-cpp writes raw inside quotes), each written as the four
/// characters \xNN. Every other character (control characters, line ends, quotes, '#', ':')
/// yaml-cpp escapes in a double-quoted scalar and its reader gives back as it was. A JSON writer
/// (nlohmann::json throws on bytes that are not UTF-8) copies text through it too.
std::string YamlSafeText(const std::string& text);

/// The shortest decimal text that reads back as exactly `value` (std::to_chars), "nan" / "inf" for
/// the non-finite. Every number the project writes goes through this, so files are byte-identical
/// for identical values and lose nothing on a round trip.
std::string FormatNumber(double value);

}  // namespace rigidcal::dataset

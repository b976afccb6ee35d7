#pragma once
// Writing result files so that a crash or an error never leaves one half-written: the text goes to a
// temporary file beside the target, is flushed, and is renamed over it.

#include <filesystem>
#include <string>

namespace rigidcal::dataset {

/// Writes `text` to `file` atomically (temporary sibling, then rename). Creates missing parent
/// folders. Throws std::runtime_error naming the file when it cannot be written.
void WriteFileAtomically(const std::filesystem::path& file, const std::string& text);

/// Reads a whole file; throws InputError when it does not exist or cannot be read.
std::string ReadTextFile(const std::filesystem::path& file);

/// The shortest decimal text that reads back as exactly `value` (std::to_chars), "nan" / "inf" for
/// the non-finite. Every number the project writes goes through this, so files are byte-identical
/// for identical values and lose nothing on a round trip.
std::string FormatNumber(double value);

}  // namespace rigidcal::dataset

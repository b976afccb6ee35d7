#pragma once
// The one output policy of every rigidcal command (README "What a command writes"): where a run may
// write, checked before it does any work, and how it puts its results in place.
//
//  - A run never writes over a file it reads (an input of the same run), over anything that is not
//    a regular file (a device node, a folder, a link, a pipe), or twice to the same place.
//  - A command that writes a whole folder (simulate, synthesize, render, record, bench) owns it: it
//    leaves a manifest (kManifestName) listing every file it wrote, and it replaces an existing
//    folder only when that holds nothing but what the manifest lists. A folder with anything else in
//    it is refused, unless --force: then only the command's own files (the old manifest's and the
//    new ones) are replaced and everything else stays.
//  - Missing parent folders are created only when asked (--parents).
//  - Temporary files and folders have unique names beside their target, so two runs never share one.
// A refusal is an OutputError (exit 2) that says what is wrong, where, and what to do; nothing has
// been written when it is thrown.

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace rigidcal::dataset {

/// Where a run would write is not allowed (exit 2). Thrown before anything is written.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The user's say over the policy (the commands' --force and --parents flags).
struct OutputOptions {
  bool force =
      false;  ///< Write into a folder that holds other files; only the command's own are replaced.
  bool parents = false;  ///< Create missing parent folders of the outputs.
};

/// The manifest a command leaves in every folder it writes whole: one relative path per line.
inline constexpr const char* kManifestName = ".rigidcal-output";

/// What one run reads and writes. Declare everything, then Check() before doing any work.
class OutputPlan {
 public:
  explicit OutputPlan(OutputOptions options = {}) : options_(options) {}

  /// A file (or every file of a folder, recursively) that this run reads.
  OutputPlan& Reads(const std::filesystem::path& path);
  OutputPlan& Reads(const std::vector<std::filesystem::path>& paths);
  /// A file this run writes (replaced atomically).
  OutputPlan& WritesFile(const std::filesystem::path& file);
  /// A folder this run writes whole (CommitFolder).
  OutputPlan& WritesFolder(const std::filesystem::path& folder);

  /// A folder this run adds its own files to, keeping what else it holds (a resumable sweep, a
  /// sweep's plots): checked only to be a folder (or nothing yet) with an existing parent.
  OutputPlan& WritesInto(const std::filesystem::path& folder);

  /// Throws OutputError naming the first output that breaks the policy; with `parents`, creates the
  /// missing parent folders once every output has passed.
  void Check() const;

  const OutputOptions& options() const { return options_; }

 private:
  OutputOptions options_;
  std::vector<std::filesystem::path> inputs_;
  std::vector<std::filesystem::path> files_;
  std::vector<std::filesystem::path> folders_;
  std::vector<std::filesystem::path> shared_folders_;
};

/// The reason `folder` may not be written whole under `options`, or "" when it may (it does not
/// exist yet, is empty, or holds only the files its manifest lists; or `options.force`).
std::string WhyFolderNotWritable(const std::filesystem::path& folder, const OutputOptions& options);

/// A hidden staging folder with a unique name beside `target` (created; empty). The caller writes
/// the results into it and then calls CommitFolder, or removes it on failure (StagedFolder does both).
std::filesystem::path MakeStagingFolder(const std::filesystem::path& target);

/// Puts a complete staging folder in place as `target`, writing its manifest: a new or owned
/// `target` is swapped whole (the old one removed only after the new one is in place); with
/// `options.force` into a folder that holds other files, only the files of the old manifest and
/// the staged ones are replaced. Re-checks the policy (throws OutputError, leaving `target` as it
/// was) and consumes `staging`.
void CommitFolder(const std::filesystem::path& staging, const std::filesystem::path& target,
                  const OutputOptions& options);

/// A staging folder that removes itself unless committed.
class StagedFolder {
 public:
  StagedFolder(std::filesystem::path target, OutputOptions options);
  ~StagedFolder();
  StagedFolder(const StagedFolder&) = delete;
  StagedFolder& operator=(const StagedFolder&) = delete;

  /// Where to write the results until Commit().
  const std::filesystem::path& path() const { return staging_; }
  void Commit();

 private:
  std::filesystem::path target_;
  OutputOptions options_;
  std::filesystem::path staging_;
  bool committed_ = false;
};

/// A unique hidden name beside `target` for a temporary file, ending in `suffix` (e.g. ".png", so
/// that an encoder that picks the format by extension still works). The file is created empty.
std::filesystem::path MakeTemporaryFile(const std::filesystem::path& target,
                                        const std::string& suffix = "");

/// Renames a finished temporary file onto `target` (a regular file or nothing): throws OutputError
/// when `target` has become something else, and removes the temporary on any failure.
void ReplaceFile(const std::filesystem::path& temporary, const std::filesystem::path& target);

/// Flushes standard output; throws OutputError when anything written to it was lost (a full disk,
/// a closed pipe), so that `rigidcal export ... > file` never exits 0 with a short file.
void FlushStandardOutput();

}  // namespace rigidcal::dataset

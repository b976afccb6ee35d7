#include "dataset/outputs.h"

#include <fcntl.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <set>
#include <system_error>

#include "dataset/files.h"

namespace rigidcal::dataset {
namespace {

namespace fs = std::filesystem;

fs::path ParentOf(const fs::path& path) {
  return path.parent_path().empty() ? fs::path(".") : path.parent_path();
}

// The path as the file system resolves it (symbolic links of its existing part followed), so that
// two spellings of one place compare equal.
fs::path Resolved(const fs::path& path) {
  std::error_code error;
  fs::path resolved = fs::weakly_canonical(fs::absolute(path), error);
  return error ? fs::absolute(path).lexically_normal() : resolved;
}

bool IsInside(const fs::path& path, const fs::path& folder) {
  auto p = path.begin();
  for (auto f = folder.begin(); f != folder.end(); ++f, ++p) {
    if (f->empty()) continue;  // a trailing separator
    if (p == path.end() || *p != *f) return false;
  }
  return true;
}

// "a device node", "a folder", ... for the file type that a result must not replace.
std::string KindOf(fs::file_type type) {
  switch (type) {
    case fs::file_type::directory:
      return "a folder";
    case fs::file_type::symlink:
      return "a symbolic link";
    case fs::file_type::character:
      return "a character device";
    case fs::file_type::block:
      return "a block device";
    case fs::file_type::fifo:
      return "a named pipe";
    case fs::file_type::socket:
      return "a socket";
    default:
      return "not a regular file";
  }
}

fs::file_type TypeOf(const fs::path& path) {
  std::error_code error;
  return fs::symlink_status(path, error).type();
}

std::string Quoted(const fs::path& path) { return "'" + path.string() + "'"; }

// Parent folders that do not exist yet, or a reason the parent cannot hold the output.
std::string WhyParentNotUsable(const fs::path& output, bool parents,
                               std::vector<fs::path>* to_create) {
  const fs::path parent = ParentOf(output);
  std::error_code error;
  const fs::file_status status = fs::status(parent, error);
  if (fs::is_directory(status)) return "";
  if (fs::exists(status))
    return Quoted(parent) + " is not a folder, so " + Quoted(output) + " cannot be written";
  if (!parents) {
    return "the folder " + Quoted(parent) +
           " does not exist: create it, or pass --parents to have " + "rigidcal create it";
  }
  to_create->push_back(parent);
  return "";
}

std::set<std::string> ReadManifest(const fs::path& folder) {
  std::set<std::string> names;
  const fs::path manifest = folder / kManifestName;
  if (TypeOf(manifest) != fs::file_type::regular) return names;
  std::string text;
  try {
    text = ReadTextFile(manifest);
  } catch (const std::exception&) {
    return names;
  }
  size_t start = 0;
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(start, end - start);
    if (!line.empty() && line[0] != '#') names.insert(line);
    start = end + 1;
  }
  return names;
}

// Every regular file under `folder`, as relative generic paths, sorted.
std::vector<std::string> FilesUnder(const fs::path& folder) {
  std::vector<std::string> files;
  for (const fs::directory_entry& entry : fs::recursive_directory_iterator(folder)) {
    if (entry.is_regular_file())
      files.push_back(entry.path().lexically_relative(folder).generic_string());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::string ManifestText(const std::vector<std::string>& files) {
  std::string text =
      "# Written by rigidcal: the files below are its own; it replaces this folder only while the\n"
      "# folder holds nothing else (README, \"What a command writes\").\n";
  for (const std::string& file : files) text += file + "\n";
  return text;
}

// A unique name from a mkstemp-style template "...XXXXXX<suffix>".
std::string TemplateBeside(const fs::path& target, const char* tag, const std::string& suffix) {
  std::string name = ".";
  name.append(target.filename().string()).append(tag).append("XXXXXX").append(suffix);
  return (ParentOf(target) / name).string();
}

// The permissions a plain open() or mkdir() would give under the process's umask: mkstemp and
// mkdtemp create 0600 and 0700, which would make every result private to its writer.
mode_t CreationMode(mode_t requested) {
  static const mode_t kUmask = [] {
    const mode_t mask = ::umask(0);
    ::umask(mask);
    return mask;
  }();
  return requested & ~kUmask;
}

[[noreturn]] void ThrowSystemError(const std::string& what, int error_number) {
  throw OutputError(what + ": " + std::strerror(error_number));
}

}  // namespace

OutputPlan& OutputPlan::Reads(const fs::path& path) {
  std::error_code error;
  if (fs::is_directory(path, error)) {
    for (const fs::directory_entry& entry : fs::recursive_directory_iterator(path, error)) {
      if (entry.is_regular_file(error)) inputs_.push_back(Resolved(entry.path()));
    }
  } else if (!path.empty()) {
    inputs_.push_back(Resolved(path));
  }
  return *this;
}

OutputPlan& OutputPlan::Reads(const std::vector<fs::path>& paths) {
  for (const fs::path& path : paths) Reads(path);
  return *this;
}

OutputPlan& OutputPlan::WritesFile(const fs::path& file) {
  files_.push_back(file);
  return *this;
}

OutputPlan& OutputPlan::WritesFolder(const fs::path& folder) {
  folders_.push_back(folder);
  return *this;
}

OutputPlan& OutputPlan::WritesInto(const fs::path& folder) {
  shared_folders_.push_back(folder);
  return *this;
}

void OutputPlan::Check() const {
  std::vector<fs::path> to_create;
  std::vector<std::pair<fs::path, fs::path>> outputs;  // (as given, resolved)
  for (const fs::path& file : files_) outputs.emplace_back(file, Resolved(file));
  for (const fs::path& folder : folders_) outputs.emplace_back(folder, Resolved(folder));
  for (size_t i = 0; i < outputs.size(); ++i) {
    for (size_t j = 0; j < i; ++j) {
      if (outputs[i].second == outputs[j].second) {
        throw OutputError("cannot write " + Quoted(outputs[i].first) + " twice (it is also " +
                          Quoted(outputs[j].first) + "): give each output its own name");
      }
    }
  }
  for (const fs::path& file : files_) {
    const fs::path resolved = Resolved(file);
    const fs::file_type type = TypeOf(file);
    if (type != fs::file_type::not_found && type != fs::file_type::regular) {
      throw OutputError(
          "cannot write " + Quoted(file) + ": it is " + KindOf(type) +
          ", and rigidcal writes results only to regular files (it would replace it): " +
          "name a file");
    }
    if (std::find(inputs_.begin(), inputs_.end(), resolved) != inputs_.end()) {
      throw OutputError("cannot write " + Quoted(file) + ": it is an input of this run, and the " +
                        "result would destroy it: name another file");
    }
    for (const fs::path& folder : folders_) {
      if (IsInside(resolved, Resolved(folder))) {
        throw OutputError("cannot write " + Quoted(file) + " inside " + Quoted(folder) +
                          ", which this run writes whole: name a file outside it");
      }
    }
    if (const std::string why = WhyParentNotUsable(file, options_.parents, &to_create);
        !why.empty()) {
      throw OutputError("cannot write " + Quoted(file) + ": " + why);
    }
  }
  for (const fs::path& folder : folders_) {
    const fs::path resolved = Resolved(folder);
    for (const fs::path& input : inputs_) {
      if (IsInside(input, resolved)) {
        throw OutputError("cannot write the folder " + Quoted(folder) + ": it holds " +
                          Quoted(input) +
                          ", an input of this run, which writing the folder would " +
                          "destroy: name another folder");
      }
    }
    if (const std::string why = WhyFolderNotWritable(folder, options_); !why.empty()) {
      throw OutputError(why);
    }
    if (const std::string why = WhyParentNotUsable(folder, options_.parents, &to_create);
        !why.empty()) {
      throw OutputError("cannot write the folder " + Quoted(folder) + ": " + why);
    }
  }
  for (const fs::path& folder : shared_folders_) {
    const fs::file_type type = TypeOf(folder);
    if (type != fs::file_type::not_found && type != fs::file_type::directory) {
      throw OutputError("cannot write into " + Quoted(folder) + ": it is " + KindOf(type) +
                        ", not a folder");
    }
    if (type == fs::file_type::not_found) {
      if (const std::string why = WhyParentNotUsable(folder, options_.parents, &to_create);
          !why.empty()) {
        throw OutputError("cannot write the folder " + Quoted(folder) + ": " + why);
      }
    }
  }
  for (const fs::path& parent : to_create) {
    std::error_code error;
    fs::create_directories(parent, error);
    if (error)
      throw OutputError("cannot create the folder " + Quoted(parent) + ": " + error.message());
  }
}

std::string WhyFolderNotWritable(const fs::path& folder, const OutputOptions& options) {
  const fs::file_type type = TypeOf(folder);
  if (type == fs::file_type::not_found) return "";
  if (type != fs::file_type::directory) {
    return "cannot write the folder " + Quoted(folder) + ": it is " + KindOf(type) +
           ", not a folder: name a new or empty folder";
  }
  if (options.force) return "";
  const std::set<std::string> own = ReadManifest(folder);
  std::vector<std::string> foreign;
  std::error_code error;
  for (auto it = fs::recursive_directory_iterator(folder, error);
       !error && it != fs::recursive_directory_iterator(); it.increment(error)) {
    const fs::path relative = it->path().lexically_relative(folder);
    const fs::file_type entry_type = it->symlink_status(error).type();
    if (entry_type == fs::file_type::directory) continue;
    const std::string name = relative.generic_string();
    if (name == kManifestName && entry_type == fs::file_type::regular) continue;
    if (entry_type != fs::file_type::regular || !own.count(name)) foreign.push_back(name);
  }
  if (error) {
    return "cannot write the folder " + Quoted(folder) + ": cannot list what it holds (" +
           error.message() + ")";
  }
  if (foreign.empty()) return "";
  std::string list;
  for (size_t i = 0; i < foreign.size() && i < 3; ++i) list += (i ? ", " : "") + foreign[i];
  if (foreign.size() > 3) list += ", and " + std::to_string(foreign.size() - 3) + " more";
  return "will not write the folder " + Quoted(folder) + ": it holds files that this command " +
         "did not write there (" + list +
         "), which replacing the folder would delete: name a new " +
         "or empty folder, or pass --force to write into it (then only rigidcal's own files are " +
         "replaced and the rest stays)";
}

fs::path MakeStagingFolder(const fs::path& target) {
  std::string name = TemplateBeside(target, ".staging-", "");
  if (::mkdtemp(name.data()) == nullptr) {
    ThrowSystemError("cannot create a staging folder beside " + Quoted(target), errno);
  }
  ::chmod(name.c_str(), CreationMode(0777));
  return name;
}

void CommitFolder(const fs::path& staging, const fs::path& target, const OutputOptions& options) {
  std::error_code ignored;
  try {
    const std::vector<std::string> files = FilesUnder(staging);
    WriteFileAtomically(staging / kManifestName, ManifestText(files));
    const fs::file_type type = TypeOf(target);
    if (type == fs::file_type::not_found) {
      fs::rename(staging, target);
      return;
    }
    if (WhyFolderNotWritable(target, {}).empty()) {
      // Owned: swap whole. rename(2) replaces an empty folder, so the old one goes to a fresh one.
      const fs::path old = MakeStagingFolder(target);
      fs::rename(target, old);
      fs::rename(staging, target);
      fs::remove_all(old, ignored);
      return;
    }
    if (const std::string why = WhyFolderNotWritable(target, options); !why.empty()) {
      throw OutputError(why);
    }
    // --force into a folder that holds other files: replace only our own.
    for (const std::string& name : ReadManifest(target)) {
      if (TypeOf(target / name) == fs::file_type::regular) fs::remove(target / name, ignored);
    }
    for (const std::string& name : files) {
      const fs::path destination = target / name;
      fs::create_directories(destination.parent_path());
      const fs::file_type existing = TypeOf(destination);
      if (existing != fs::file_type::not_found && existing != fs::file_type::regular) {
        throw OutputError("cannot write " + Quoted(destination) + ": it is " + KindOf(existing) +
                          ", not a file this command wrote");
      }
      fs::rename(staging / name, destination);
    }
    WriteFileAtomically(target / kManifestName, ManifestText(files));
    fs::remove_all(staging, ignored);
  } catch (const fs::filesystem_error& e) {
    fs::remove_all(staging, ignored);
    throw OutputError("cannot put the results in place as " + Quoted(target) + ": " +
                      e.code().message());
  } catch (...) {
    fs::remove_all(staging, ignored);
    throw;
  }
}

StagedFolder::StagedFolder(fs::path target, OutputOptions options)
    : target_(std::move(target)), options_(options), staging_(MakeStagingFolder(target_)) {}

StagedFolder::~StagedFolder() {
  if (committed_) return;
  std::error_code ignored;
  fs::remove_all(staging_, ignored);
}

void StagedFolder::Commit() {
  committed_ = true;  // CommitFolder consumes the staging folder, also when it throws
  CommitFolder(staging_, target_, options_);
}

fs::path MakeTemporaryFile(const fs::path& target, const std::string& suffix) {
  std::string name = TemplateBeside(target, ".tmp-", suffix);
  const int fd = ::mkstemps(name.data(), static_cast<int>(suffix.size()));
  if (fd < 0) ThrowSystemError("cannot create a temporary file beside " + Quoted(target), errno);
  ::fchmod(fd, CreationMode(0666));
  ::close(fd);
  return name;
}

void ReplaceFile(const fs::path& temporary, const fs::path& target) {
  std::error_code ignored;
  const fs::file_type type = TypeOf(target);
  if (type != fs::file_type::not_found && type != fs::file_type::regular) {
    fs::remove(temporary, ignored);
    throw OutputError("cannot write " + Quoted(target) + ": it is " + KindOf(type) +
                      ", and rigidcal writes results only to regular files");
  }
  std::error_code error;
  fs::rename(temporary, target, error);
  if (error) {
    fs::remove(temporary, ignored);
    throw OutputError("cannot write " + Quoted(target) + ": " + error.message());
  }
}

void FlushStandardOutput() {
  errno = 0;
  std::cout.flush();  // through stdio (synchronised): the first failure's errno is kept below
  int error_number = errno;
  const bool flushed = std::fflush(stdout) == 0;
  if (error_number == 0) error_number = errno;
  if (!flushed || std::ferror(stdout) || !std::cout) {
    throw OutputError(std::string("cannot write to standard output: ") +
                      (error_number ? std::strerror(error_number) : "the write failed") +
                      " (what was written there is incomplete)");
  }
}

}  // namespace rigidcal::dataset

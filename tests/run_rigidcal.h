#pragma once
// The built `rigidcal` program run from a test, as a user runs it: through the shell, its exit
// code and everything it printed (stdout and stderr together). The test target defines
// RIGIDCAL_BINARY (tests/CMakeLists.txt).
#include <sys/wait.h>

#include <cstdlib>
#include <string>

#include "calib/test/testing.h"
#include "dataset/files.h"

namespace rigidcal::testing {

struct ProgramRun {
  int exit_code;       ///< The program's exit code; 128 + the signal when a signal killed it.
  std::string output;  ///< stdout and stderr together.
};

/// Runs `rigidcal ARGUMENTS`, with `environment` (e.g. "SLURM_ARRAY_TASK_ID=2") before it.
inline ProgramRun RunRigidcal(const std::string& arguments, const std::string& environment = "") {
  const std::filesystem::path log = TestTempPath("rigidcal.log");
  const std::string command = environment + " " + std::string(RIGIDCAL_BINARY) + " " + arguments +
                              " > " + log.string() + " 2>&1";
  const int status = std::system(command.c_str());
  const int exit_code = WIFSIGNALED(status) ? 128 + WTERMSIG(status) : WEXITSTATUS(status);
  return {exit_code, dataset::ReadTextFile(log)};
}

}  // namespace rigidcal::testing

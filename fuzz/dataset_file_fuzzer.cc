// libFuzzer target for the readers of outside input in dataset/: the fuzzer's
// bytes become one file of a dataset folder (RIGIDCAL_FUZZ_FILE: dataset.yaml, touches.csv,
// captures.csv, camera.yaml, truth.yaml) or a calibration.yaml, beside the example dataset's other
// files, and the reader runs on it. Refusing the input is the reader's job (any exception: the
// program turns it into exit 2 with the message); a crash, a sanitizer report, a hang or a leak is
// a bug. Built with clang: -DRIGIDCAL_FUZZ=ON (fuzz/CMakeLists.txt), run by .ci/fuzz.sh.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>

#include "dataset/calibration_file.h"
#include "dataset/dataset.h"

namespace {

namespace fs = std::filesystem;

// A folder of this process with the example dataset's files, made once.
const fs::path& Folder() {
  static const fs::path folder = [] {
    const fs::path made =
        fs::temp_directory_path() / ("rigidcal-fuzz-" + std::to_string(::getpid()));
    fs::create_directories(made);
    for (const char* name :
         {"dataset.yaml", "touches.csv", "captures.csv", "camera.yaml", "truth.yaml"}) {
      fs::copy_file(fs::path(RIGIDCAL_EXAMPLE_DATASET) / name, made / name,
                    fs::copy_options::overwrite_existing);
    }
    return made;
  }();
  return folder;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string file_name = RIGIDCAL_FUZZ_FILE;
  const fs::path file = Folder() / file_name;
  const std::string original = [&] {
    std::ifstream in(fs::path(RIGIDCAL_EXAMPLE_DATASET) / file_name, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }();
  std::ofstream(file, std::ios::binary | std::ios::trunc)
      .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  try {
    if (file_name == "calibration.yaml") {
      rigidcal::dataset::ReadCalibrationFile(file);
    } else if (file_name == "camera.yaml") {
      rigidcal::dataset::ReadCameraYaml(file);
    } else if (file_name == "truth.yaml") {
      rigidcal::dataset::ReadTruth(file);
    } else {
      rigidcal::dataset::ReadDataset(Folder());
    }
  } catch (const std::exception&) {
    // Refused: what the program reports with exit 2.
  }
  if (!original.empty()) std::ofstream(file, std::ios::binary | std::ios::trunc) << original;
  return 0;
}

// rigidcal: rigid 3-D calibration of the dVRK, and its validation harness. See README.md.
#include <filesystem>
#include <iostream>

#include "calib/version.h"
#include "cli/commands.h"
#include "dataset/dataset.h"
#include "dataset/outputs.h"

int main(int argc, char** argv) {
  CLI::App app{
      "rigidcal: rigid 3-D calibration of the da Vinci Research Kit (PSM1, PSM2, ECM and its "
      "RGB-D\n"
      "camera) by board touches and RGB-D, with a simulated cell to validate it against ground "
      "truth."};
  app.set_version_flag("--version", std::string("rigidcal ") + rigidcal::Version() + " (" +
                                        rigidcal::SourceRevision() + ")");
  app.require_subcommand(1);
  rigidcal::cli::AddSimulateCommand(app);
  rigidcal::cli::AddRenderCommand(app);
  rigidcal::cli::AddCalibrateCommand(app);
  rigidcal::cli::AddEvaluateCommand(app);
  rigidcal::cli::AddSynthesizeCommand(app);
  rigidcal::cli::AddExportCommand(app);
  rigidcal::cli::AddBenchCommand(app);
  rigidcal::cli::AddSweepCommand(app);
  rigidcal::cli::AddMergeCommand(app);
  rigidcal::cli::AddPlotCommand(app);
  rigidcal::cli::AddBudgetCommand(app);
  rigidcal::cli::AddRecordCommand(app);
  rigidcal::cli::AddSimNodeCommand(app);
  rigidcal::cli::AddImportCommand(app);
  rigidcal::cli::AddGuideCommand(app);
  try {
    app.parse(argc, argv);
    // A result printed to a full disk or a closed pipe is a failed run, not exit 0 with a short file.
    rigidcal::dataset::FlushStandardOutput();
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  } catch (const rigidcal::cli::CalibrationFailed& e) {
    std::cerr << "rigidcal: " << e.headline() << ":\n";
    for (const std::string& reason : e.reasons()) std::cerr << "  - " << reason << "\n";
    return 1;
  } catch (const rigidcal::dataset::InputError& e) {
    std::cerr << "rigidcal: error: " << e.what() << "\n";
    return 2;
  } catch (const rigidcal::dataset::OutputError& e) {
    std::cerr << "rigidcal: error: " << e.what() << "\n";
    return 2;
  } catch (const std::filesystem::filesystem_error& e) {
    // The library's "filesystem error: ..." said in the project's words: what, where.
    std::cerr << "rigidcal: error: " << e.code().message();
    if (!e.path1().empty()) std::cerr << ": '" << e.path1().string() << "'";
    if (!e.path2().empty()) std::cerr << " (and '" << e.path2().string() << "')";
    std::cerr << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "rigidcal: error: " << e.what() << "\n";
    return 2;
  }
  return 0;
}

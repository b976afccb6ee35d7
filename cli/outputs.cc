// The flags every writing command shares (dataset/outputs.h is the policy behind them).
#include <algorithm>
#include <cctype>

#include "cli/commands.h"

namespace rigidcal::cli {

void AddOutputFlags(CLI::App* command, dataset::OutputOptions* options) {
  command->add_flag("--force", options->force,
                    "write into an output folder that holds other files (only rigidcal's own files "
                    "are replaced; the rest stays)");
  command->add_flag("--parents", options->parents, "create the outputs' missing parent folders");
}

CLI::Option* AddSeedOption(CLI::App* command, std::uint64_t* seed, const std::string& help) {
  return command->add_option("--seed", *seed, help)
      ->check(CLI::Validator(
          [](const std::string& text) -> std::string {
            const bool digits = !text.empty() && text.size() <= 20 &&
                                std::all_of(text.begin(), text.end(),
                                            [](unsigned char c) { return std::isdigit(c) != 0; });
            if (!digits)
              return "a seed is a non-negative integer (0 to 2^64 - 1), not '" + text + "'";
            return "";
          },
          "SEED"))
      ->capture_default_str();
}

}  // namespace rigidcal::cli

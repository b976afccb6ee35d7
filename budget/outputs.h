#pragma once
// What `rigidcal budget` writes (the format is in budget/README.md):
//   budget.json           every number, with its interval and the run's inputs
//   budget.md             the tables a reader starts with
//   budget-<benchmark>.png  the stacked bars: each method's default error in shares by source
//   trials.csv            every trial's rows (sweep/rows.h's columns after condition, source, seed)

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "budget/budget.h"

namespace rigidcal::budget {

/// The methods the Markdown tables show (all are in budget.json): the paper's method, Tsai-Lenz on
/// the paper's protocol, Tsai-Lenz on depth and the practitioner's refined ChArUco baseline,
/// those of them the budget has (all its methods when it has none of them).
std::vector<std::string> HeadlineMethods(const Budget& budget);

nlohmann::json BudgetJson(const Budget& budget);
std::string BudgetMarkdown(const Budget& budget);
/// The trials' table: a header, then one line per row of every outcome.
std::string TrialsCsv(const std::vector<TrialOutcome>& outcomes);

/// Writes every file into `folder` (which exists); returns budget.json's content.
nlohmann::json WriteBudgetOutputs(const Budget& budget, const std::vector<TrialOutcome>& outcomes,
                                  const std::filesystem::path& folder);

}  // namespace rigidcal::budget

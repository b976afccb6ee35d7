#include "sweep/sweep_config.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <set>
#include <sstream>

#include "dataset/dataset.h"
#include "dataset/yaml_io.h"
#include "sim/analytic_sensor.h"
#include "sweep/cell_parameters.h"

namespace rigidcal::sweep {
namespace {

bool ReadBool(const YAML::Node& node, const dataset::YamlContext& context) {
  const std::string text = dataset::ReadString(node, context);
  if (text == "true") return true;
  if (text == "false") return false;
  context.Fail(node, "'" + text + "' is not true or false");
}

// A level the knob's own file reader would refuse (a negative noise, a non-positive imager
// parameter) is refused here, before any trial runs.
void CheckLevel(const sim::NoiseKnob& knob, double level, const YAML::Node& node,
                const dataset::YamlContext& context) {
  if (knob.must_be_positive && !(level > 0)) context.Fail(node, "levels must be > 0");
  if (!knob.may_be_negative && level < 0) context.Fail(node, "levels must be >= 0 (a noise level)");
  if (&knob == sim::FindNoiseKnob("board_print_scale")) {
    if (const std::string why = sim::WhyInvalidPrintScale(level); !why.empty()) {
      context.Fail(node, "levels " + why);
    }
  }
  // A subnormal level (below 2.2e-308) means nothing physical and does not survive the tables'
  // text round trip on every reader.
  if (level != 0 && std::abs(level) < std::numeric_limits<double>::min()) {
    context.Fail(
        node, "level " + node.Scalar() + " is too small to be a level (|level| < 2.2e-308): use 0");
  }
}

std::uint64_t Fnv1a64(const std::string& text) {
  std::uint64_t hash = 0xcbf29ce484222325ull;
  for (unsigned char c : text) {
    hash ^= c;
    hash *= 0x100000001b3ull;
  }
  return hash;
}

}  // namespace

SweepConfig LoadSweepConfig(const std::filesystem::path& file) {
  const YAML::Node root = dataset::LoadYamlFile(file);
  const dataset::YamlContext context{file, ""};
  if (!root.IsMap()) context.Fail(root, "expected a map (sweep/README.md gives the format)");
  dataset::RejectUnknownKeys(
      root,
      {"cell", "others", "seed", "trials", "sensor", "benchmarks", "quick_benchmarks", "sources"},
      context);

  SweepConfig config;
  config.cell = sim::DefaultSimulationConfig();
  if (const YAML::Node cell = root["cell"]) {
    std::filesystem::path cell_file = dataset::ReadString(cell, context.Child("cell"));
    if (cell_file.is_relative()) cell_file = file.parent_path() / cell_file;
    config.cell_file = cell_file.lexically_normal();
    try {
      config.cell = sim::LoadSimulationConfig(config.cell_file);
    } catch (const std::exception& e) {
      context.Child("cell").Fail(cell, e.what());
    }
  }
  if (const YAML::Node others = root["others"]) {
    const std::string text = dataset::ReadString(others, context.Child("others"));
    if (text != "as_configured" && text != "zero") {
      context.Child("others").Fail(others, "'" + text + "' is not as_configured or zero");
    }
    config.others_zero = text == "zero";
  }
  if (const YAML::Node seed = root["seed"]) {
    const int value = dataset::ReadInteger(seed, context.Child("seed"));
    if (value < 0) context.Child("seed").Fail(seed, "must be >= 0");
    config.seed = static_cast<std::uint64_t>(value);
  }
  if (const YAML::Node trials = root["trials"]) {
    config.trials = dataset::ReadInteger(trials, context.Child("trials"));
    if (config.trials < 1) context.Child("trials").Fail(trials, "must be >= 1");
  }
  if (const YAML::Node sensor = root["sensor"]) {
    const std::string text = dataset::ReadString(sensor, context.Child("sensor"));
    if (text == "analytic") {
      config.sensor = bench::SensorMode::kAnalytic;
    } else if (text == "rendered") {
      config.sensor = bench::SensorMode::kRendered;
    } else {
      context.Child("sensor").Fail(sensor,
                                   "'" + text + "' is not analytic (fast mode) or rendered");
    }
  }
  if (const YAML::Node benchmarks = root["benchmarks"]) {
    const dataset::YamlContext at = context.Child("benchmarks");
    if (!benchmarks.IsSequence()) at.Fail(benchmarks, "expected a list of benchmark names");
    std::set<std::string> named;
    for (size_t i = 0; i < benchmarks.size(); ++i) {
      const std::string name = dataset::ReadString(benchmarks[i], at);
      const auto& known = BenchmarkNames();
      if (std::find(known.begin(), known.end(), name) == known.end()) {
        at.Fail(benchmarks[i],
                "unknown benchmark '" + name + "' (grasping, dual_arm, spiral or moving_ecm)");
      }
      if (!named.insert(name).second) at.Fail(benchmarks[i], "'" + name + "' named twice");
    }
    // Report order, whatever the file's order: the rows do not depend on how the list was written.
    for (const std::string& name : BenchmarkNames()) {
      if (named.count(name)) config.benchmarks.push_back(name);
    }
  }
  if (const YAML::Node quick = root["quick_benchmarks"]) {
    config.quick_benchmarks = ReadBool(quick, context.Child("quick_benchmarks"));
  }

  const YAML::Node sources = dataset::Require(root, "sources", context);
  const dataset::YamlContext at = context.Child("sources");
  if (!sources.IsMap() || sources.size() == 0) {
    at.Fail(sources,
            "expected a map from noise knob (sim/config.h, models/cell.yaml) or cell parameter "
            "(sweep/cell_parameters.h) to its levels");
  }
  for (const auto& entry : sources) {
    const std::string knob_name = entry.first.as<std::string>();
    const sim::NoiseKnob* knob = sim::FindNoiseKnob(knob_name);
    const CellParameter* parameter = FindCellParameter(knob_name);
    if (!knob && !parameter) {
      std::string names;
      for (const sim::NoiseKnob& k : sim::NoiseKnobs())
        names += std::string(names.empty() ? "" : ", ") + k.name;
      std::string parameters;
      for (const CellParameter& p : CellParameters())
        parameters += std::string(parameters.empty() ? "" : ", ") + p.name;
      at.Fail(entry.first, "unknown noise knob or cell parameter '" + knob_name +
                               "' (a knob: " + names + "; a parameter: " + parameters + ")");
    }
    const dataset::YamlContext knob_at = at.Child(knob_name);
    // A sweep of a knob that the fast mode's sensor model leaves out would draw flat lines that
    // look like a finding.
    const std::vector<std::string> ignored = sim::KnobsWithoutEffectInAnalyticMode();
    if (config.sensor == bench::SensorMode::kAnalytic &&
        std::find(ignored.begin(), ignored.end(), knob_name) != ignored.end()) {
      at.Fail(entry.first,
              "'" + knob_name +
                  "' has no effect in the analytic sensor mode (it acts on the rendered "
                  "depth image's validity; docs/fast-mode.md): use sensor: rendered");
    }
    NoiseSource source{knob_name, dataset::ReadNumbers(entry.second, knob_at)};
    if (source.levels.empty()) knob_at.Fail(entry.second, "no level");
    for (size_t i = 0; i < source.levels.size(); ++i) {
      if (knob) {
        CheckLevel(*knob, source.levels[i], entry.second[i], knob_at);
      } else {
        // The level must give a cell: a distance the ECM can reach, a baseline of a stereo cell.
        sim::SimulationConfig cell = config.cell;
        try {
          parameter->set(cell, source.levels[i]);
        } catch (const std::invalid_argument& e) {
          knob_at.Fail(entry.second[i], e.what());
        }
      }
      for (size_t j = 0; j < i; ++j) {
        if (source.levels[j] == source.levels[i])
          knob_at.Fail(entry.second[i], "a level given twice");
      }
    }
    config.sources.push_back(std::move(source));
  }
  return config;
}

std::string CanonicalText(const SweepConfig& config) {
  std::ostringstream text;
  text << "seed: " << config.seed << "\n"
       << "trials: " << config.trials << "\n"
       << "sensor: " << bench::SensorModeName(config.sensor) << "\n"
       << "others: " << (config.others_zero ? "zero" : "as_configured") << "\n"
       << "benchmarks: [";
  for (size_t i = 0; i < config.benchmarks.size(); ++i) {
    text << (i ? ", " : "") << config.benchmarks[i];
  }
  text << "]\nquick_benchmarks: " << (config.quick_benchmarks ? "true" : "false") << "\nsources:\n";
  for (const NoiseSource& source : config.sources) {
    text << "  " << source.knob << ": [";
    for (size_t i = 0; i < source.levels.size(); ++i) {
      text << (i ? ", " : "") << dataset::YamlNumber(source.levels[i]);
    }
    text << "]\n";
  }
  text << "cell:\n";
  std::istringstream cell(sim::SimulationConfigYaml(config.cell));
  for (std::string line; std::getline(cell, line);) text << "  " << line << "\n";
  return text.str();
}

std::string ConfigId(const SweepConfig& config) {
  char id[17];
  std::snprintf(id, sizeof id, "%016llx",
                static_cast<unsigned long long>(Fnv1a64(CanonicalText(config))));
  return id;
}

sim::SimulationConfig TrialCell(const SweepConfig& config, const std::string& knob, double level) {
  sim::SimulationConfig cell = config.cell;
  if (config.others_zero) {
    for (const sim::NoiseKnob& k : sim::NoiseKnobs()) {
      if (!k.must_be_positive) cell.noise.*k.member = 0;  // the imager's f and B stay
    }
  }
  if (const CellParameter* parameter = FindCellParameter(knob)) {
    parameter->set(cell, level);
    return cell;
  }
  const sim::NoiseKnob* found = sim::FindNoiseKnob(knob);
  if (!found) throw std::invalid_argument("unknown noise knob or cell parameter '" + knob + "'");
  cell.noise.*found->member = level;
  return cell;
}

}  // namespace rigidcal::sweep

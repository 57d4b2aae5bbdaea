// Loading the setplays and scenarios of an evaluation.
#include "eval_inputs.hpp"

#include <algorithm>
#include <filesystem>
#include <iostream>

#include "command.hpp"
#include "io.hpp"
#include "setplay/core/json.hpp"

namespace setplay::cli {
namespace fs = std::filesystem;

std::string sibling_scenario(const std::string& file) {
  if (file == "-") return {};
  fs::path scenario = file;
  if (scenario.extension() != ".setplay") return {};
  scenario.replace_extension(".scenario.json");
  std::error_code error;
  return fs::is_regular_file(scenario, error) ? scenario.string() : std::string();
}

ScenarioChoice choose_scenario(const std::string& file, const std::string& given) {
  if (!given.empty()) return {given, "--scenario"};
  if (std::string sibling = sibling_scenario(file); !sibling.empty()) return {std::move(sibling), "beside the file"};
  return {"", "none given and none beside the file: the default scenario, the step-0 positions"};
}

bool load_scenario_file(const std::string& path, eval::ScenarioFile& out) {
  const Result<std::string> text = read_input(path);
  if (!text) {
    std::cerr << "setplay: " << text.error().message << '\n';
    return false;
  }
  Result<eval::ScenarioFile> file = eval::parse_scenario_file(*text);
  if (!file) {
    std::cerr << display_name(path) << ": error: " << describe(file.error()) << '\n';
    return false;
  }
  if (Result<void> strategy = preview::load_strategy(file->scenario, path); !strategy) {
    std::cerr << display_name(path) << ": error: " << describe(strategy.error()) << '\n';
    return false;
  }
  out = std::move(*file);
  return true;
}

bool load_eval_inputs(const std::string& path, const std::string& scenario_file, EvalInputs& inputs) {
  // The files: FILE itself, or DIR's *.setplay in name order.
  std::vector<std::string> paths;
  std::error_code ec;
  if (path != "-" && fs::is_directory(path, ec)) {
    for (const auto& entry : fs::directory_iterator(path, ec))
      if (entry.path().extension() == ".setplay") paths.push_back(entry.path().string());
    std::sort(paths.begin(), paths.end());
    if (paths.empty()) {
      std::cerr << "setplay: " << path << ": no .setplay files in this folder\n";
      return false;
    }
  } else {
    paths.push_back(path);
  }

  std::optional<eval::ScenarioFile> shared;
  if (!scenario_file.empty()) {
    shared.emplace();
    if (!load_scenario_file(scenario_file, *shared)) return false;
  }
  std::vector<std::string> loaded_paths;
  for (const std::string& file_path : paths) {
    auto source = load_source(file_path, std::cerr);
    if (!source) return false;
    if (has_errors(source->parsed.diagnostics)) {
      print_diagnostics(std::cerr, source->name, source->text, source->parsed.diagnostics);
      return false;
    }
    inputs.sources.push_back(std::move(*source));
    loaded_paths.push_back(file_path);
  }
  for (std::size_t k = 0; k < inputs.sources.size(); ++k) {
    const SourceFile& source = inputs.sources[k];
    const std::string& file_path = loaded_paths[k];
    std::optional<eval::ScenarioFile> own;
    std::string scenario_name = "default";
    if (shared) {
      scenario_name = fs::path(scenario_file).filename().string();
    } else if (file_path != "-") {
      const std::string sibling = sibling_scenario(file_path);
      if (!sibling.empty()) {
        own.emplace();
        if (!load_scenario_file(sibling, *own)) return false;
        scenario_name = fs::path(sibling).filename().string();
      }
    }
    for (const Setplay& setplay : source.parsed.document.setplays) {
      eval::EvalCase c;
      c.file = source.name;
      c.setplay = &setplay;
      c.scenario_name = scenario_name;
      if (shared || own) {
        const eval::ScenarioFile& scenario = shared ? *shared : *own;
        c.scenario = scenario.scenario;
        c.variations = scenario.variations;
      } else {
        const FieldProfile* profile = find_profile(choose_profile(source, file_path, "").name);
        c.scenario = preview::default_scenario(setplay, *profile);
      }
      inputs.cases.push_back(std::move(c));
    }
  }

  return true;
}

}  // namespace setplay::cli

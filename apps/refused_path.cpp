#include "apps/refused_path.hpp"

#include <algorithm>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

#include "fprm/io/atomic_file.hpp"

namespace fprm::cli {

namespace fs = std::filesystem;

namespace {

std::string file_text(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::string first_problem(const std::string& report_text) {
  const nlohmann::json report = nlohmann::json::parse(report_text, nullptr, false);
  if (!report.is_object() || !report.contains("problems")) return "no readable report";
  const nlohmann::json& problems = report["problems"];
  if (!problems.is_array() || problems.empty() || !problems[0].is_object())
    return "the report names no problem";
  const nlohmann::json& problem = problems[0];
  const nlohmann::json& waypoint = problem.contains("waypoint") ? problem["waypoint"] : nullptr;
  const nlohmann::json& what = problem.contains("problem") ? problem["problem"] : nullptr;
  return "waypoint " + (waypoint.is_number_unsigned() ? waypoint.dump() : std::string("?")) + ": " +
         (what.is_string() ? what.get<std::string>() : std::string("?"));
}

}  // namespace

std::string refused_directory(const std::string& log) {
  const fs::path p(log);
  return (p.parent_path() / (p.stem().string() + ".refused")).string();
}

RefusedPath keep_refused_path(const std::string& directory, const std::string& planner, int seed,
                              const std::string& path_file, const std::string& report_file) {
  std::string name = planner;
  std::replace(name.begin(), name.end(), ':', '-');
  name += ".seed" + std::to_string(seed);
  const std::string report = file_text(report_file);
  RefusedPath refused{(fs::path(directory) / (name + ".path.json")).string(),
                      first_problem(report)};
  try {
    fs::create_directories(directory);
    write_text_file_atomically(refused.kept, file_text(path_file));
    write_text_file_atomically((fs::path(directory) / (name + ".validate.json")).string(), report);
  } catch (const std::exception& error) {
    refused.kept = std::string("nowhere: ") + error.what();
  }
  return refused;
}

}  // namespace fprm::cli

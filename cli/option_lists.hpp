#pragma once
// Command-line options shared by the subcommands: parsing of list-valued ones, their defaults,
// and the --data option.

#include <fmt/format.h>

#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "core/data/category.hpp"
#include "core/data/dataset.hpp"

namespace motbench::cli {

// "a,b,,c" -> {"a", "b", "c"}.
inline std::vector<std::string> comma_list(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

// "car,pedestrian" -> the classes; UsageError naming `option` for an unknown class.
inline std::vector<Category> class_list(const std::string& text, const std::string& option) {
  std::vector<Category> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find(',', start), text.size());
    const std::string name = text.substr(start, end - start);
    const std::optional<Category> c = parse_tracked_category(name);
    if (!c)
      throw UsageError(
          fmt::format("{}: unknown class '{}' (car, pedestrian, cyclist)", option, name));
    out.push_back(*c);
    start = end + 1;
  }
  return out;
}

// --data: where the real datasets are, for every command that reads them.
inline void add_data_root_option(CLI::App& command, std::string& data) {
  command.add_option("--data", data,
                     "folder holding kitti/ and vod/ (default: $MOTBENCH_DATA or ../shared/data)");
}

// The help of --dataset, for the commands that take a synthetic dataset as well as files.
inline constexpr const char* kDatasetHelp =
    "kitti, vod (real data, $MOTBENCH_DATA or ../shared/data), synthetic (built in; the default) "
    "or a folder in KITTI layout";

// --detections when not given: the dataset's first source that is not its labels.
inline std::string default_source(const Dataset& dataset) {
  for (const std::string& s : dataset.detection_sources())
    if (s != "labels") return s;
  return "labels";
}

}  // namespace motbench::cli

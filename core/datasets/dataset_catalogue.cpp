#include "core/datasets/dataset_catalogue.hpp"

#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>

#include "core/data/kitti_layout_dataset.hpp"
#include "core/io/input_error.hpp"

// The synthetic benchmark is built in core/sim; the catalogue offers it once that part exists.
#if __has_include("core/sim/synthetic_dataset.hpp")
#include "core/sim/synthetic_dataset.hpp"
#define MOTBENCH_HAS_SYNTHETIC 1
#else
#define MOTBENCH_HAS_SYNTHETIC 0
#endif

namespace motbench {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void fail(const std::string& what) {
  throw InputError("", "", "dataset", what);
}

std::unique_ptr<Dataset> open_real(const std::string& name, const std::string& data_root,
                                   const DatasetProfile& profile) {
  const fs::path dir = fs::path(data_root) / name;
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    fail(
        fmt::format("dataset {} needs its data at {}, which is absent (set MOTBENCH_DATA or "
                    "--data to the folder holding kitti/ and vod/)",
                    name, dir.string()));
  return std::make_unique<KittiLayoutDataset>(
      KittiLayout{name, dir.string(), profile.convention, profile.protocol});
}

}  // namespace

std::string find_data_root() {
  if (const char* env = std::getenv("MOTBENCH_DATA"); env && *env) return env;
  std::error_code ec;
  for (fs::path dir = fs::current_path(ec); !ec && !dir.empty(); dir = dir.parent_path()) {
    if (fs::is_directory(dir / "shared" / "data", ec)) return (dir / "shared" / "data").string();
    if (dir == dir.parent_path()) break;
  }
  return "../shared/data";
}

std::vector<std::string> builtin_dataset_names() {
  return {"kitti", "vod", "synthetic"};
}

bool synthetic_dataset_available() {
  return MOTBENCH_HAS_SYNTHETIC;
}

bool is_data_root_dataset(const std::string& name) {
  return name == "kitti" || name == "vod";
}

std::unique_ptr<Dataset> open_dataset(const std::string& name_or_dir,
                                      const std::string& data_root) {
  if (name_or_dir == "kitti") return open_real("kitti", data_root, kitti_profile());
  if (name_or_dir == "vod") return open_real("vod", data_root, vod_profile());
  if (name_or_dir == "synthetic") {
#if MOTBENCH_HAS_SYNTHETIC
    return make_synthetic_dataset();
#else
    fail("dataset synthetic is unavailable: this build has no synthetic benchmark (core/sim)");
#endif
  }
  std::error_code ec;
  if (!fs::is_directory(name_or_dir, ec))
    fail(
        fmt::format("unknown dataset '{}': expected kitti, vod, synthetic or a folder in KITTI "
                    "layout",
                    name_or_dir));
  const fs::path dir = fs::path(name_or_dir).lexically_normal();
  std::string name = dir.filename().string();
  if (name.empty()) name = dir.parent_path().filename().string();
  return std::make_unique<KittiLayoutDataset>(detect_kitti_layout(dir.string(), name));
}

DatasetProfile dataset_profile(const std::string& name_or_dir, const Dataset& dataset) {
  if (name_or_dir == "kitti") return kitti_profile();
  if (name_or_dir == "vod") return vod_profile();
  if (name_or_dir == "synthetic") return synthetic_profile();
  const fs::path file = fs::path(name_or_dir) / "dataset.json";
  std::error_code ec;
  std::optional<std::vector<SourceProfile>> declared;
  if (fs::is_regular_file(file, ec)) declared = read_folder_profile_file(file.string());
  return folder_profile(name_or_dir, dataset.protocol(), dataset.convention(),
                        dataset.detection_sources(), declared);
}

}  // namespace motbench

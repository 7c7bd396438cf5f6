#pragma once
// DatasetCatalogue: datasets by the short names every command uses — `kitti` and `vod` (real
// data under the data root), `synthetic` (built in, no files) — or by a folder in KITTI layout,
// and the profile of each (dataset_profile.hpp).

#include <memory>
#include <string>
#include <vector>

#include "core/data/dataset.hpp"
#include "core/datasets/dataset_profile.hpp"

namespace motbench {

// Where the real data is: $MOTBENCH_DATA when set, else the first `shared/data` folder found
// beside the current directory or one of its parents (the repository keeps it at
// ../shared/data), else "../shared/data".
std::string find_data_root();

// "kitti", "vod", "synthetic".
std::vector<std::string> builtin_dataset_names();

// Whether this build has the synthetic benchmark (core/sim).
bool synthetic_dataset_available();

// `kitti` = DATA_ROOT/kitti, `vod` = DATA_ROOT/vod, `synthetic` = the built-in benchmark; any
// other name is a folder in KITTI layout (View-of-Delft convention when it holds
// frames_info.json). Throws InputError (field "dataset") for an unknown name, absent data, or
// a folder that is not a dataset.
std::unique_ptr<Dataset> open_dataset(const std::string& name_or_dir, const std::string& data_root);

// Whether `name` is a real dataset under the data root (kitti, vod), which a run may skip when
// its data is absent; a folder the user names must exist.
bool is_data_root_dataset(const std::string& name);

// The profile of the dataset `open_dataset(name_or_dir, ...)` opened: built in for kitti, vod and
// synthetic; a folder's from its dataset.json when it has one (folder_profile). Throws
// InputError for a bad dataset.json.
DatasetProfile dataset_profile(const std::string& name_or_dir, const Dataset& dataset);

}  // namespace motbench

#pragma once
// The JSON form of AB3DMOT's metrics for one class, with evaluate.py's names: "sAMOTA", "AMOTA",
// "AMOTP", the values at the best-MOTA threshold ("threshold", "sMOTA", "MOTA", "MOTP", ...,
// "tp", "fp", "fn", "id_switches", "fragments", ...) and "curves", one row per recall point
// ("threshold", "recall_point" and the same values).

#include <nlohmann/json.hpp>

#include "core/eval/samota.hpp"

namespace motbench {

nlohmann::ordered_json samota_values_to_json(const SamotaValues& values);
nlohmann::ordered_json samota_to_json(const Samota& samota);

}  // namespace motbench

#pragma once
// Parses one JSON document read from a file (or an embedded copy of one), turning nlohmann's
// exceptions into an InputError that names the origin and the byte where the syntax broke.

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

namespace motbench {

// A syntax error is reported at "byte N" (1-based, N = length + 1 for a cut-off document); a
// number beyond double (1e999) has no position.
nlohmann::json parse_json_document(const std::string& origin, std::string_view text);

}  // namespace motbench

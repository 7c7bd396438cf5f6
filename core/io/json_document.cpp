#include "core/io/json_document.hpp"

#include "core/io/input_error.hpp"

namespace motbench {

nlohmann::json parse_json_document(const std::string& origin, std::string_view text) {
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(origin, "byte " + std::to_string(e.byte), "", "not valid JSON");
  } catch (const nlohmann::json::exception& e) {
    throw InputError(origin, "", "", std::string("not valid JSON: ") + e.what());
  }
}

}  // namespace motbench

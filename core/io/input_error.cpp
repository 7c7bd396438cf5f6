#include "core/io/input_error.hpp"

namespace motbench {

namespace {
std::string compose(const std::string& file, const std::string& where, const std::string& field,
                    const std::string& what) {
  std::string s = file.empty() ? std::string("<input>") : file;
  if (!where.empty()) s += (where[0] == '/' ? " at " : ":") + where;
  s += ": ";
  if (!field.empty()) s += "field '" + field + "': ";
  return s + what;
}
}  // namespace

InputError::InputError(std::string file, std::string where, std::string field,
                       const std::string& what)
    : std::runtime_error(compose(file, where, field, what)),
      file_(std::move(file)),
      where_(std::move(where)),
      field_(std::move(field)),
      message_(what) {}

}  // namespace motbench

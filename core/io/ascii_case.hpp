#pragma once
// Case folding for names a user types (metric names, option values): ASCII only, so a name
// compares the same in every locale.

#include <string>
#include <string_view>

namespace motbench {

inline std::string to_lower_ascii(std::string_view s) {
  std::string out(s);
  for (char& c : out)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return out;
}

}  // namespace motbench

#include "core/io/text_file.hpp"

#include <unistd.h>

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/io/input_error.hpp"

namespace motbench {

std::string read_text_file(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw InputError(path, "", "", "is a directory, expected a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "", "", "cannot be opened for reading");
  // A regular file is read in one go into a buffer of its size: a growing stream buffer
  // would copy a large file several times. Pipes and other files fall back to streaming.
  if (const auto size = fs::file_size(path, ec); !ec && fs::is_regular_file(path, ec)) {
    std::string content(size, '\0');
    in.read(content.data(), static_cast<std::streamsize>(size));
    if (in.bad() || static_cast<std::uintmax_t>(in.gcount()) != size)
      throw InputError(path, "", "", "read failed");
    return content;
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw InputError(path, "", "", "read failed");
  return std::move(ss).str();
}

namespace {
std::atomic<bool> writes_discarded{false};
}  // namespace

void discard_file_writes() {
  writes_discarded = true;
}

void write_file_atomically(const std::string& path, std::string_view content) {
  if (!writes_discarded) write_own_file_atomically(path, content);
}

void write_own_file_atomically(const std::string& path, std::string_view content) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  if (target.has_parent_path()) fs::create_directories(target.parent_path());
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(path, "", "", "cannot be opened for writing");
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    if (!out) {
      std::error_code ec;
      fs::remove(tmp, ec);
      throw InputError(path, "", "", "write failed");
    }
  }
  fs::rename(tmp, target);
}

}  // namespace motbench

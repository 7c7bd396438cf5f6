#pragma once
// Whole text files: read into memory in one go, and written so that a reader never sees half a
// file.

#include <string>
#include <string_view>

namespace motbench {

// Whole file into memory (one read); throws InputError when it cannot be read or is a directory.
std::string read_text_file(const std::string& path);

// Writes `content` to a temporary file beside `path` and renames it over `path`, so a reader
// never sees half a file. Creates missing parent directories.
void write_file_atomically(const std::string& path, std::string_view content);
// From now on write_file_atomically writes nothing: this process is a rank of an MPI job other
// than rank 0, which writes the job's files (optim/distributed/cluster.hpp).
void discard_file_writes();
// The same write for a file of this process's own, not an output of the job (an external
// tracker's input in its private folder): written on every rank.
void write_own_file_atomically(const std::string& path, std::string_view content);

}  // namespace motbench

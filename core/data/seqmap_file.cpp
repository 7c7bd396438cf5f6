#include "core/data/seqmap_file.hpp"

#include <set>

#include "core/io/text_file.hpp"
#include "core/io/text_table.hpp"

namespace motbench {

std::vector<SeqmapEntry> parse_seqmap(const std::string& path, std::string_view content) {
  std::vector<SeqmapEntry> entries;
  std::set<std::string, std::less<>> seen;
  TextTable t(path, content, ' ');
  while (t.next()) {
    static constexpr std::string_view kColumns[] = {"sequence", "empty", "first frame", "frames"};
    t.expect_columns(4, 4, kColumns);
    SeqmapEntry e;
    e.sequence = std::string(t.text(0));
    if (!seen.insert(e.sequence).second) t.fail("sequence", "'" + e.sequence + "' is listed twice");
    if (t.integer(2, "first frame") != 0) t.fail("first frame", "must be 0");
    const long n = t.integer(3, "frames");
    if (n <= 0) t.fail("frames", "must be positive");
    e.num_frames = static_cast<std::size_t>(n);
    entries.push_back(std::move(e));
  }
  return entries;
}

std::vector<SeqmapEntry> read_seqmap_file(const std::string& path) {
  return parse_seqmap(path, read_text_file(path));
}

}  // namespace motbench

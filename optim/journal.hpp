#pragma once
// Journal: a study's evaluations as JSON lines (a header line, then one evaluation per line,
// flushed as it is written), so a killed study resumes with nothing lost or evaluated twice.

#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "optim/scores.hpp"

namespace motbench {

struct JournalEntry {
  std::string stage;  // "train", "holdout", "baseline", "fold-2/train", ...
  // The parameter values evaluated; nothing for the unmodified configuration (the defaults).
  std::optional<std::vector<double>> point;
  Scores scores;
  double seconds = 0;  // time the evaluation took

  bool operator==(const JournalEntry&) const = default;
};

nlohmann::json to_json(const JournalEntry& e);

// FNV-1a of `text` as 16 hex digits: a journal identity names a configuration without
// repeating it.
std::string text_fingerprint(const std::string& text);

class Journal {
 public:
  // A new journal at `path` (replacing any file there) whose header records `identity`: what
  // the scores depend on (configuration, space, class, data, sequences).
  static Journal create(const std::string& path, const nlohmann::json& identity);
  // Continues the journal at `path` (or creates it when absent). Its header must record the
  // same `identity`, else InputError naming the first differing field. A truncated last line
  // (the process was killed while writing it) is dropped; a bad line elsewhere is an error.
  static Journal resume(const std::string& path, const nlohmann::json& identity);

  const std::string& path() const { return path_; }
  // The entries found when the journal was opened, in file order.
  const std::vector<JournalEntry>& entries() const { return entries_; }
  // Appends one line and flushes it to the operating system.
  void append(const JournalEntry& e);

 private:
  struct FileCloser {
    void operator()(std::FILE* f) const { std::fclose(f); }
  };
  std::string path_;
  std::vector<JournalEntry> entries_;
  std::unique_ptr<std::FILE, FileCloser> file_;
};

// The journal of a study at `path`: continued (`resume`) or new; none when `path` is empty.
std::unique_ptr<Journal> open_journal(const std::string& path, const nlohmann::json& identity,
                                      bool resume);

}  // namespace motbench

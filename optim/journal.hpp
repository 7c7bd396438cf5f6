#pragma once
// Journal: a study's evaluations as JSON lines (a header line, then one evaluation per line,
// flushed as it is written), so a killed study resumes with nothing lost or evaluated twice.
// Work evaluated side by side on threads, whose lines go to the journal in a fixed order only
// when all of it has ended, is kept meanwhile in a side file, PATH.inflight, in the order it
// was made; resuming takes its entries in.

#include <cstdio>
#include <memory>
#include <mutex>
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
  // The entries of a side file left by a killed batch that the journal lacks are appended to
  // it, then the side file is removed (create removes one too).
  static Journal resume(const std::string& path, const nlohmann::json& identity);

  const std::string& path() const { return path_; }
  // The entries found when the journal was opened, in file order.
  const std::vector<JournalEntry>& entries() const { return entries_; }
  // Appends one line and flushes it to the operating system.
  void append(const JournalEntry& e);
  // Appends one line to the side file (opened with the journal's header on first use) and
  // flushes it; safe to call from several threads at once.
  void append_in_flight(const JournalEntry& e);
  // The batch's entries are in the journal now: removes the side file.
  void settle_in_flight();

  static std::string in_flight_path(const std::string& path) { return path + ".inflight"; }

 private:
  struct FileCloser {
    void operator()(std::FILE* f) const { std::fclose(f); }
  };
  std::string path_;
  std::string header_;  // the header line, for the side file
  std::vector<JournalEntry> entries_;
  std::unique_ptr<std::FILE, FileCloser> file_;
  std::unique_ptr<std::FILE, FileCloser> in_flight_;
  std::unique_ptr<std::mutex> in_flight_mutex_ = std::make_unique<std::mutex>();
};

// The journal of a study at `path`: continued (`resume`) or new; none when `path` is empty.
std::unique_ptr<Journal> open_journal(const std::string& path, const nlohmann::json& identity,
                                      bool resume);

}  // namespace motbench

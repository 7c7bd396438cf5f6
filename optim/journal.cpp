#include "optim/journal.hpp"

#include <fmt/format.h>

#include <cstdint>
#include <filesystem>
#include <set>
#include <utility>

#include "core/io/input_error.hpp"
#include "core/io/text_file.hpp"
#include "optim/distributed/cluster.hpp"

namespace motbench {

std::string text_fingerprint(const std::string& text) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  return fmt::format("{:016x}", h);
}

namespace {

constexpr const char* kFormatKey = "motbench_study_journal";
constexpr int kFormatVersion = 1;

JournalEntry entry_from_json(const nlohmann::json& j, const std::string& file,
                             const std::string& line) {
  if (!j.is_object()) throw InputError(file, line, "", "a journal line must be a JSON object");
  JournalEntry e;
  if (!j.contains("stage") || !j["stage"].is_string())
    throw InputError(file, line, "stage", "missing or not a string");
  e.stage = j["stage"].get<std::string>();
  if (!j.contains("point")) throw InputError(file, line, "point", "missing");
  if (!j["point"].is_null()) {
    if (!j["point"].is_array()) throw InputError(file, line, "point", "not an array or null");
    std::vector<double> p;
    for (const auto& v : j["point"]) {
      if (!v.is_number()) throw InputError(file, line, "point", "holds a non-number");
      p.push_back(v.get<double>());
    }
    e.point = std::move(p);
  }
  e.scores = scores_from_json(j.value("scores", nlohmann::json()), file, line);
  if (!j.contains("seconds") || !j["seconds"].is_number())
    throw InputError(file, line, "seconds", "missing or not a number");
  e.seconds = j["seconds"].get<double>();
  return e;
}

// The first key whose value differs between two identity objects, for the error message.
std::string first_difference(const nlohmann::json& a, const nlohmann::json& b) {
  if (a.is_object() && b.is_object()) {
    for (const auto& [key, value] : a.items())
      if (!b.contains(key) || b[key] != value) return key;
    for (const auto& [key, value] : b.items())
      if (!a.contains(key)) return key;
  }
  return "identity";
}

std::FILE* open_for_append(const std::string& path, const char* mode) {
  std::FILE* f = std::fopen(path.c_str(), mode);
  if (!f) throw InputError(path, "", "", "cannot be opened for writing");
  return f;
}

void write_line(std::FILE* f, const std::string& line, const std::string& path) {
  if (std::fwrite(line.data(), 1, line.size(), f) != line.size() || std::fflush(f) != 0)
    throw InputError(path, "", "", "write failed");
}

std::string header_line(const nlohmann::json& identity) {
  return nlohmann::json{{kFormatKey, kFormatVersion}, {"identity", identity}}.dump() + "\n";
}

// The entries of a journal's text after its header, checked against `identity`. `good_end`:
// the length of its intact lines (a truncated last line, written when the process was killed,
// is dropped). False when the text holds no complete header.
bool parse_journal(const std::string& text, const std::string& path, const nlohmann::json& identity,
                   std::vector<JournalEntry>& entries, std::size_t& good_end) {
  std::size_t pos = 0, line_no = 0;
  bool header_seen = false;
  good_end = 0;
  while (pos < text.size()) {
    const std::size_t nl = text.find('\n', pos);
    const bool terminated = nl != std::string::npos;
    const std::string_view line(text.data() + pos, (terminated ? nl : text.size()) - pos);
    ++line_no;
    const std::string where = std::to_string(line_no);
    nlohmann::json parsed = nlohmann::json::parse(line, nullptr, false);
    if (parsed.is_discarded()) {
      if (!terminated) break;  // killed while writing the last line: drop it
      throw InputError(path, where, "", "not a JSON line (the journal is damaged)");
    }
    if (!header_seen) {
      // Compared as JSON: value() would throw a type error for a header such as {"...": "1"}.
      if (!parsed.is_object() || !parsed.contains(kFormatKey) ||
          parsed[kFormatKey] != nlohmann::json(kFormatVersion))
        throw InputError(path, where, kFormatKey, "not a motbench study journal (version 1)");
      const nlohmann::json recorded =
          parsed.contains("identity") ? parsed["identity"] : nlohmann::json();
      if (recorded != identity)
        throw InputError(path, where, first_difference(recorded, identity),
                         "the journal belongs to a different study; use a new output folder or "
                         "start again without resuming it");
      header_seen = true;
    } else {
      entries.push_back(entry_from_json(parsed, path, where));
    }
    pos = terminated ? nl + 1 : text.size();
    good_end = pos;
  }
  return header_seen;
}

// The entries of a killed batch's side file that `known` lacks, in the file's order.
std::vector<JournalEntry> entries_in_flight(const std::string& text, const std::string& path,
                                            const nlohmann::json& identity,
                                            const std::vector<JournalEntry>& known) {
  std::vector<JournalEntry> found, out;
  std::size_t good_end = 0;
  if (!parse_journal(text, path, identity, found, good_end)) return out;
  std::set<std::pair<std::string, std::optional<std::vector<double>>>> keys;
  for (const JournalEntry& e : known) keys.emplace(e.stage, e.point);
  for (JournalEntry& e : found)
    if (keys.emplace(e.stage, e.point).second) out.push_back(std::move(e));
  return out;
}

// A file's text behind a '+' (empty when absent), read by rank 0 and broadcast to every rank:
// they must find the same evaluations, and rank 0 appends to the file while the others would
// still read it.
std::string read_on_root(const std::string& path) {
  const Cluster& cluster = Cluster::world();
  std::string found;
  if (cluster.is_root() && std::filesystem::exists(path)) found = "+" + read_text_file(path);
  return cluster.broadcast(std::move(found));
}

}  // namespace

nlohmann::json to_json(const JournalEntry& e) {
  return {{"stage", e.stage},
          {"point", e.point ? nlohmann::json(*e.point) : nlohmann::json()},
          {"scores", to_json(e.scores)},
          {"seconds", e.seconds}};
}

Journal Journal::create(const std::string& path, const nlohmann::json& identity) {
  Journal j;
  j.path_ = path;
  j.header_ = header_line(identity);
  if (!Cluster::world().is_root()) return j;  // rank 0 writes the job's journal
  const std::filesystem::path p(path);
  if (p.has_parent_path()) std::filesystem::create_directories(p.parent_path());
  std::error_code ignored;
  std::filesystem::remove(in_flight_path(path), ignored);
  j.file_.reset(open_for_append(path, "wb"));
  write_line(j.file_.get(), j.header_, path);
  return j;
}

Journal Journal::resume(const std::string& path, const nlohmann::json& identity) {
  const std::string found = read_on_root(path);
  const std::string side = read_on_root(in_flight_path(path));
  if (found.empty()) return create(path, identity);
  const std::string text = found.substr(1);
  Journal j;
  j.path_ = path;
  j.header_ = header_line(identity);
  std::size_t good_end = 0;
  // Empty, or only a truncated header.
  if (!parse_journal(text, path, identity, j.entries_, good_end)) return create(path, identity);
  const std::vector<JournalEntry> in_flight =
      side.empty() ? std::vector<JournalEntry>{}
                   : entries_in_flight(side.substr(1), in_flight_path(path), identity, j.entries_);
  j.entries_.insert(j.entries_.end(), in_flight.begin(), in_flight.end());
  if (!Cluster::world().is_root()) return j;
  // Cut a truncated tail; an intact last line without its newline gets one.
  std::filesystem::resize_file(path, good_end);
  j.file_.reset(open_for_append(path, "ab"));
  if (good_end > 0 && text[good_end - 1] != '\n') std::fputc('\n', j.file_.get());
  std::fflush(j.file_.get());
  for (const JournalEntry& e : in_flight) j.append(e);
  if (!side.empty()) std::filesystem::remove(in_flight_path(path));
  return j;
}

void Journal::append(const JournalEntry& e) {
  if (!file_) return;  // another rank writes the job's journal
  write_line(file_.get(), to_json(e).dump() + "\n", path_);
}

void Journal::append_in_flight(const JournalEntry& e) {
  if (!file_) return;
  std::lock_guard lock(*in_flight_mutex_);
  const std::string side = in_flight_path(path_);
  if (!in_flight_) {
    in_flight_.reset(open_for_append(side, "wb"));
    write_line(in_flight_.get(), header_, side);
  }
  write_line(in_flight_.get(), to_json(e).dump() + "\n", side);
}

void Journal::settle_in_flight() {
  std::lock_guard lock(*in_flight_mutex_);
  if (!in_flight_) return;
  in_flight_.reset();
  std::filesystem::remove(in_flight_path(path_));
}

std::unique_ptr<Journal> open_journal(const std::string& path, const nlohmann::json& identity,
                                      bool resume) {
  if (path.empty()) return nullptr;
  return std::make_unique<Journal>(resume ? Journal::resume(path, identity)
                                          : Journal::create(path, identity));
}

}  // namespace motbench

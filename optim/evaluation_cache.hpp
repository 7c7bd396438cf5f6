#pragma once
// EvaluationCache: the scores of every point evaluated in a tuning job, keyed by stage and by
// the (rounded) parameter values, backed by a journal: a point is evaluated at most once,
// across restarts and across a kill and --resume.

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "optim/journal.hpp"

namespace motbench {

class EvaluationCache {
 public:
  // Starts with the journal's entries; fresh results are appended to it. No journal: memory only.
  explicit EvaluationCache(Journal* journal = nullptr);

  struct Result {
    Scores scores;
    double seconds = 0;  // what the evaluation took when it was made
    bool fresh = false;  // evaluated now rather than found
  };
  // The scores of `point` (nothing: the unmodified configuration) in `stage`, calling
  // `evaluate` only when they are not known yet.
  Result get(const std::string& stage, const std::optional<std::vector<double>>& point,
             const std::function<Scores()>& evaluate);

  std::size_t size() const { return known_.size(); }
  std::size_t fresh_evaluations() const { return fresh_; }

  // A copy knowing the same evaluations (this cache's, read through: it must outlive the copy
  // and not change meanwhile) that journals nothing and records what it learns: a task run on
  // another rank of a job works on one and sends back `recorded()`. With `in_flight`, what it
  // evaluates also goes to this cache's journal's side file (a task on a thread of this
  // process: a kill before its batch is absorbed then loses nothing).
  EvaluationCache detached(bool in_flight = false) const;
  // What a detached copy evaluated or absorbed, in that order.
  const std::vector<JournalEntry>& recorded() const { return recorded_; }
  // Evaluations made elsewhere (a task on another rank), in order: each one not known yet is
  // taken as if evaluated here — journaled (or recorded), and counted as fresh.
  void absorb(const std::vector<JournalEntry>& entries);
  // The in-flight copies' evaluations have been absorbed: their side file goes.
  void settle_in_flight();

 private:
  using Key = std::pair<std::string, std::optional<std::vector<double>>>;
  const Result* find(const Key& key) const;
  void add(JournalEntry entry);

  std::map<Key, Result> known_;
  // A detached copy's original, which it reads through (copying every entry for each task of a
  // batch would cost more than the task's small evaluations); it must outlive the copy.
  const EvaluationCache* original_ = nullptr;
  Journal* journal_;
  Journal* in_flight_ = nullptr;  // a detached copy's original's journal, for its side file
  std::size_t fresh_ = 0;
  bool records_ = false;
  std::vector<JournalEntry> recorded_;
};

}  // namespace motbench

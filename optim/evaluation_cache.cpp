#include "optim/evaluation_cache.hpp"

#include <chrono>
#include <cmath>
#include <stdexcept>

#include "optim/distributed/cluster.hpp"

namespace motbench {

EvaluationCache::EvaluationCache(Journal* journal) : journal_(journal) {
  if (!journal_) return;
  for (const auto& e : journal_->entries())
    known_.emplace(Key{e.stage, e.point}, Result{e.scores, e.seconds, false});
}

EvaluationCache::Result EvaluationCache::get(const std::string& stage,
                                             const std::optional<std::vector<double>>& point,
                                             const std::function<Scores()>& evaluate) {
  const Key key{stage, point};
  if (const Result* known = find(key)) return *known;
  const auto start = std::chrono::steady_clock::now();
  const Scores scores = evaluate();
  // Rank 0's time on every rank of a job: a time budget must end a study at the same
  // evaluation on all of them.
  const double seconds = Cluster::current().broadcast(
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  for (const std::optional<double>& v : scores.values)
    if (v && !std::isfinite(*v))
      throw std::runtime_error("the objective returned a non-finite score");
  add({stage, point, scores, seconds});
  return Result{scores, seconds, true};
}

// Not inlined: GCC 12 inlining it into get() warns, wrongly, that the key's optional vector may
// be uninitialised (-Werror=maybe-uninitialized).
[[gnu::noinline]] const EvaluationCache::Result* EvaluationCache::find(const Key& key) const {
  for (const EvaluationCache* c = this; c; c = c->original_)
    if (const auto it = c->known_.find(key); it != c->known_.end()) return &it->second;
  return nullptr;
}

void EvaluationCache::add(JournalEntry entry) {
  if (journal_) journal_->append(entry);
  if (in_flight_) in_flight_->append_in_flight(entry);
  ++fresh_;
  known_.emplace(Key{entry.stage, entry.point}, Result{entry.scores, entry.seconds, false});
  if (records_) recorded_.push_back(std::move(entry));
}

EvaluationCache EvaluationCache::detached(bool in_flight) const {
  EvaluationCache copy;
  copy.original_ = this;
  copy.records_ = true;
  if (in_flight) copy.in_flight_ = journal_;
  return copy;
}

void EvaluationCache::settle_in_flight() {
  if (journal_) journal_->settle_in_flight();
}

void EvaluationCache::absorb(const std::vector<JournalEntry>& entries) {
  for (const JournalEntry& e : entries) {
    const Key key{e.stage, e.point};
    if (!find(key)) add(e);
  }
}

}  // namespace motbench

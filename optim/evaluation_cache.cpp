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
  Key key{stage, point};
  if (auto it = known_.find(key); it != known_.end()) return it->second;
  const auto start = std::chrono::steady_clock::now();
  const Scores scores = evaluate();
  // Rank 0's time on every rank of a job: a time budget must end a study at the same
  // evaluation on all of them.
  const double seconds = Cluster::world().broadcast(
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  for (const std::optional<double>& v : scores.values)
    if (v && !std::isfinite(*v))
      throw std::runtime_error("the objective returned a non-finite score");
  if (journal_) journal_->append({stage, point, scores, seconds});
  ++fresh_;
  Result r{scores, seconds, true};
  known_.emplace(std::move(key), Result{scores, seconds, false});
  return r;
}

}  // namespace motbench

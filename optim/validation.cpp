#include "optim/validation.hpp"

#include <algorithm>

#include "core/io/input_error.hpp"

namespace motbench {

std::vector<Fold> k_folds(const std::vector<std::string>& sequences, std::size_t k) {
  if (k < 2 || k > sequences.size())
    throw InputError("", "", "folds",
                     "needs 2 to " + std::to_string(sequences.size()) +
                         " folds (one per training sequence at most), got " + std::to_string(k));
  std::vector<Fold> folds(k);
  for (std::size_t i = 0; i < sequences.size(); ++i)
    for (std::size_t f = 0; f < k; ++f)
      (i % k == f ? folds[f].holdout : folds[f].train).push_back(sequences[i]);
  return folds;
}

void check_split(const std::vector<std::string>& train, const std::vector<std::string>& holdout) {
  if (train.empty()) throw InputError("", "", "train", "the training split is empty");
  if (holdout.empty()) throw InputError("", "", "holdout", "the held-out split is empty");
  for (const auto& s : holdout)
    if (std::find(train.begin(), train.end(), s) != train.end())
      throw InputError("", "", "holdout",
                       "sequence " + s + " is in both the training and the held-out split");
}

}  // namespace motbench

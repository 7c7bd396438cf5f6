# Internal: reading a tune folder as a leaderboard row (reached through leaderboard_run.hpp).
motbench_library(results motbench::optim INTERNAL_HEADERS leaderboard_study.hpp)

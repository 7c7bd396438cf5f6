# Internal: reading a tune folder as a leaderboard row (reached through leaderboard_run.hpp);
# the sequence viewer's fixed page parts (reached through sequence_view.hpp).
motbench_library(results motbench::optim INTERNAL_HEADERS leaderboard_study.hpp
                 sequence_view_script.hpp)

# The concrete components are chosen by their configuration "type" through the stage factories,
# so their classes (and the factories) are internal: a user builds a tracker from configuration
# (tracker_factory.hpp) and may swap a stage for a class of their own against the stage
# interfaces (assigner.hpp, similarity.hpp, ...), which are installed.
motbench_library(trackers motbench::core INTERNAL_HEADERS
  config/component_table.hpp
  association/assigner_factory.hpp association/greedy.hpp association/hungarian.hpp
  association/per_track_best.hpp
  castrack/kitti_lidar_frame.hpp castrack/kitti_lidar_tracking.hpp
  castrack/prediction_confidence.hpp
  life/life_cycle_factory.hpp life/confidence_life_cycle.hpp life/count_life_cycle.hpp
  life/score_logit.hpp life/track_score_life_cycle.hpp life/two_stage_life_cycle.hpp
  prediction/motion_model_factory.hpp prediction/constant_acceleration.hpp
  prediction/constant_velocity.hpp prediction/detection_velocity.hpp
  prediction/doppler_measurement.hpp
  preprocessing/preprocessor_factory.hpp preprocessing/nms.hpp preprocessing/score_threshold.hpp
  preprocessing/secondary_candidates.hpp
  similarity/similarity_factory.hpp similarity/aggregated_pairwise_cost.hpp
  similarity/association_log_likelihood.hpp similarity/center_distance.hpp
  similarity/confidence_weighted_distance.hpp similarity/detection_velocity_distance.hpp
  similarity/innovation_cache.hpp similarity/mahalanobis.hpp similarity/overlap_similarity.hpp)

# The presets and parameter sets are compiled in (trackers/config/preset_catalog.hpp).
motbench_embed_json_files(motbench_trackers ROOT ${CMAKE_CURRENT_SOURCE_DIR}
  GLOBS presets/*.json params/*/*.json
  HEADER trackers/config/embedded_files.hpp FUNCTION embedded_catalog_files)

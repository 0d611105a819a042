# The evaluator: matching detections to truth, precision/recall/AP, tracking scores (CLEAR MOT,
# IDF1, HOTA), the Middlebury stereo metric and foreground-mask scores. Linked by the CLI, tests
# and benchmarks.
add_library(vkp_eval STATIC
  average_precision.cpp
  disparity_metric.cpp
  evaluation.cpp
  evaluation_frames.cpp
  frame_matching.cpp
  hota.cpp
  mask_score.cpp
  perturbed_truth.cpp
  recorded_truth.cpp
  thermal_boxes.cpp
  tracking_evaluation.cpp
)
target_link_libraries(vkp_eval PUBLIC vkp_engine)

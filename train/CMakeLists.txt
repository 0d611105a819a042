# The trainers of the shipped models (seed 001's RDSF + Real AdaBoost + soft cascade). Linked by
# the CLI and tests; never by the runtime library.
add_library(vkp_train STATIC
  sim_datasets.cpp
  planview/planview_samples.cpp
  planview/planview_trainer.cpp
  planview/svm_training.cpp
  rdsf/detection_threshold.cpp
  rdsf/pair_search.cpp
  rdsf/rdsf_feature_table.cpp
  rdsf/rdsf_samples.cpp
  rdsf/rdsf_trainer.cpp
  rdsf/rdsf_training_set.cpp
  rdsf/real_adaboost.cpp
  rdsf/soft_cascade.cpp
  rdsf/stage_cascade.cpp
  slices/slices_trainer.cpp
  template_asc/template_trainer.cpp
  thermal/fusion_calibration.cpp
  thermal/thermal_trainer.cpp
)
target_link_libraries(vkp_train PUBLIC vkp_engine vkp_eval vkp_kernels_cpu PRIVATE opencv_ml)

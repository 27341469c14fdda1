set(NIDPLAN_TUNING_SOURCES
  elitist_cma_es.cpp monte_carlo_search.cpp measures.cpp gamma.cpp objective.cpp tuning_run.cpp restart_search.cpp tuning_checkpoint.cpp
  checkpoint_consistency.cpp checkpoint_file.cpp success_rate_export.cpp noise_handling.cpp
  noisy_test_functions.cpp)
set(NIDPLAN_TUNING_DEPENDS nidplan::relational Eigen3::Eigen)
if(TARGET nidplan_sim)
  # what runs primitives: scenario noise and the trials of tuning, evaluation and rule export
  list(APPEND NIDPLAN_TUNING_SOURCES scenario_noise.cpp primitive_trials.cpp primitive_tuning.cpp
    trial_inputs_key.cpp tune_experiment.cpp tune_trials.cpp noise_evaluation.cpp
    rate_checkpoint.cpp physics_agreement.cpp precision_sweep.cpp)
  list(APPEND NIDPLAN_TUNING_DEPENDS nidplan::motion nidplan::sim)
endif()
nidplan_module(tuning
  SOURCES ${NIDPLAN_TUNING_SOURCES}
  DEPENDS ${NIDPLAN_TUNING_DEPENDS}
  PRIVATE_DEPENDS nlohmann_json::nlohmann_json)

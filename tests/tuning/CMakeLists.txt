nidplan_test(test_tuning_elitist_cma_es SOURCES elitist_cma_es_test.cpp DEPENDS nidplan::tuning)
nidplan_test(test_tuning_gamma SOURCES gamma_test.cpp DEPENDS nidplan::tuning)
nidplan_test(test_tuning_adaptive_capping SOURCES adaptive_capping_test.cpp DEPENDS nidplan::tuning
  LABELS threads)
nidplan_test(test_tuning_run SOURCES tuning_run_test.cpp
  DEPENDS nidplan::tuning nlohmann_json::nlohmann_json LABELS threads)
nidplan_test(test_tuning_restarts_at_once SOURCES restarts_at_once_test.cpp
  DEPENDS nidplan::tuning nlohmann_json::nlohmann_json LABELS threads)
nidplan_test(test_tuning_success_rate_export SOURCES success_rate_export_test.cpp DEPENDS nidplan::tuning)
if(TARGET nidplan_motion)
  nidplan_test(test_tuning_primitive_rule_link SOURCES primitive_rule_link_test.cpp
    DEPENDS nidplan::tuning nidplan::motion)
endif()
if(TARGET nidplan_motion)
  nidplan_test(test_tuning_scenario_noise SOURCES scenario_noise_test.cpp DEPENDS nidplan::tuning)
endif()
if(TARGET nidplan_motion)
  nidplan_test(test_tuning_tune_experiment SOURCES tune_experiment_test.cpp DEPENDS nidplan::tuning
    LABELS threads)
  nidplan_test(test_tuning_noise_evaluation SOURCES noise_evaluation_test.cpp
    DEPENDS nidplan::tuning LABELS threads)
  nidplan_test(test_tuning_physics_agreement SOURCES physics_agreement_test.cpp
    DEPENDS nidplan::tuning)
  nidplan_test(test_tuning_precision_sweep SOURCES precision_sweep_test.cpp
    DEPENDS nidplan::tuning LABELS threads)
endif()
nidplan_test(test_tuning_noisy_fitness SOURCES noisy_fitness_test.cpp DEPENDS nidplan::tuning)
nidplan_test(test_tuning_noise_handling SOURCES noise_handling_test.cpp DEPENDS nidplan::tuning
  LABELS threads)
nidplan_test(test_tuning_success_interval SOURCES success_interval_test.cpp DEPENDS nidplan::tuning)
nidplan_test(test_tuning_objective SOURCES objective_test.cpp DEPENDS nidplan::tuning
  LABELS threads)

nidplan_module(tuning
  SOURCES
    elitist_cma_es.cpp monte_carlo_search.cpp measures.cpp gamma.cpp tuning_run.cpp
    success_rate_export.cpp
  DEPENDS nidplan::relational Eigen3::Eigen
  PRIVATE_DEPENDS nlohmann_json::nlohmann_json)

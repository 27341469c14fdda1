nidplan_module(tuning
  SOURCES elitist_cma_es.cpp measures.cpp gamma.cpp
  DEPENDS nidplan::util Eigen3::Eigen)

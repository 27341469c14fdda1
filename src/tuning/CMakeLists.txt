nidplan_module(tuning
  SOURCES elitist_cma_es.cpp
  DEPENDS nidplan::util Eigen3::Eigen)

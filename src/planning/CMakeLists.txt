nidplan_module(planning
  SOURCES
    parameters.cpp task.cpp simulator.cpp planner.cpp prada_model.cpp prada.cpp uct.cpp sst.cpp
    random_planner.cpp registry.cpp trials.cpp
  DEPENDS nidplan::relational)

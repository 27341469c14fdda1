nidplan_module(planning
  SOURCES
    task.cpp successor_index.cpp simulator.cpp planner.cpp grounding.cpp prada_model.cpp prada.cpp uct.cpp uct_heuristic_search.cpp sst.cpp
    random_planner.cpp relaxed_heuristic.cpp replan.cpp hindsight.cpp lrtdp.cpp registry.cpp trials.cpp
  DEPENDS nidplan::relational)

nidplan_module(agent
  SOURCES action_primitives.cpp integrated_loop.cpp loop_trials.cpp
  DEPENDS nidplan::planning nidplan::motion nidplan::sim nidplan::tuning nidplan::relational)

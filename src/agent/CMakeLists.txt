nidplan_module(agent
  SOURCES action_primitives.cpp integrated_loop.cpp
  DEPENDS nidplan::planning nidplan::motion nidplan::sim nidplan::relational)

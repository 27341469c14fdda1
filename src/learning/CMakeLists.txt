nidplan_module(learning
  SOURCES rule_learner.cpp
  DEPENDS nidplan::relational)

nidplan_test(test_learning_rule_learner SOURCES rule_learner_test.cpp DEPENDS nidplan::learning)

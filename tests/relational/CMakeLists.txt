nidplan_test(test_relational_prada_files SOURCES prada_files_test.cpp DEPENDS nidplan::relational)
nidplan_test(test_relational_malformed_files SOURCES malformed_files_test.cpp DEPENDS nidplan::relational)
nidplan_test(test_relational_derivation SOURCES derivation_test.cpp DEPENDS nidplan::relational)
nidplan_test(test_relational_coverage SOURCES coverage_test.cpp DEPENDS nidplan::relational)

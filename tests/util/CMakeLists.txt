nidplan_test(test_util_random SOURCES random_test.cpp DEPENDS nidplan::util)
nidplan_test(test_util_atomic_file SOURCES atomic_file_test.cpp DEPENDS nidplan::util)
nidplan_test(test_util_line_lexer SOURCES line_lexer_test.cpp DEPENDS nidplan::util)
nidplan_test(test_util_svg_plot SOURCES svg_plot_test.cpp DEPENDS nidplan::util)

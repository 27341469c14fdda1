nidplan_module(relational
  SOURCES
    symbol.cpp object.cpp literal.cpp state.cpp matching.cpp derivation.cpp rule.cpp
    coverage.cpp goal.cpp domain.cpp
    io/prada_syntax.cpp io/symbols_file.cpp io/rules_file.cpp io/state_file.cpp
    io/domain_folder.cpp io/outcome_text.cpp io/sexpr.cpp io/ppddl_parser.cpp io/ppddl_to_nid.cpp io/reachable_bindings.cpp
    io/experience_file.cpp io/trajectory_file.cpp io/libprada_form.cpp io/object_numbers.cpp
    io/read_limits.cpp
  DEPENDS nidplan::util)

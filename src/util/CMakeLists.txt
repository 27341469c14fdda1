nidplan_module(util
  SOURCES error.cpp random.cpp atomic_file.cpp line_lexer.cpp
  DEPENDS Threads::Threads)

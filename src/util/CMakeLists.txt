nidplan_module(util
  SOURCES error.cpp random.cpp atomic_file.cpp line_lexer.cpp svg_plot.cpp thread_pool.cpp
    key_difference.cpp nearest_name.cpp parameters.cpp markup.cpp stop_request.cpp
  DEPENDS Threads::Threads)

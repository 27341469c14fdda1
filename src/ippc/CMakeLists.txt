nidplan_module(ippc
  SOURCES xml.cpp connection.cpp state_mapping.cpp client.cpp
  DEPENDS nidplan::planning)

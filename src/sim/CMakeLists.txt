nidplan_module(sim
  SOURCES physics_world.cpp execution.cpp observed_state.cpp finger_closing.cpp robot_hand.cpp
    grasp_test.cpp primitive_trial.cpp world_scene.cpp support_contact.cpp grasp_feasibility.cpp
  DEPENDS nidplan::motion nidplan::relational nidplan_bullet)

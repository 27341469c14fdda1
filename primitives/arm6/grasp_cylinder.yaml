# arm6_gripper grasping a standing cylinder from the side (docs/robots.md): the grasp centre
# (between the finger pads) to the cylinder's centre, the palm's x axis along the cylinder
# (the fingers slide along the palm's y axis, across it), the palm's approach axis z level, the
# fingers open 4.5 cm each (1.5 cm from a 3 cm cylinder), away from obstacles and limits. The
# hand stops 8 cm back along its approach axis first (approach), then moves straight in.
action: graspCylinder
arguments: [X]
outcome: "inhand(X) -on(X Y) -home(R)"
domain: ../../domains/robot_table
scenarios: "scenarios/grasp_*.yaml"
horizon: 100
step_metric: {diagonal: [0.1, 0.1, 0.2, 0.2, 1, 1, 1, 1], scale: 10}
tasks:
  - name: reach
    map: {type: position, link: grasp_center, point: [0, 0, 0]}
    target: {object: X}
    interpolate: true
    precision: {mid: 1e-2, end: 1e3}
    tunable: {mid: [1e-6, 1e1], end: [1e0, 1e6]}
  - name: approach
    map: {type: position, link: grasp_center, point: [0, 0, 0.08]}
    target: {object: X}
    precision: {window: 1e3, from: 0.6, to: 0.75}
    tunable: {window: [1e-1, 1e4]}
  - name: align  # the palm's x axis down along the cylinder, as the home posture holds it
    map: {type: alignment, link: palm, axis: [1, 0, 0], world_axis: {object: X}}
    target: -1
    precision: {final: 1e1, fraction: 0.7}
    tunable: {final: [1e-2, 1e4]}
  - name: level
    map: {type: alignment, link: palm, axis: [0, 0, 1], world_axis: [0, 0, 1]}
    target: 0
    precision: {final: 1e1, fraction: 0.7}
    tunable: {final: [1e-2, 1e4]}
  - name: open_hand
    map: {type: posture, joints: [finger_left, finger_right]}
    target: [0.045, 0.045]
    precision: {constant: 1e3}  # metres: 1 cm off costs 0.1
    tunable: {constant: [1e0, 1e6]}
  - name: collision
    map: {type: proximity, margin: 0.03}
    precision: {constant: 1e-1}
    tunable: {constant: [1e-4, 1e3]}
  - name: limits
    map: {type: limits, margin: 0.01}
    precision: {constant: 1e1}
    tunable: {constant: [1e-2, 1e4]}
measures:
  link: grasp_center
  object: X
  collision_margin: 0.005
  limit_margin: 0.002
  max_distance: 0.02
  max_collision: 1
  max_limits: 1
  max_iterations: 100

# arm6_gripper placing the cylinder X it holds on top of an object Y (docs/robots.md): X's
# centre (at the grasp centre, where grasp_cylinder.yaml holds it) to the point above Y's centre
# where X stands 1 cm over Y's top (0.03 + 0.075 + 0.01 for the scenarios' 6 cm boxes and 15 cm
# cylinders), the palm's x axis (X's axis) upright and its approach axis level, the fingers kept
# on X, away from obstacles and limits; the physics trial then opens the hand and X drops.
action: placeCylinder
arguments: [X, Y]
held: X
outcome: "on(X Y) -inhand(X) -home(R)"
domain: ../../domains/robot_table
scenarios: "scenarios/place_*.yaml"
horizon: 100
step_metric: {diagonal: [0.1, 0.1, 0.2, 0.2, 1, 1, 1, 1], scale: 10}
tasks:
  - name: reach
    map: {type: position, link: grasp_center, point: [0, 0, 0]}
    target: {object: Y, offset: [0, 0, 0.115]}
    interpolate: true
    precision: {mid: 1e-2, end: 1e3}
    tunable: {mid: [1e-5, 1e1], end: [1e0, 1e5]}
  - name: level
    map: {type: alignment, link: palm, axis: [0, 0, 1], world_axis: [0, 0, 1]}
    target: 0
    precision: {constant: 1e0}
    tunable: {constant: [1e-3, 1e4]}
  - name: upright
    map: {type: alignment, link: palm, axis: [1, 0, 0], world_axis: [0, 0, 1]}
    target: -1
    precision: {final: 1e1, fraction: 0.2}
    tunable: {final: [1e-2, 1e4]}
  - name: closed_hand
    map: {type: posture, joints: [finger_left, finger_right]}
    target: [0.028, 0.028]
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
  - name: posture
    map: {type: posture}
    target: start
    precision: {constant: 1e-5}
measures:
  link: grasp_center
  object: Y
  offset: [0, 0, 0.115]
  collision_margin: 0.01
  limit_margin: 0.002
  max_distance: 0.05
  max_collision: 1
  max_limits: 1
  max_iterations: 100

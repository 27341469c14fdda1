# Placing the cylinder X held in the hand on top of an object Y (thesis 5.2): the centre of X
# (2 cm beyond grasp_center along the palm axis, where grasp_cylinder.yaml holds it) to the
# point above Y's centre where X stands 1 cm over Y's top (0.03 + 0.075 + 0.01 for the 6 cm
# boxes and 15 cm cylinders of the scenarios), the palm level and its y axis (X's axis)
# upright, the hand kept closed, away from obstacles and limits; the physics trial then opens
# the hand and X drops onto Y. In the motion layer X is a body of the hand, kept clear of
# obstacles like its links; its contacts with the fingers holding it are not checked.
action: placeCylinder  # the robot_table action this primitive executes
arguments: [X, Y]
held: X  # the cylinder in the hand at the start (a scene object with role held)
outcome: "on(X Y) -inhand(X) -home(R)"  # its desired outcome, as in domains/robot_table/rules.dat
domain: "../../../../domains/robot_table"  # the domain whose rule the action is
scenarios: "../../../../primitives/scenarios/place_*.yaml"  # where its success rate is measured (nidplan export-rules)
horizon: 100
step_metric: {diagonal: [0.1, 0.1, 0.2, 0.2, 0.2, 1, 1], default: 0.1, scale: 10}
tasks:
  - name: reach
    map: {type: position, link: grasp_center, point: [0, 0, 0.02]}
    target: {object: Y, offset: [0, 0, 0.115]}
    interpolate: true
    precision: {mid: 0.056112061196438044, end: 713.1526634884139}
    tunable: {mid: [1e-5, 1e1], end: [1e0, 1e5]}
  - name: level
    map: {type: alignment, link: palm, axis: [0, 0, 1], world_axis: [0, 0, 1]}
    target: 0
    precision: {constant: 56.473154965210874}
    tunable: {constant: [1e-3, 1e4]}
  - name: upright
    map: {type: alignment, link: palm, axis: [0, 1, 0], world_axis: [0, 0, 1]}
    target: 1
    precision: {final: 765.6784848779542, fraction: 0.2}
    tunable: {final: [1e-2, 1e4]}
  - name: closed_hand
    map: {type: posture, joints: [finger1_proximal_joint, finger1_distal_joint,
                                  finger2_proximal_joint, finger2_distal_joint,
                                  finger3_proximal_joint, finger3_distal_joint]}
    target: [0.1, 0, 0.1, 0, 0.1, 0]
    precision: {constant: 0.0027769193637653144}
    tunable: {constant: [1e-3, 1e3]}
  - name: collision
    map: {type: proximity, margin: 0.03}
    precision: {constant: 0.3325714860086202}
    tunable: {constant: [1e-4, 1e3]}
  - name: limits
    map: {type: limits, margin: 0.1}
    precision: {constant: 9.8757137485386}
    tunable: {constant: [1e-2, 1e4]}
  - name: posture
    map: {type: posture}
    target: start
    precision: {constant: 1e-5}
measures:
  link: grasp_center
  point: [0, 0, 0.02]  # d from X's centre
  object: Y
  offset: [0, 0, 0.115]
  collision_margin: 0.01
  limit_margin: 0.01
  max_distance: 0.05
  max_collision: 1
  max_limits: 1
  max_iterations: 100

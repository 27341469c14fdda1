# primitives/grasp_cylinder.yaml with the collision precision's tuning range bounded below at 1e-2
# (1e-4 there): the robust tuning's grasp lowered it to 1.2e-3 and blew up the physics in 60% of
# its failures (docs/tuning.md, "Tuned robustly on the solvable six").
# Grasping a standing cylinder from the side (thesis 5.1): the grasp point to the cylinder's
# centre, the hand's y axis along the cylinder (fingers close across it), the palm's axis level,
# the fingers open, away from obstacles and joint limits. Expert precisions from the values of
# Toussaint's group for pick-and-place; the tunable ones are alpha.
# The grasp point is 2 cm beyond grasp_center along the palm axis: there the fingers, closing in
# parallel, press on the cylinder with the middle of their distal links (nearer the palm their
# proximal ends wedge it out of the hand). The hand first stops 8 cm back along its approach
# axis (approach), passes 3 cm back (approach_near), then moves straight in, so that its fingers
# do not sweep sideways into the cylinder. Hand-tuned precisions that grasp in 4 of the 6
# scenarios: grasp_cylinder.tuned-by-hand.yaml.
action: graspCylinder  # the robot_table action this primitive executes
arguments: [X]
outcome: "inhand(X) -on(X Y) -home(R)"  # its desired outcome, as in domains/robot_table/rules.dat
domain: ../../../../domains/robot_table  # the domain whose rule the action is
scenarios: "../../../../primitives/scenarios/grasp_*.yaml"  # where its success rate is measured (nidplan export-rules)
horizon: 100
# W: [.1 .1 .2 .2 .2 1 1] for the arm, .1 for each hand joint, scaled by 10.
step_metric: {diagonal: [0.1, 0.1, 0.2, 0.2, 0.2, 1, 1], default: 0.1, scale: 10}
# No allow_contact: the open fingers keep 1.7 cm from the cylinder at the grasp, and without
# the proximity cost between them and the cylinder the fingers brush it on the way.
tasks:
  - name: reach
    map: {type: position, link: grasp_center, point: [0, 0, 0.02]}
    target: {object: X}
    interpolate: true
    precision: {mid: 1e-2, end: 1e3}
    tunable: {mid: [1e-6, 1e1], end: [1e0, 1e6]}
  - name: approach  # the pre-grasp: the grasp point 8 cm back along the palm axis
    map: {type: position, link: grasp_center, point: [0, 0, 0.10]}
    target: {object: X}
    precision: {window: 1e3, from: 0.6, to: 0.75}
    tunable: {window: [1e-1, 1e4]}
  - name: approach_near  # 3 cm back: keeps the last part of the approach on the palm axis
    map: {type: position, link: grasp_center, point: [0, 0, 0.05]}
    target: {object: X}
    precision: {window: 1e2, from: 0.85, to: 0.9}
    tunable: {window: [1e-1, 1e4]}
  - name: align
    map: {type: alignment, link: palm, axis: [0, 1, 0], world_axis: {object: X}}
    target: 1
    precision: {final: 1e1, fraction: 0.7}  # oriented before the pre-grasp, not on the way in
    tunable: {final: [1e-2, 1e4]}
  - name: level
    map: {type: alignment, link: palm, axis: [0, 0, 1], world_axis: [0, 0, 1]}
    target: 0
    precision: {final: 1e1, fraction: 0.7}
    tunable: {final: [1e-2, 1e4]}
  - name: open_hand  # 1.7 cm between each finger and a 3 cm cylinder at the grasp point
    map: {type: posture, joints: [knuckle, finger1_proximal_joint, finger1_distal_joint,
                                  finger2_proximal_joint, finger2_distal_joint,
                                  finger3_proximal_joint, finger3_distal_joint]}
    target: [0, -0.5, 0.5, -0.5, 0.5, -0.3, 0.3]
    precision: {constant: 1e0}
    tunable: {constant: [1e-3, 1e3]}
  - name: collision
    map: {type: proximity, margin: 0.03}
    precision: {constant: 1e-1}
    tunable: {constant: [1e-2, 1e3]}
  - name: limits
    map: {type: limits, margin: 0.1}
    precision: {constant: 1e1}
    tunable: {constant: [1e-2, 1e4]}
  - name: posture
    map: {type: posture}
    target: start
    precision: {constant: 1e-5}
measures:
  link: grasp_center
  point: [0, 0, 0.02]  # d from the grasp point
  object: X
  collision_margin: 0.01
  limit_margin: 0.01
  max_distance: 0.05
  max_collision: 1
  max_limits: 1
  max_iterations: 100

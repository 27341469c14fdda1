# arm6_gripper's homing (docs/robots.md): back to its home posture, the fingers half open, away
# from obstacles and limits; the precisions as primitives/homing.yaml's for the lwr_sdh.
action: homing
arguments: []
outcome: "home(R)"
domain: ../../domains/robot_table
scenarios: "scenarios/home_*.yaml"
horizon: 100
# j1 .. j6 as the lwr_sdh's shoulder, elbow and wrist, the fingers' slides 1 each, scaled by 10
step_metric: {diagonal: [0.1, 0.1, 0.2, 0.2, 1, 1, 1, 1], scale: 10}
tasks:
  - name: home
    map: {type: posture}
    target: [0, -0.1, 1.9, 0, -0.2, 0, 0.03, 0.03]
    interpolate: true
    precision: {mid: 1e-1, end: 1e1}
    tunable: {mid: [1e-4, 1e2], end: [1e-1, 1e4]}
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
  configuration: [0, -0.1, 1.9, 0, -0.2, 0, 0.03, 0.03]
  collision_margin: 0.01
  limit_margin: 0.005
  max_distance: 0.05
  max_collision: 1
  max_limits: 1
  max_iterations: 100

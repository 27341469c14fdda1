# Homing (thesis 5.3): back to the home posture, mid precision 1e-1 and end precision 1e1 as
# Toussaint's group sets them, away from obstacles and limits.
action: homing  # the robot_table action this primitive executes
arguments: []
outcome: "home(R)"  # its desired outcome, as in domains/robot_table/rules.dat
domain: "../../../../domains/robot_table"  # the domain whose rule the action is
scenarios: "../../../../primitives/scenarios/home_*.yaml"  # where its success rate is measured (nidplan export-rules)
horizon: 100
step_metric: {diagonal: [0.1, 0.1, 0.2, 0.2, 0.2, 1, 1], default: 0.1, scale: 10}
tasks:
  - name: home
    map: {type: posture}
    target: [0, 0.3, 0, 1.6, 0, -0.6, 0, 0, 0, 0, 0, 0, 0, 0]
    interpolate: true
    precision: {mid: 11.169086001188482, end: 752.0455105380877}
    tunable: {mid: [1e-4, 1e2], end: [1e-1, 1e4]}
  - name: collision
    map: {type: proximity, margin: 0.03}
    precision: {constant: 0.005310165362930297}
    tunable: {constant: [1e-4, 1e3]}
  - name: limits
    map: {type: limits, margin: 0.1}
    precision: {constant: 0.20968200972481696}
    tunable: {constant: [1e-2, 1e4]}
measures:
  link: grasp_center
  configuration: [0, 0.3, 0, 1.6, 0, -0.6, 0, 0, 0, 0, 0, 0, 0, 0]
  collision_margin: 0.01
  limit_margin: 0.01
  max_distance: 0.05
  max_collision: 1
  max_limits: 1
  max_iterations: 100

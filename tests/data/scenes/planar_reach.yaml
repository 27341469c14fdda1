# A reaching primitive for the planar arm: the tip to the target point, away from obstacles.
action: reach
arguments: []
horizon: 40
step_metric: {default: 1}
tasks:
  - name: reach
    map: {type: position, link: tip}
    target: [0.6, -1.0392305, 0.1]
    precision: {mid: 1e-2, end: 1e3}
  - name: collision
    map: {type: proximity, margin: 0.05}
    precision: {constant: 1e2}
measures: {link: tip, target: [0.6, -1.0392305, 0.1], collision_margin: 0.01, max_distance: 0.05}

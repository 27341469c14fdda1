# planar_reach.yaml's reach for planar_thick_wall.yaml, with a stiff step metric (200 per joint,
# over 100 steps), a moderate end precision and a collision precision ten times that over a
# 12 cm margin. Without the wall AICO reaches the target. With it, the states are held in front
# of the wall by the collision cost, and the last one alone cannot jump the rest of the way
# (about 1.1 rad, W |dq|^2 ~ 260 against an end error of 1e2 d^2 ~ 77): a local optimum for the
# OMPL fallback (ompl_fallback_test.cpp). The limits task keeps AICO from folding the arm past
# the joint limits under the wall's end.
action: reach
arguments: []
horizon: 100
step_metric: {default: 200}
tasks:
  - name: reach
    map: {type: position, link: tip}
    target: [0.6, -1.0392305, 0.1]
    precision: {mid: 1e-2, end: 1e2}
  - name: collision
    map: {type: proximity, margin: 0.12}
    precision: {constant: 1e3}
  - name: limits
    map: {type: limits, margin: 0.2}
    precision: {constant: 1e2}
measures: {link: tip, target: [0.6, -1.0392305, 0.1], collision_margin: 0.01, max_distance: 0.05}

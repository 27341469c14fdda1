action: grasp
arguments: [X]
step_metric: {default: 0.1, scale: -10}
tasks:
  - name: reach
    map: {type: position, link: grasp_center}
    target: {object: X}
    precision: {mid: 1e-2, end: 1e3}

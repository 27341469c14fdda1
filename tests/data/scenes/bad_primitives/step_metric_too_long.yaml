action: grasp
arguments: [X]
step_metric:
  diagonal: [1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1]
tasks:
  - name: reach
    map: {type: position, link: grasp_center}
    target: {object: X}
    precision: {mid: 1e-2, end: 1e3}

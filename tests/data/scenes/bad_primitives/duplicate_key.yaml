action: grasp
horizon: 100
arguments: [X]
horizon: 0
tasks:
  - name: reach
    map: {type: position, link: grasp_center}
    target: {object: X}
    precision: {mid: 1e-2, end: 1e3}

action: grasp
arguments: [X]
tasks:
  - name: reach
    map: {type: position, link: grasp_center}
    target: {object: X}
    interpolate: maybe
    precision: {mid: 1e-2, end: 1e3}

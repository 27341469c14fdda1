action: grasp
arguments: [X]
tasks:
  - name: reach
    map: {link: grasp_center}
    target: {object: X}
    precision: {mid: 1e-2, end: 1e3}

action: grasp
arguments: [X]
tasks:
  - name: reach
    map: {type: position, link: grasp_center}
    target: {object: X}
    precision: {mid: 1e-2, end: 1e3}
measures:
  link: grasp_center
  configuration: [0, 0, 0]

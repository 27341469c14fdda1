action: grasp
arguments: [X]
tasks:
  - name: reach
    map: {type: position, link: grasp_center}
    target: {object: X}
    precision: {mid: 1e-2, end: 1e3}
  - name: approach
    map: {type: position, link: grasp_center, point: [0, 0, 0.08]}
    target: {object: X}
    precsion: {final: 1e2}

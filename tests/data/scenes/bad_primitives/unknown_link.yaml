action: grasp
arguments: [X]
tasks:
  - name: reach
    map: {type: position, link: thumb_tip}
    target: {object: X}
    precision: {mid: 1e-2, end: 1e3}

action: grasp
arguments: [X]
tasks:
  - name: reach
    map: {type: position, link: grasp_center}
    target: {object: X}
    precision: {mid: 1e-2, end: 1e3}
allow_contact: {object: cyl9, links: [grasp_center]}

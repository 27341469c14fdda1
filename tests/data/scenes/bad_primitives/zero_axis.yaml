action: grasp
arguments: [X]
tasks:
  - name: align
    map: {type: alignment, link: palm, axis: [0, 0, 0], world_axis: [0, 0, 1]}
    target: 1
    precision: {final: 1e1, fraction: 0.7}

action: grasp
arguments: [X]
tasks:
  - name: level
    map: {type: alignment, link: palm, axis: [0, 0, 1], world_axis: [0, 0, 0]}
    target: 0
    precision: {final: 1e1, fraction: 0.7}

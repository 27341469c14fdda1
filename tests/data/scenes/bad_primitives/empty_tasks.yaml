action: grasp
arguments: [X]
tasks: []

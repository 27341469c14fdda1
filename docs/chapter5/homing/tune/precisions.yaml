# tuned precisions (alpha), for nidplan motion --precisions
home.end: 1224.5620061135185
home.mid: 41.597907767626886
collision.constant: 0.017496662669584554
limits.constant: 369.08418143872962

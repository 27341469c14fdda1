# tuned precisions (alpha), for nidplan motion --precisions
reach.end: 1377.0349825852672
reach.mid: 0.0011448778793663513
approach.window: 166.71758406239047
approach_near.window: 0.27572917096799426
align.final: 160.70079722634506
level.final: 13.89541520073087
open_hand.constant: 48.728275665694262
collision.constant: 0.012573448303606991
limits.constant: 250.19468309839095

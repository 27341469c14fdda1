# tuned precisions (alpha), for nidplan motion --precisions
reach.end: 16588.515177545247
reach.mid: 8.8229768545554293e-06
approach.window: 2715.2362550398702
approach_near.window: 3876.212272826373
align.final: 0.067716295465204399
level.final: 0.01
open_hand.constant: 0.0021327794615834833
collision.constant: 0.041033002811114251
limits.constant: 903.3934810132838

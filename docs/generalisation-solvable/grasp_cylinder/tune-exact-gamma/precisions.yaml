# tuned precisions (alpha), for nidplan motion --precisions
reach.end: 56700.011820631
reach.mid: 0.021159831978064515
approach.window: 8881.037373230889
approach_near.window: 0.10000000000000001
align.final: 295.83470598788881
level.final: 93.396313456817609
open_hand.constant: 198.28043418510103
collision.constant: 0.029160876605820295
limits.constant: 10000

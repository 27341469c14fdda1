# tuned precisions (alpha), for nidplan motion --precisions
reach.end: 433.16062358092057
reach.mid: 1.2347589745911515e-05
approach.window: 4113.2224427645979
approach_near.window: 0.10000000000000001
align.final: 0.79398479767833319
level.final: 0.088519757496918636
open_hand.constant: 251.09855431235314
collision.constant: 0.14354140033298701
limits.constant: 10000

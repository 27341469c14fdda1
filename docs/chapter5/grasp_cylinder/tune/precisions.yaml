# tuned precisions (alpha), for nidplan motion --precisions
reach.end: 44634.462467555342
reach.mid: 0.0014881500941098078
approach.window: 19.417845808152087
approach_near.window: 2.414235396060227
align.final: 12.347921715034651
level.final: 0.11159604674438954
open_hand.constant: 0.32686302449648597
collision.constant: 7.1306875433642034
limits.constant: 57.922910166329878

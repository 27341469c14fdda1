# tuned precisions (alpha), for nidplan motion --precisions
reach.end: 19357.629964167554
reach.mid: 0.026515366770928282
level.constant: 17.236311135559863
upright.final: 10000
closed_hand.constant: 0.043494177186689485
collision.constant: 1.4660620763277967
limits.constant: 10000

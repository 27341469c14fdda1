# tuned precisions (alpha), for nidplan motion --precisions
reach.end: 713.15266348841385
reach.mid: 0.056112061196438044
level.constant: 56.473154965210874
upright.final: 765.67848487795425
closed_hand.constant: 0.0027769193637653144
collision.constant: 0.33257148600862019
limits.constant: 9.8757137485385993

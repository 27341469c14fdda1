# tuned precisions (alpha), for nidplan motion --precisions
reach.end: 237.45046739485628
reach.mid: 0.00070789551254904807
approach.window: 10000
approach_near.window: 223.90212716819664
align.final: 0.059850095445682018
level.final: 0.032281387152860358
open_hand.constant: 0.083552858691002055
collision.constant: 0.068188416780618016
limits.constant: 47.370937272302655

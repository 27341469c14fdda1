# tuned precisions (alpha), for nidplan motion --precisions
reach.end: 5878.5151098195829
reach.mid: 0.00080388138281893573
level.constant: 7054.8009729756341
upright.final: 1049.8566043536885
closed_hand.constant: 0.020036893406577778
collision.constant: 0.61459321384763044
limits.constant: 0.01

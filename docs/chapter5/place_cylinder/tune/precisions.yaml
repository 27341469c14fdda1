# tuned precisions (alpha), for nidplan motion --precisions
reach.end: 120.37794458080337
reach.mid: 0.00039720394845848574
level.constant: 0.0045496641260200097
upright.final: 500.85697876557998
closed_hand.constant: 0.001
collision.constant: 0.042665296039675005
limits.constant: 0.057704753692630215

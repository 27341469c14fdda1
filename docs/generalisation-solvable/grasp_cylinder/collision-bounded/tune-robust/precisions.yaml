# tuned precisions (alpha), for nidplan motion --precisions
reach.end: 371591.20392638107
reach.mid: 0.0057102885407972811
approach.window: 210.49399598148565
approach_near.window: 0.10000000000000001
align.final: 22.204117738078775
level.final: 3.5138181065638379
open_hand.constant: 136.32576822698601
collision.constant: 0.049649982609572887
limits.constant: 957.00260572751517

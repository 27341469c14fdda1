# tuned precisions (alpha), for nidplan motion --precisions
home.end: 18.649444797739466
home.mid: 100
collision.constant: 0.00066579664606907939
limits.constant: 1.3107739831619625

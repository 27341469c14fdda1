# tuned precisions (alpha), for nidplan motion --precisions
home.end: 752.04551053808768
home.mid: 11.169086001188482
collision.constant: 0.0053101653629302973
limits.constant: 0.20968200972481696

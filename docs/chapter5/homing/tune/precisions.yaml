# tuned precisions (alpha), for nidplan motion --precisions
home.end: 729.61586581836139
home.mid: 19.712268919711786
collision.constant: 0.009611210620102513
limits.constant: 4.9410823002350304

reach.end: 2000
reach.middle: 0.5

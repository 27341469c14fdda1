reach.end: 2000
collision.constant: 0.5

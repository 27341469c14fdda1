# placing with the palm's y axis held upright: the cylinder is let go of standing
upright.final: 1000
level.constant: 100

# Precisions tuned by hand for grasp_cylinder.yaml (nidplan motion ... --precisions FILE): with
# them the planned grasp works in Bullet in grasp_1, 3, 5 and 6 (nothing moved by more than
# 1 cm, two fingers hold the cylinder from opposite sides, g = 1000); in grasp_2 and 4 the hand
# hits the obstacle cyl2. A weak mid-trajectory reach (the straight line from the start would
# pull the hand off the approach axis), a tight final reach and a firm open hand (so that an
# OMPL end configuration keeps the fingers open too).
reach.mid: 1e-5
reach.end: 1e5
open_hand.constant: 3e2

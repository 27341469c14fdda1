# tuned precisions (alpha), for nidplan motion --precisions
reach.end: 550.70824546444237
reach.mid: 0.37479040728011981
approach.window: 879.02645583582034
approach_near.window: 0.24165826931023685
align.final: 3677.2715977220073
level.final: 216.62380752976455
open_hand.constant: 29.587531976055789
collision.constant: 0.28611824389529594
limits.constant: 4.373631276317691

# the robust-tuned precisions (../tune-robust/precisions.yaml) with collision.constant set to 1.2573448303606991e-2
reach.end: 311764.76400555926
reach.mid: 0.00021705185254447702
approach.window: 5.0745983260949599
approach_near.window: 269.00062972883097
align.final: 0.016831001095384018
level.final: 9615.6210608639922
open_hand.constant: 267.79244497829603
collision.constant: 1.2573448303606991e-2
limits.constant: 0.21897346891319563

# tuned precisions (alpha), for nidplan motion --precisions
reach.end: 314.60575902160929
reach.mid: 0.00023733261664695736
level.constant: 0.010823682053087426
upright.final: 14.012355589214575
closed_hand.constant: 0.0019472841945290342
collision.constant: 0.23925263870577859
limits.constant: 0.082031306979002627

; Ten nodes in a line, the token at n0, the goal at n9: relay n0-n4, relay n4-n8, step n8-n9.
(define (problem relay-p1) (:domain relay)
  (:objects n0 n1 n2 n3 n4 n5 n6 n7 n8 n9 - node t - token)
  (:init (at t n0) (link n0 n1) (link n1 n2) (link n2 n3) (link n3 n4) (link n4 n5)
         (link n5 n6) (link n6 n7) (link n7 n8) (link n8 n9))
  (:goal (at t n9)))

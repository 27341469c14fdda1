; 4 computers in a ring, 1 of them down at the start; the goal: all of them up.
(define (problem sysadmin-ring4) (:domain sysadmin)
  (:objects c0 c1 c2 c3 - computer)
  (:init (conn c0 c1) (conn c1 c2) (conn c2 c3) (conn c3 c0)
         (up c0) (up c2) (up c3))
  (:goal (and (up c0) (up c1) (up c2) (up c3))))

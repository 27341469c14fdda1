; 10 computers in a ring, 2 of them down at the start; the goal: all of them up.
(define (problem sysadmin-ring10) (:domain sysadmin)
  (:objects c0 c1 c2 c3 c4 c5 c6 c7 c8 c9 - computer)
  (:init (conn c0 c1) (conn c1 c2) (conn c2 c3) (conn c3 c4) (conn c4 c5) (conn c5 c6) (conn c6 c7) (conn c7 c8) (conn c8 c9) (conn c9 c0)
         (up c0) (up c1) (up c3) (up c4) (up c5) (up c7) (up c8) (up c9))
  (:goal (and (up c0) (up c1) (up c2) (up c3) (up c4) (up c5) (up c6) (up c7) (up c8) (up c9))))

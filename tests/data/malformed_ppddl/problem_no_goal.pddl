; problem-of: valid_domain.pddl
; expect: 3:1: the problem has no (:goal ...)
(define (problem p1) (:domain cars) (:objects l1 l2 - location)
  (:init (at l1)))

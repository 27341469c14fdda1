; problem-of: valid_domain.pddl
; expect: 4:27: unknown object 'l3'
(define (problem p1) (:domain cars) (:objects l1 l2 - location)
  (:init (at l1) (road l1 l3))
  (:goal (at l2)))

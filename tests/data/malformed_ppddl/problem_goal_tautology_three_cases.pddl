; problem-of: valid_domain.pddl
; expect: 5:10: the goal holds in every state (its cases cover them all)
(define (problem p1) (:domain cars) (:objects l1 l2 - location)
  (:init (at l1) (road l1 l2))
  (:goal (or (and (at l1) (at l2)) (not (at l1)) (not (at l2)))))

; problem-of: valid_domain.pddl
; expect: 5:10: goals must be a conjunction of literals (this one is a disjunction)
(define (problem p1) (:domain cars) (:objects l1 l2 - location)
  (:init (at l1) (road l1 l2))
  (:goal (or (and (at l1) (at l2)) (not (at l1)))))

; expect: 5:37: malformed probability '1/x'
(define (domain d)
  (:requirements :probabilistic-effects)
  (:predicates (p) (q))
  (:action a :effect (probabilistic 1/x (p))))

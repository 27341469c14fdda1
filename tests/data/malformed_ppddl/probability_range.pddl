; expect: 5:37: probability 1.5 is outside [0, 1]
(define (domain d)
  (:requirements :probabilistic-effects)
  (:predicates (p) (q))
  (:action a :effect (probabilistic 1.5 (p))))

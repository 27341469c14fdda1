; expect: 5:37: malformed probability '0x0.1'
(define (domain d)
  (:requirements :probabilistic-effects)
  (:predicates (p) (q))
  (:action a :effect (probabilistic 0x0.1 (p))))

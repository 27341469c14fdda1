; expect: 5:22: probabilities sum to 1.100000 > 1
(define (domain d)
  (:requirements :probabilistic-effects)
  (:predicates (p) (q))
  (:action a :effect (probabilistic 0.6 (p) 0.5 (q))))

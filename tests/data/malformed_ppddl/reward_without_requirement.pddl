; expect: 4:22: 'increase' needs the :rewards requirement
(define (domain d)
  (:predicates (p))
  (:action a :effect (increase (reward) 1)))

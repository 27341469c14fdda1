; expect: 5:25: unknown predicate 'q'
(define (domain d)
  (:predicates (p ?x))
  (:action a :parameters (?x)
    :precondition (and (q ?x))
    :effect (p ?x)))

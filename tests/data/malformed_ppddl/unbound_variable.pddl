; expect: 5:22: unbound variable '?z'
(define (domain d)
  (:predicates (p ?x))
  (:action a :parameters (?x)
    :precondition (p ?z)
    :effect (p ?x)))

; expect: 6:13: 'p' takes 1 argument, found 2
(define (domain d)
  (:predicates (p ?x))
  (:action a :parameters (?x ?y)
    :precondition (p ?x)
    :effect (p ?x ?y)))

; expect: 5:26: unknown type 'vehicle'
(define (domain d)
  (:types location)
  (:predicates (p ?x - location))
  (:action a :parameters (?x - vehicle) :effect (p ?x)))

; expect: 4:14: unknown action field ':prec' (expected :parameters, :precondition, :effect)
(define (domain d)
  (:predicates (p))
  (:action a :prec (p) :effect (p)))

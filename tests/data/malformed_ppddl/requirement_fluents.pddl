; expect: 3:26: requirement ':fluents' is not supported
(define (domain d)
  (:requirements :typing :fluents)
  (:predicates (p)))

; expect: 2:1: '(' is never closed
(define (domain d)
  (:predicates (p))

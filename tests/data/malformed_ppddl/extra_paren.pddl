; expect: 3:21: unexpected ')'
(define (domain d)
  (:predicates (p))))

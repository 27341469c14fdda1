; a valid domain for the problem files here
(define (domain cars)
  (:requirements :typing :probabilistic-effects)
  (:types location)
  (:predicates (at ?l - location) (road ?a ?b - location))
  (:action drive :parameters (?a ?b - location)
    :precondition (and (at ?a) (road ?a ?b))
    :effect (probabilistic 0.9 (and (at ?b) (not (at ?a))))))

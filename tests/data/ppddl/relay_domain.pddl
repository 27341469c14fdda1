; A token relayed along a line of nodes: `relay` takes six parameters (the token and the five
; nodes of a four-link stretch) and records the stretch in a six-argument predicate.
(define (domain relay)
  (:requirements :typing :probabilistic-effects)
  (:types node token)
  (:predicates (link ?x - node ?y - node) (at ?t - token ?x - node)
               (relayed ?t - token ?a - node ?b - node ?c - node ?d - node ?e - node))
  (:action relay
    :parameters (?t - token ?a - node ?b - node ?c - node ?d - node ?e - node)
    :precondition (and (at ?t ?a) (link ?a ?b) (link ?b ?c) (link ?c ?d) (link ?d ?e))
    :effect (probabilistic 0.9 (and (not (at ?t ?a)) (at ?t ?e) (relayed ?t ?a ?b ?c ?d ?e))))
  (:action step
    :parameters (?t - token ?a - node ?b - node)
    :precondition (and (at ?t ?a) (link ?a ?b))
    :effect (and (not (at ?t ?a)) (at ?t ?b))))

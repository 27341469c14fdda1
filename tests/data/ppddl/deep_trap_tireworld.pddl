; A tireworld with a trap deeper than one step: t has a spare, but its only road leads to u,
; which has none. A car that reaches t with a flat tire and no spare of its own fits t's spare
; and must then drive to u with nothing left: a flat there (probability 1/2) ends the round. So
; the state "at t, flat, t's spare still there" is a dead end of depth 3 (pick the spare, fit
; it, drive on: each the only action, the last with a dead end as an outcome), though the goal is
; reachable from it in the delete relaxation. The long way, s a b c g, has spares everywhere.
(define (domain deep-trap-tire)
  (:requirements :typing :strips :probabilistic-effects)
  (:types place)
  (:predicates (car-at ?p - place) (spare-at ?p - place) (road ?from - place ?to - place)
               (tire-ok) (carrying-spare))
  (:action drive
    :parameters (?from - place ?to - place)
    :precondition (and (car-at ?from) (road ?from ?to) (tire-ok))
    :effect (and (car-at ?to) (not (car-at ?from)) (probabilistic 0.5 (not (tire-ok)))))
  (:action pick-spare
    :parameters (?p - place)
    :precondition (and (car-at ?p) (spare-at ?p))
    :effect (and (carrying-spare) (not (spare-at ?p))))
  (:action fit-spare
    :precondition (and (carrying-spare) (not (tire-ok)))
    :effect (and (tire-ok) (not (carrying-spare)))))

(define (problem deep-trap)
  (:domain deep-trap-tire)
  (:objects s t u g a b c - place)
  (:init (car-at s) (tire-ok)
         (road s t) (road t u) (road u g)
         (road s a) (road a b) (road b c) (road c g)
         (spare-at t) (spare-at a) (spare-at b) (spare-at c))
  (:goal (car-at g)))

; A small triangle tireworld (the shape of the IPPC-2008 domain, its smallest size): from the
; corner s to the corner g the short way passes m, which has no spare tire, so a flat tire there
; (probability 1/2 on every move) is a dead end; the long way passes a, b and c, which have
; spares. The policy that takes the long way and loads a spare wherever one lies reaches the goal
; every time; one that takes the short way, half the time.
(define (domain small-triangle-tire)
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
    :precondition (carrying-spare)
    :effect (and (not (carrying-spare)) (tire-ok))))

(define (problem small-triangle)
  (:domain small-triangle-tire)
  (:objects s m g a b c - place)
  (:init (car-at s) (tire-ok)
         (road s m) (road m g)
         (road s a) (road a b) (road b c) (road c g) (road a m)
         (spare-at a) (spare-at b) (spare-at c))
  (:goal (car-at g)))

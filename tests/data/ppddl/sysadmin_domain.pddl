; A network of computers in the manner of SysAdmin (Guestrin, Koller & Parr 2001): each step,
; every computer but the one rebooted fails or recovers on its own, by its own state and that of
; the computer before it. Each ground action has three conditions per other computer, all
; independent, so its conditional effects stay factored.
(define (domain sysadmin)
  (:requirements :typing :equality :negative-preconditions :conditional-effects
                 :probabilistic-effects :existential-preconditions)
  (:types computer)
  (:predicates (up ?c - computer) (conn ?from - computer ?to - computer))
  (:action reboot
    :parameters (?x - computer)
    :precondition (not (up ?x))
    :effect (and (up ?x)
                 (forall (?c - computer)
                   (and (when (and (not (= ?c ?x)) (up ?c)
                                   (exists (?d - computer) (and (conn ?d ?c) (not (up ?d)))))
                          (probabilistic 0.2 (not (up ?c))))
                        (when (and (not (= ?c ?x)) (up ?c)
                                   (forall (?d - computer) (or (not (conn ?d ?c)) (up ?d))))
                          (probabilistic 0.02 (not (up ?c))))
                        (when (and (not (= ?c ?x)) (not (up ?c)))
                          (probabilistic 0.05 (up ?c))))))))

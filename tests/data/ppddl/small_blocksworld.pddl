; A small probabilistic blocksworld (the shape of the IPPC-2008 domain at five blocks): a block
; is picked up or put on another with probability 3/4 and falls onto the table otherwise; a
; tower of two is lifted with probability 1/10 and set down on a block with probability 1/10,
; on the table otherwise. Nothing is a dead end. Setting a lifted tower down on a block
; (its likely outcome: on the table) needs more than setting it down on the table and adds no
; more, so in the delete relaxation it is dominated.
(define (domain small-blocks)
  (:requirements :typing :equality :probabilistic-effects)
  (:types block)
  (:predicates (holding ?b - block) (emptyhand) (on-table ?b - block) (on ?b1 ?b2 - block)
               (clear ?b - block))
  (:action pick-up
    :parameters (?b1 ?b2 - block)
    :precondition (and (emptyhand) (clear ?b1) (on ?b1 ?b2))
    :effect (probabilistic
              3/4 (and (holding ?b1) (clear ?b2) (not (emptyhand)) (not (on ?b1 ?b2)))
              1/4 (and (clear ?b2) (on-table ?b1) (not (on ?b1 ?b2)))))
  (:action pick-up-from-table
    :parameters (?b - block)
    :precondition (and (emptyhand) (clear ?b) (on-table ?b))
    :effect (probabilistic 3/4 (and (holding ?b) (not (emptyhand)) (not (on-table ?b)))))
  (:action put-on-block
    :parameters (?b1 ?b2 - block)
    :precondition (and (holding ?b1) (clear ?b1) (clear ?b2) (not (= ?b1 ?b2)))
    :effect (probabilistic
              3/4 (and (on ?b1 ?b2) (emptyhand) (not (holding ?b1)) (not (clear ?b2)))
              1/4 (and (on-table ?b1) (emptyhand) (not (holding ?b1)))))
  (:action put-down
    :parameters (?b - block)
    :precondition (and (holding ?b) (clear ?b))
    :effect (and (on-table ?b) (emptyhand) (not (holding ?b))))
  (:action pick-tower
    :parameters (?b1 ?b2 ?b3 - block)
    :precondition (and (emptyhand) (clear ?b1) (on ?b1 ?b2) (on ?b2 ?b3))
    :effect (probabilistic 1/10 (and (holding ?b2) (clear ?b3) (not (emptyhand))
                                     (not (on ?b2 ?b3)))))
  (:action put-tower-on-block
    :parameters (?b1 ?b2 ?b3 - block)
    :precondition (and (holding ?b2) (on ?b1 ?b2) (clear ?b3) (not (= ?b1 ?b3)))
    :effect (probabilistic
              1/10 (and (on ?b2 ?b3) (emptyhand) (not (holding ?b2)) (not (clear ?b3)))
              9/10 (and (on-table ?b2) (emptyhand) (not (holding ?b2)))))
  (:action put-tower-down
    :parameters (?b1 ?b2 - block)
    :precondition (and (holding ?b2) (on ?b1 ?b2))
    :effect (and (on-table ?b2) (emptyhand) (not (holding ?b2)))))

(define (problem small-blocks-5)
  (:domain small-blocks)
  (:objects a b c d e - block)
  (:init (emptyhand) (on a b) (on b c) (on-table c) (on d e) (on-table e)
         (clear a) (clear d))
  (:goal (and (emptyhand) (on c a) (on a d) (on-table d) (on e b) (on-table b) (clear c)
              (clear e))))

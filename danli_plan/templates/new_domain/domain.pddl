; __NAME__: a small tidy-up domain made by `danli domain new`. Edit it, then run `danli domain check .`.
; Conventions the compiler relies on (named in planning.json): the agent stands at one object at a time
; (robotAt), starts at the object `start` of type `pose`, moves with Goto (cost = distance) and finds
; unobserved objects with Search (cost 100). Classes are not types: the compiler writes their affordances
; as static facts (isOpenable, canBePlacedTo), so the type tree stays a single-inheritance tree.
(define (domain __NAME__)
  (:requirements :typing :negative-preconditions :disjunctive-preconditions :conditional-effects :equality :action-costs)
  (:types
    pose thing - object
    item fixture - thing)

  (:predicates
    (robotAt ?o - object)
    (handEmpty)
    (isObserved ?o - thing)
    (isDummy ?o - thing)                 ; unobserved, may be searched for
    (isPickedUp ?o - item)
    (isOpen ?o - thing)
    (parentReceptacles ?o - thing ?r - thing)
    (isBlocked ?o - thing)               ; inside a closed container: kept exact by Open and Close
    (isOpenable ?o - thing)              ; static: from the ontology's affordances
    (canBePlacedTo ?o - item ?r - thing)) ; static: from the ontology's receptacle lists

  (:functions
    (distance ?from - object ?to - object)
    (total-cost))

  (:action Goto
    :parameters (?from - object ?to - thing)
    :precondition (and (robotAt ?from) (isObserved ?to) (not (= ?from ?to)))
    :effect (and (not (robotAt ?from)) (robotAt ?to) (increase (total-cost) (distance ?from ?to))))

  (:action Search
    :parameters (?from - object ?o - thing)
    :precondition (and (robotAt ?from) (isDummy ?o) (not (isObserved ?o)))
    :effect (and (isObserved ?o) (not (robotAt ?from)) (robotAt ?o) (increase (total-cost) 100)))

  (:action Pickup
    :parameters (?o - item)
    :precondition (and (robotAt ?o) (handEmpty) (not (isBlocked ?o)))
    :effect (and (isPickedUp ?o) (not (handEmpty))
                 (forall (?r - thing) (when (parentReceptacles ?o ?r) (not (parentReceptacles ?o ?r))))
                 (increase (total-cost) 10)))

  (:action Place
    :parameters (?o - item ?r - thing)
    :precondition (and (isPickedUp ?o) (robotAt ?r) (canBePlacedTo ?o ?r) (not (isBlocked ?r))
                       (or (not (isOpenable ?r)) (isOpen ?r)))
    :effect (and (not (isPickedUp ?o)) (handEmpty) (parentReceptacles ?o ?r) (increase (total-cost) 10)))

  (:action Open
    :parameters (?o - thing)
    :precondition (and (robotAt ?o) (isOpenable ?o) (not (isOpen ?o)))
    :effect (and (isOpen ?o)
                 (forall (?x - item) (when (parentReceptacles ?x ?o) (not (isBlocked ?x))))
                 (increase (total-cost) 10)))

  (:action Close
    :parameters (?o - thing)
    :precondition (and (robotAt ?o) (isOpenable ?o) (isOpen ?o))
    :effect (and (not (isOpen ?o))
                 (forall (?x - item) (when (parentReceptacles ?x ?o) (isBlocked ?x)))
                 (increase (total-cost) 10))))

; The workshop domain of danli: a robot that fetches parts and tools, assembles things, charges
; devices and puts things away.
; Objects are instances of the ontology's classes; a class is not a type: its roles are static facts
; written by the compiler from planning.json (isOpenable, isCharger, isScrewTool, canBePlacedTo, ...).
; Conventions (see README.md): the agent stands at one object at a time (robotAt); the start pose is
; the `pose` object; unobserved instances (dummies) are found with Search; no action has a quantified
; precondition: handEmpty, isBlocked and slotFree are kept exact by the effects.
(define (domain workshop)
  (:requirements :typing :negative-preconditions :disjunctive-preconditions
                 :conditional-effects :equality :action-costs)
  (:types
    pose thing - object
    item fixture - thing)           ; item: can be picked up; fixture: cannot

  (:predicates
    ; agent
    (robotAt ?o - object)
    (handEmpty)
    ; physical states of an instance
    (isObserved ?o - thing)
    (isPickedUp ?o - item)
    (isOpen ?o - thing)
    (isToggled ?o - thing)
    (isCharged ?o - thing)
    (isAssembled ?o - thing)        ; a product with a component fastened to it
    (isAttached ?o - thing)         ; a component or fastener fastened to a product: cannot be taken off
    (parentReceptacles ?o - thing ?r - thing)
    ; bookkeeping kept exact by the effects instead of quantified preconditions
    (isBlocked ?o - thing)          ; in a closed openable, or in a container that is in one
    (slotFree ?r - thing)           ; a single-slot receptacle (a charger) is empty; true for the others
    ; static facts written by the compiler
    (isDummy ?o - thing)
    (canBePlacedTo ?o - item ?r - thing)   ; also: which component fits which product
    (singleSlot ?r - thing)
    (isOpenable ?o - thing)
    (isToggleable ?o - thing)
    (isChargeable ?o - thing)
    (needsCharge ?o - thing)        ; a cordless tool that works only when charged
    (isCharger ?o - thing)
    (isWorkbench ?o - thing)
    (isProduct ?o - thing)
    (isScrewed ?o - thing)          ; a component fastened with a screw and a screw tool
    (isBolted ?o - thing)           ; a component fastened with a bolt and a wrench
    (isScrew ?o - thing)
    (isBolt ?o - thing)
    (isScrewTool ?o - thing)
    (isBoltTool ?o - thing))

  (:functions
    (distance ?from - object ?to - object)
    (total-cost))

  (:action Goto
    :parameters (?from - object ?to - thing)
    :precondition (and (robotAt ?from) (isObserved ?to) (not (= ?from ?to)))
    :effect (and (not (robotAt ?from)) (robotAt ?to)
                 (increase (total-cost) (distance ?from ?to))))

  ; find an unobserved instance: it becomes observed and the agent stands at it
  (:action Search
    :parameters (?from - object ?o - thing)
    :precondition (and (robotAt ?from) (isDummy ?o) (not (isObserved ?o)))
    :effect (and (isObserved ?o) (not (robotAt ?from)) (robotAt ?o)
                 (increase (total-cost) 100)))

  ; picking up a container carries its contents (they keep it as parent)
  (:action Pickup
    :parameters (?o - item)
    :precondition (and (robotAt ?o) (handEmpty) (not (isPickedUp ?o)) (not (isBlocked ?o))
                       (not (isAttached ?o)))
    :effect (and (isPickedUp ?o) (not (handEmpty))
                 (forall (?r - thing)
                   (when (parentReceptacles ?o ?r)
                     (and (not (parentReceptacles ?o ?r)) (slotFree ?r))))
                 (increase (total-cost) 10)))

  (:action Place
    :parameters (?o - item ?r - thing)
    :precondition (and (isPickedUp ?o) (robotAt ?r) (canBePlacedTo ?o ?r) (slotFree ?r)
                       (not (isBlocked ?r))
                       (or (not (isOpenable ?r)) (isOpen ?r)))
    :effect (and (not (isPickedUp ?o)) (handEmpty) (parentReceptacles ?o ?r)
                 (when (singleSlot ?r) (not (slotFree ?r)))
                 ; a device put on a charger that is on charges
                 (when (and (isCharger ?r) (isToggled ?r) (isChargeable ?o)) (isCharged ?o))
                 (increase (total-cost) 10)))

  ; opening frees what is inside, and what is inside an open or lidless container inside
  (:action Open
    :parameters (?o - thing)
    :precondition (and (robotAt ?o) (isOpenable ?o) (not (isOpen ?o)) (not (isBlocked ?o)))
    :effect (and (isOpen ?o)
                 (forall (?x - item) (when (parentReceptacles ?x ?o) (not (isBlocked ?x))))
                 (forall (?x ?y - item)
                   (when (and (parentReceptacles ?x ?y) (parentReceptacles ?y ?o)
                              (or (not (isOpenable ?y)) (isOpen ?y)))
                     (not (isBlocked ?x))))
                 (increase (total-cost) 10)))

  (:action Close
    :parameters (?o - thing)
    :precondition (and (robotAt ?o) (isOpenable ?o) (isOpen ?o))
    :effect (and (not (isOpen ?o))
                 (forall (?x - item) (when (parentReceptacles ?x ?o) (isBlocked ?x)))
                 (forall (?x ?y - item)
                   (when (and (parentReceptacles ?x ?y) (parentReceptacles ?y ?o)) (isBlocked ?x)))
                 (increase (total-cost) 10)))

  ; switching a charger on charges the device on it
  (:action ToggleOn
    :parameters (?o - thing)
    :precondition (and (robotAt ?o) (isToggleable ?o) (not (isToggled ?o)) (not (isBlocked ?o)))
    :effect (and (isToggled ?o)
                 (forall (?x - item)
                   (when (and (isCharger ?o) (parentReceptacles ?x ?o) (isChargeable ?x))
                     (isCharged ?x)))
                 (increase (total-cost) 10)))

  (:action ToggleOff
    :parameters (?o - thing)
    :precondition (and (robotAt ?o) (isToggleable ?o) (isToggled ?o))
    :effect (and (not (isToggled ?o))
                 (increase (total-cost) 10)))

  ; assembling: component ?x, set on product ?b standing on workbench ?w, is fastened with fastener ?f
  ; (on the bench or on the product) by tool ?t in hand; the component and the fastener stay attached
  ; to the product (they move with it and cannot be taken off)
  ; a screwed component (panel, propeller) takes a screw and a screw tool; a cordless drill must be charged
  (:action ScrewOn
    :parameters (?b - item ?x - item ?f - item ?t - item ?w - fixture)
    :precondition (and (robotAt ?w) (isWorkbench ?w) (isProduct ?b) (parentReceptacles ?b ?w)
                       (isScrewed ?x) (canBePlacedTo ?x ?b) (parentReceptacles ?x ?b) (not (isAttached ?x))
                       (isScrew ?f) (or (parentReceptacles ?f ?w) (parentReceptacles ?f ?b)) (not (isAttached ?f))
                       (isScrewTool ?t) (isPickedUp ?t) (or (not (needsCharge ?t)) (isCharged ?t)))
    :effect (and (isAssembled ?b) (isAttached ?x) (isAttached ?f)
                 (not (parentReceptacles ?f ?w)) (parentReceptacles ?f ?b)
                 (increase (total-cost) 10)))

  ; a bolted component (wheel) takes a bolt and a wrench
  (:action BoltOn
    :parameters (?b - item ?x - item ?f - item ?t - item ?w - fixture)
    :precondition (and (robotAt ?w) (isWorkbench ?w) (isProduct ?b) (parentReceptacles ?b ?w)
                       (isBolted ?x) (canBePlacedTo ?x ?b) (parentReceptacles ?x ?b) (not (isAttached ?x))
                       (isBolt ?f) (or (parentReceptacles ?f ?w) (parentReceptacles ?f ?b)) (not (isAttached ?f))
                       (isBoltTool ?t) (isPickedUp ?t))
    :effect (and (isAssembled ?b) (isAttached ?x) (isAttached ?f)
                 (not (parentReceptacles ?f ?w)) (parentReceptacles ?f ?b)
                 (increase (total-cost) 10))))

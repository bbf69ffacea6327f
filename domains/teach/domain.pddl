; The TEACh household domain of danli.
; Objects are instances of the ontology's classes; a class is not a type here: its affordances and
; roles are static facts written by the compiler (isOpenable, isSink, canBePlacedTo, ...), so the type
; tree stays a single-inheritance tree and a new class needs no change to this file.
; Conventions (see README.md): the agent stands at one object at a time (robotAt); the start pose is
; the `pose` object; unobserved dummies are found with Search; slices exist before the Slice action
; as unobserved objects linked to their whole (sliceOf) and appear when it is sliced.
(define (domain teach)
  (:requirements :typing :negative-preconditions :disjunctive-preconditions
                 :conditional-effects :universal-preconditions :equality :action-costs)
  (:types
    pose thing - object
    item fixture - thing)

  (:predicates
    ; agent
    (robotAt ?o - object)
    (handEmpty)
    ; physical states of an instance
    (isObserved ?o - thing)
    (isPickedUp ?o - item)
    (isOpen ?o - thing)
    (isToggled ?o - thing)
    (isDirty ?o - thing)
    (isCooked ?o - thing)
    (isSliced ?o - thing)
    (isFilledWithLiquid ?o - thing)
    (simbotIsFilledWithWater ?o - thing)
    (simbotIsFilledWithCoffee ?o - thing)
    (simbotIsBoiled ?o - thing)
    (parentReceptacles ?o - thing ?r - thing)
    ; bookkeeping kept exact by the effects instead of quantified preconditions
    (isBlocked ?o - thing)          ; inside a closed openable or a running appliance that holds it
    (slotFree ?r - thing)           ; a single-slot receptacle is empty (always true for the others)
    (waterRunning ?s - thing)       ; a sink whose faucet is on
    (isHot ?p - thing)              ; cookware standing on a burner that is on
    ; static facts: affordances, roles and relations written by the compiler
    (isDummy ?o - thing)
    (sliceOf ?s - thing ?o - thing)
    (canBePlacedTo ?o - item ?r - thing)
    (singleSlot ?r - thing)
    (isOpenable ?o - thing)
    (isToggleable ?o - thing)
    (isSliceable ?o - thing)
    (isFillable ?o - thing)
    (isDirtyable ?o - thing)
    (isCookable ?o - thing)
    (isBoilable ?o - thing)
    (isToastable ?o - thing)
    (isCoffeeFillable ?o - thing)
    (isSliceTool ?o - thing)
    (isSink ?o - thing)
    (isStoveBurner ?o - thing)
    (isCookware ?o - thing)
    (isMicrowave ?o - thing)
    (isToaster ?o - thing)
    (isCoffeeMachine ?o - thing)
    (locksWhenOn ?o - thing)
    (controls ?switch - thing ?target - thing)
    (feeds ?faucet - thing ?sink - thing))

  (:functions
    (distance ?from - object ?to - object)
    (total-cost))

  (:action Goto
    :parameters (?from - object ?to - thing)
    :precondition (and (robotAt ?from) (isObserved ?to) (not (= ?from ?to)))
    :effect (and (not (robotAt ?from)) (robotAt ?to)
                 (increase (total-cost) (distance ?from ?to))))

  (:action Search
    :parameters (?from - object ?o - thing)
    :precondition (and (robotAt ?from) (isDummy ?o) (not (isObserved ?o)))
    :effect (and (isObserved ?o) (not (robotAt ?from)) (robotAt ?o)
                 (increase (total-cost) 100)))

  (:action Pickup
    :parameters (?o - item)
    :precondition (and (robotAt ?o) (handEmpty) (not (isPickedUp ?o)) (not (isBlocked ?o)))
    :effect (and (isPickedUp ?o) (not (handEmpty)) (not (isHot ?o))
                 (forall (?r - thing)
                   (when (parentReceptacles ?o ?r)
                     (and (not (parentReceptacles ?o ?r)) (slotFree ?r))))
                 (increase (total-cost) 15)))

  (:action Place
    :parameters (?o - item ?r - thing)
    :precondition (and (isPickedUp ?o) (robotAt ?r) (canBePlacedTo ?o ?r) (slotFree ?r)
                       (not (isBlocked ?r))
                       (or (not (isOpenable ?r)) (isOpen ?r)))
    :effect (and (not (isPickedUp ?o)) (handEmpty) (parentReceptacles ?o ?r)
                 (when (singleSlot ?r) (not (slotFree ?r)))
                 (when (and (waterRunning ?r) (isDirtyable ?o)) (not (isDirty ?o)))
                 (when (and (waterRunning ?r) (isFillable ?o))
                   (and (isFilledWithLiquid ?o) (simbotIsFilledWithWater ?o) (not (simbotIsFilledWithCoffee ?o))))
                 (when (and (locksWhenOn ?r) (isToggled ?r)) (isBlocked ?o))
                 ; cookware put on a burner that is on heats up and cooks or boils what is in it
                 (when (and (isStoveBurner ?r) (isToggled ?r) (isCookware ?o)) (isHot ?o))
                 (forall (?x - item)
                   (when (and (isStoveBurner ?r) (isToggled ?r) (isCookware ?o)
                              (parentReceptacles ?x ?o) (isCookable ?x))
                     (isCooked ?x)))
                 (forall (?x - item)
                   (when (and (isStoveBurner ?r) (isToggled ?r) (simbotIsFilledWithWater ?o)
                              (parentReceptacles ?x ?o) (isBoilable ?x))
                     (and (simbotIsBoiled ?x) (isCooked ?x))))
                 ; food put into hot cookware
                 (when (and (isHot ?r) (isCookable ?o)) (isCooked ?o))
                 (when (and (isHot ?r) (simbotIsFilledWithWater ?r) (isBoilable ?o))
                   (and (simbotIsBoiled ?o) (isCooked ?o)))
                 (increase (total-cost) 15)))

  (:action Open
    :parameters (?o - thing)
    :precondition (and (robotAt ?o) (isOpenable ?o) (not (isOpen ?o)) (not (isBlocked ?o)))
    :effect (and (isOpen ?o)
                 (when (isMicrowave ?o) (not (isToggled ?o)))
                 (forall (?x - item) (when (parentReceptacles ?x ?o) (not (isBlocked ?x))))
                 (increase (total-cost) 15)))

  (:action Close
    :parameters (?o - thing)
    :precondition (and (robotAt ?o) (isOpenable ?o) (isOpen ?o))
    :effect (and (not (isOpen ?o))
                 (forall (?x - item) (when (parentReceptacles ?x ?o) (isBlocked ?x)))
                 (increase (total-cost) 15)))

  (:action ToggleOn
    :parameters (?o - thing)
    :precondition (and (robotAt ?o) (isToggleable ?o) (not (isToggled ?o)) (not (isBlocked ?o))
                       (or (not (isMicrowave ?o)) (not (isOpen ?o))))
    :effect (and (isToggled ?o)
                 (forall (?t - fixture) (when (controls ?o ?t) (isToggled ?t)))
                 ; a faucet runs water into its sink: rinses and fills what is there
                 (forall (?s - fixture) (when (feeds ?o ?s) (waterRunning ?s)))
                 (forall (?s - fixture ?x - item)
                   (when (and (feeds ?o ?s) (parentReceptacles ?x ?s) (isDirtyable ?x))
                     (not (isDirty ?x))))
                 (forall (?s - fixture ?x - item)
                   (when (and (feeds ?o ?s) (parentReceptacles ?x ?s) (isFillable ?x))
                     (and (isFilledWithLiquid ?x) (simbotIsFilledWithWater ?x) (not (simbotIsFilledWithCoffee ?x)))))
                 ; a knob lights its burner and heats the cookware on it (food put in later cooks)
                 (forall (?t - fixture ?p - item)
                   (when (and (controls ?o ?t) (parentReceptacles ?p ?t) (isCookware ?p)) (isHot ?p)))
                 ; a microwave cooks what is in it and boils what is in water in it
                 (forall (?x - item)
                   (when (and (isMicrowave ?o) (parentReceptacles ?x ?o) (isCookable ?x))
                     (isCooked ?x)))
                 (forall (?c ?x - item)
                   (when (and (isMicrowave ?o) (parentReceptacles ?c ?o) (parentReceptacles ?x ?c)
                              (isCookable ?x))
                     (isCooked ?x)))
                 (forall (?c ?x - item)
                   (when (and (isMicrowave ?o) (parentReceptacles ?c ?o) (simbotIsFilledWithWater ?c)
                              (parentReceptacles ?x ?c) (isBoilable ?x))
                     (simbotIsBoiled ?x)))
                 (forall (?x - item)
                   (when (and (isToaster ?o) (parentReceptacles ?x ?o) (isToastable ?x))
                     (isCooked ?x)))
                 (forall (?x - item)
                   (when (and (isCoffeeMachine ?o) (parentReceptacles ?x ?o) (isCoffeeFillable ?x))
                     (and (isFilledWithLiquid ?x) (simbotIsFilledWithCoffee ?x) (not (simbotIsFilledWithWater ?x)))))
                 (forall (?x - item)
                   (when (and (locksWhenOn ?o) (parentReceptacles ?x ?o)) (isBlocked ?x)))
                 (increase (total-cost) 15)))

  (:action ToggleOff
    :parameters (?o - thing)
    :precondition (and (robotAt ?o) (isToggleable ?o) (isToggled ?o))
    :effect (and (not (isToggled ?o))
                 (forall (?t - fixture) (when (controls ?o ?t) (not (isToggled ?t))))
                 (forall (?t - fixture ?p - item) (when (and (controls ?o ?t) (parentReceptacles ?p ?t)) (not (isHot ?p))))
                 (forall (?s - fixture) (when (feeds ?o ?s) (not (waterRunning ?s))))
                 (forall (?x - item)
                   (when (and (locksWhenOn ?o) (parentReceptacles ?x ?o)) (not (isBlocked ?x))))
                 (increase (total-cost) 15)))

  (:action Slice
    :parameters (?o - thing ?k - item)
    :precondition (and (robotAt ?o) (isSliceable ?o) (not (isSliced ?o)) (not (isBlocked ?o))
                       (isPickedUp ?k) (isSliceTool ?k))
    :effect (and (isSliced ?o)
                 (forall (?s - item) (when (sliceOf ?s ?o) (isObserved ?s)))
                 (forall (?s - item ?r - thing)
                   (when (and (sliceOf ?s ?o) (parentReceptacles ?o ?r)) (parentReceptacles ?s ?r)))
                 (increase (total-cost) 15)))

  (:action PourToFillable
    :parameters (?o - item ?t - thing)
    :precondition (and (isPickedUp ?o) (isFilledWithLiquid ?o) (robotAt ?t) (isFillable ?t)
                       (not (isFilledWithLiquid ?t)) (not (= ?o ?t)))
    :effect (and (isFilledWithLiquid ?t)
                 (when (simbotIsFilledWithWater ?o) (simbotIsFilledWithWater ?t))
                 (when (simbotIsFilledWithCoffee ?o) (simbotIsFilledWithCoffee ?t))
                 (not (isFilledWithLiquid ?o)) (not (simbotIsFilledWithWater ?o))
                 (not (simbotIsFilledWithCoffee ?o))
                 (increase (total-cost) 15)))

  (:action PourToSink
    :parameters (?o - item ?s - thing)
    :precondition (and (isPickedUp ?o) (isFilledWithLiquid ?o) (robotAt ?s) (isSink ?s))
    :effect (and (not (isFilledWithLiquid ?o)) (not (simbotIsFilledWithWater ?o))
                 (not (simbotIsFilledWithCoffee ?o))
                 (increase (total-cost) 15))))

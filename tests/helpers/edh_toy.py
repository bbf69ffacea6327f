"""Toy episodes in the EDH layout for the learned predictor's tests: a few task families, varied phrasing,
a driver history that did the completed subgoals. Small and fast; not a model of real dialogs."""

from __future__ import annotations

import json
import random
from pathlib import Path
from typing import Any

Triple = list[str | None]

FAMILIES: dict[str, tuple[list[str], list[Triple]]] = {
    "coffee": (["make me a coffee", "i would like coffee please", "prepare a cup of coffee"],
               [["Mug", "isPickedUp", None], ["Mug", "isClean", None], ["Mug", "parentReceptacles", "CoffeeMachine"],
                ["Mug", "simbotIsFilledWithCoffee", None]]),
    "toast": (["make a slice of toast", "i want toast on a plate", "toast some bread"],
              [["Bread", "isSliced", None], ["BreadSliced", "isCooked", None], ["BreadSliced", "parentReceptacles", "Plate"]]),
    "water": (["water the plant", "the plant needs water"],
              [["Mug", "isFilledWithLiquid", None], ["HousePlant", "isFilledWithLiquid", None]]),
    "clean": (["clean the {x}", "please rinse the dirty {x}", "the {x} needs washing"], [["{X}", "isClean", None]]),
    "put": (["put the {x} on the {y}", "place all {x}s onto the {y}"], [["{X}", "parentReceptacles", "{Y}"]]),
}
ITEMS = {"clean": [("mug", "Mug"), ("plate", "Plate"), ("bowl", "Bowl"), ("cup", "Cup")],
         "put": [("apple", "Apple"), ("tomato", "Tomato"), ("potato", "Potato")]}
PLACES = [("dining table", "DiningTable"), ("countertop", "CounterTop"), ("fridge", "Fridge")]
ACTIONS = {"isPickedUp": ["Pickup"], "isClean": ["Place:SinkBasin", "ToggleOn:Faucet", "Pickup"],
           "parentReceptacles": ["Pickup", "Place:{dest}"], "simbotIsFilledWithCoffee": ["ToggleOn:CoffeeMachine"],
           "isSliced": ["Pickup:Knife", "Slice", "Place:CounterTop"], "isCooked": ["Pickup", "Place:Toaster", "ToggleOn:Toaster"],
           "isFilledWithLiquid": ["Pickup", "Place:SinkBasin", "ToggleOn:Faucet"]}


def toy_episode(rng: random.Random, n: int) -> dict[str, Any]:
    family = rng.choice(sorted(FAMILIES))
    phrases, template = FAMILIES[family]
    x, X = rng.choice(ITEMS.get(family, [("", "")]))
    y, Y = rng.choice(PLACES)
    subgoals = [[str(p).replace("{X}", X).replace("{Y}", Y) if p else None for p in t] for t in template]
    done = rng.randrange(len(subgoals) + 1) if len(subgoals) > 1 else 0
    history: list[dict[str, Any]] = [{"action_name": "Text", "oid": None}]
    for patient, predicate, destination in subgoals[:done]:
        history.append({"action_name": "Forward", "oid": None})
        for step in ACTIONS[str(predicate)]:
            name, _, target = step.partition(":")
            target = target.replace("{dest}", str(destination))
            history.append({"action_name": name, "oid": f"{target or patient}_0"})
    dialog = [["Driver", rng.choice(["hi", "what should i do", "hello, task?"])],
              ["Commander", rng.choice(phrases).format(x=x, y=y)]]
    return {"instance_id": f"toy_{n:04d}", "dialog_history": dialog, "driver_action_history": history,
            "danli_subgoals": {"completed": subgoals[:done], "future": subgoals[done:]}}


def write_toy_episodes(folder: Path, count: int, seed: int = 0) -> Path:
    rng = random.Random(seed)
    folder.mkdir(parents=True, exist_ok=True)
    for n in range(count):
        (folder / f"toy_{seed}_{n:04d}.json").write_text(json.dumps(toy_episode(rng, n)))
    return folder

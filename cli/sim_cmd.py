"""`danli sim ...`: the built-in simulator from the command line. Each subcommand is one `add_*` function
in SUBCOMMANDS, so more can be registered in the `sim` group by adding a function there."""

from __future__ import annotations

import argparse
import sys
from collections.abc import Callable
from pathlib import Path
from typing import Any, TextIO

from cli.output import print_json
from cli.sim_episodes_cmd import add_generate, add_show
from danli_plan.errors import DanliError

SCENE_HELP = "a seed (an integer: a generated scene) or a JSON file: a scene or episode (with `floor_plan` and `world`) or a world state"


def register(commands: Any) -> None:
    parser = commands.add_parser(
        "sim", help="the built-in household simulator: scenes, stepping, playing by hand",
        description="Drive the built-in TEACh-style simulator: generate or load a scene, take actions, see what "
                    "the agent sees, and write top-down maps. Scenes are deterministic for their seed.")
    group = parser.add_subparsers(dest="sim_command", metavar="SUBCOMMAND", required=True)
    for add in SUBCOMMANDS:
        add(group)


def _scene_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("scene", metavar="SCENE_OR_SEED", help=SCENE_HELP)
    parser.add_argument("--split", choices=("seen", "unseen"), default="seen",
                        help="for a seed: seen floor plans, or the unseen ones no seen scene uses (default: seen)")
    parser.add_argument("--room", choices=("kitchen", "living_room", "bedroom", "bathroom"), default="kitchen",
                        help="for a seed: the kind of room to generate (default: kitchen)")


def _frame_size(text: str | None) -> tuple[int, int] | None:
    if text is None:
        return None
    parts = text.lower().split("x")
    if len(parts) != 2 or not all(p.isdigit() and int(p) > 0 for p in parts):
        raise DanliError(f"--frames: expected HEIGHTxWIDTH such as 150x150, found `{text}`")
    return int(parts[0]), int(parts[1])


# -- danli sim scene ------------------------------------------------------------------------------
def add_scene(group: Any) -> None:
    parser = group.add_parser("scene", help="describe a scene; write it as JSON or as a map",
                              description="Print a scene's floor plan, instance count and start pose; optionally "
                                          "write the scene JSON (floor plan + world state) and a top-down map PNG.")
    _scene_arguments(parser)
    parser.add_argument("--out", type=Path, metavar="FILE", help="write the scene JSON here")
    parser.add_argument("--map", type=Path, metavar="PNG", help="write the top-down map here")
    parser.add_argument("--json", action="store_true", help="print the summary as JSON")
    parser.set_defaults(run=run_scene)


def run_scene(args: argparse.Namespace) -> int:
    import json

    from danli_plan.files import atomic_write
    from danli_plan.sim import load_scene, scene_to_dict, write_map_png

    scene = load_scene(args.scene, args.split, args.room)
    if args.out:
        atomic_write(args.out, json.dumps(scene_to_dict(scene), indent=1) + "\n")
    if args.map:
        write_map_png(scene, args.map)
    start = scene.start
    summary = {"name": scene.name, "split": scene.split, "seed": scene.seed, "floor_plan": scene.floor_plan.name,
               "size_m": [round(v, 2) for v in scene.floor_plan.extent[2:]], "instances": len(scene.world.instances),
               "start": {"x": start.x, "z": start.z, "heading": start.heading, "pitch": start.pitch}}
    if args.json:
        print_json(summary)
    else:
        print(f"{scene.name}: floor plan {scene.floor_plan.name} ({summary['size_m'][0]} x {summary['size_m'][1]} m), "
              f"{summary['instances']} instances; agent starts at x={start.x} z={start.z} heading {start.heading}")
        print("\n".join(f"  {row}" for row in scene.floor_plan.rows))
    return 0


# -- danli sim step -------------------------------------------------------------------------------
def add_step(group: Any) -> None:
    parser = group.add_parser(
        "step", help="take actions in a scene and print what happened",
        description="Load a scene and take ACTIONs in turn (`Forward`, `Turn Left`, `Pickup Mug_0` by instance id, "
                    "`Pickup 0.5 0.6` by view point y x). Prints each result and what is in reach at the end. "
                    "Exit status 1 when an action failed.")
    _scene_arguments(parser)
    parser.add_argument("actions", nargs="*", metavar="ACTION", help="actions, each one argument (quote the spaces)")
    parser.add_argument("--frames", metavar="HxW", help="render frames of this size (default: none, the fast path)")
    parser.add_argument("--map", type=Path, metavar="PNG", help="write the map with the agent's path at the end")
    parser.add_argument("--frame-png", type=Path, metavar="PNG", help="write the last segmentation and depth (needs --frames)")
    parser.add_argument("--json", action="store_true", help="print the results as JSON")
    parser.set_defaults(run=run_step)


def run_step(args: argparse.Namespace) -> int:
    from danli_plan.sim import Simulator, load_scene
    from danli_plan.sim.actions import action_text, parse_action

    actions = [parse_action(text) for text in args.actions]
    if args.frame_png and not args.frames:
        raise DanliError("--frame-png: needs --frames HxW (there is no frame to write without it)")
    sim = Simulator(load_scene(args.scene, args.split, args.room), frame_size=_frame_size(args.frames))
    rows = []
    for action in actions:
        result = sim.step(action)
        rows.append({"action": action_text(action), "success": result.success, "reason": result.reason})
        if not args.json:
            print(f"{sim.steps:>3}  {action_text(action)}: " + ("ok" if result.success else f"failed ({result.reason})"))
    _write_pictures(sim, args.map, args.frame_png)
    if args.json:
        pose = sim.pose
        print_json({"steps": rows, "failed_actions": sim.failed_actions, "holding": sim.holding,
                    "pose": {"x": pose.x, "z": pose.z, "heading": pose.heading, "pitch": pose.pitch},
                    "visible": [i.id for i in sim.observation().visible], "in_reach": _in_reach(sim)})
    else:
        _print_state(sim, sys.stdout)
    return 1 if sim.failed_actions else 0


def _in_reach(sim: Any) -> list[str]:
    return [i.id for i in sim.observation().visible if sim.distance(i.id) <= sim.reach]


def _print_state(sim: Any, out: TextIO) -> None:
    pose = sim.pose
    print(f"at x={pose.x} z={pose.z} heading {pose.heading} pitch {pose.pitch}; holding {sim.holding or 'nothing'}; "
          f"{sim.steps} steps, {sim.failed_actions} failed", file=out)
    reach = _in_reach(sim)
    others = [i.id for i in sim.observation().visible if i.id not in reach]
    print(f"in reach: {', '.join(reach) or '-'}", file=out)
    print(f"in view, farther: {', '.join(others) or '-'}", file=out)


def _write_pictures(sim: Any, map_png: Path | None, frame_png: Path | None) -> None:
    from danli_plan.sim import write_map_png
    from danli_plan.sim.png import frame_image, write_png

    if map_png:
        write_map_png(sim, map_png)
    if frame_png:
        classes = {i.id: i.class_name for i in sim.world().instances}
        write_png(frame_png, frame_image(sim.observation(), classes))


# -- danli sim play -------------------------------------------------------------------------------
PLAY_HELP = """type an action (Forward, Back(ward), Turn Left, Look Down, Pan Right, Pickup Mug_0, Place 0.5 0.6, ...),
or: look (what is in view, with distances), map PNG, frame PNG, state ID (an instance's states), help, quit"""


def add_play(group: Any) -> None:
    parser = group.add_parser(
        "play", help="drive the agent by hand in the terminal",
        description="An interactive loop on a scene: type TEACh actions and see the result, the agent's pose and "
                    "what is in reach. " + PLAY_HELP.replace("\n", " "))
    _scene_arguments(parser)
    parser.add_argument("--frames", metavar="HxW", help="render frames of this size (for `frame PNG`)")
    parser.add_argument("--map", type=Path, metavar="PNG", help="rewrite this map after every action")
    parser.set_defaults(run=run_play)


def run_play(args: argparse.Namespace) -> int:
    from danli_plan.sim import Simulator, load_scene

    sim = Simulator(load_scene(args.scene, args.split, args.room), frame_size=_frame_size(args.frames))
    play(sim, sys.stdin, sys.stdout, args.map)
    return 0


def play(sim: Any, source: TextIO, out: TextIO, map_png: Path | None = None) -> None:
    """Read commands from `source` until `quit` or the end of input; one bad line is reported, not fatal."""
    from danli_plan.sim.actions import parse_action

    print(f"{sim.scene.name}: {len(sim.world().instances)} instances. {PLAY_HELP}", file=out)
    _print_state(sim, out)
    commands: dict[str, Callable[[list[str]], None]] = {
        "look": lambda rest: _look(sim, out),
        "map": lambda rest: _write_pictures(sim, Path(rest[0]), None) if rest else print("map needs a PNG path", file=out),
        "frame": lambda rest: _write_pictures(sim, None, Path(rest[0])) if rest else print("frame needs a PNG path", file=out),
        "state": lambda rest: _state(sim, rest, out),
        "help": lambda rest: print(PLAY_HELP, file=out),
    }
    for line in source:
        words = line.split()
        if not words:
            continue
        if words[0].lower() in ("quit", "exit"):
            break
        try:
            if words[0].lower() in commands:
                commands[words[0].lower()](words[1:])
                continue
            action = parse_action(line.strip())
        except (DanliError, ValueError) as error:
            print(f"error: {error}", file=out)
            continue
        result = sim.step(action)
        print("ok" if result.success else f"failed ({result.reason})", file=out)
        _print_state(sim, out)
        if map_png:
            _write_pictures(sim, map_png, None)


def _look(sim: Any, out: TextIO) -> None:
    for instance in sim.observation().visible:
        print(f"  {instance.id:<28} {sim.distance(instance.id):5.2f} m  "
              + " ".join(k for k, v in sorted(instance.states.items()) if v), file=out)


def _state(sim: Any, rest: list[str], out: TextIO) -> None:
    from danli_plan.errors import did_you_mean

    world = sim.world()
    if not rest or rest[0] not in world.by_id:
        name = rest[0] if rest else ""
        print(f"no instance `{name}`{did_you_mean(name, world.by_id)}", file=out)
        return
    instance = world.by_id[rest[0]]
    print(f"  {instance.id} ({instance.class_name}) in {', '.join(instance.parents) or 'nothing'}: "
          + ", ".join(f"{k}={v}" for k, v in sorted(instance.states.items())), file=out)


SUBCOMMANDS: tuple[Callable[[Any], None], ...] = (add_scene, add_step, add_play, add_generate, add_show)

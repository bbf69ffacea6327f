"""The learned location prior: counted on training start states, smoothed over the ontology's receptacles,
saved and read back, reachable from `danli prior` and `danli eval --location-prior`; bad files name the field."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from danli_plan.agent.evaluation import AgentSettings
from danli_plan.agent.location_prior import (
    LocationPrior,
    LocationPriorError,
    fit_prior,
    fit_prior_from_episodes,
    load_prior,
    save_prior,
)
from danli_plan.domain import DomainSpec
from danli_plan.episode import save_episode
from danli_plan.sim.episode_generation import generate_episode
from tests.helpers.command import danli
from tests.helpers.worlds import obj, world


def test_the_prior_counts_where_each_pickupable_class_sits_and_keeps_a_chance_for_allowed_places(teach: DomainSpec) -> None:
    worlds = [world(teach, obj("Drawer_0"), obj("CounterTop_0"), obj("Fork_0", parents=("Drawer_0",)),
                    obj("Fork_1", parents=("Drawer_0",)), obj("Fork_2", parents=("CounterTop_0",)), obj("Cabinet_0"))]
    prior = fit_prior(worlds, teach.ontology, "two forks in a drawer, one on the counter", smoothing=0.5)
    assert prior.counts == {"Fork": {"Drawer": 2, "CounterTop": 1}}  # fixtures and the drawer itself are not counted
    chances = prior.distribution(["Fork"])
    assert chances["Drawer"] > chances["CounterTop"] > chances["DiningTable"] > 0  # the table is allowed, never seen
    assert "Cabinet" not in chances  # the ontology gives forks no place in a cabinet
    assert abs(sum(chances.values()) - 1) < 1e-9
    assert prior.distribution(["Statue"]) == {}


def test_a_prior_is_saved_and_read_back_the_same(teach: DomainSpec, tmp_path: Path) -> None:
    worlds = [world(teach, obj("Fridge_0"), obj("Egg_0", parents=("Fridge_0",)))]
    prior = fit_prior(worlds, teach.ontology, "one egg")
    save_prior(prior, tmp_path / "prior.json")
    assert load_prior(tmp_path / "prior.json") == prior


def test_a_bad_prior_file_names_the_field(tmp_path: Path) -> None:
    path = tmp_path / "prior.json"
    path.write_text(json.dumps({"format": "danli-location-prior", "counts": {"Fork": {"Drawer": "two"}}}))
    with pytest.raises(LocationPriorError, match="`counts` must map object classes"):
        load_prior(path)
    path.write_text(json.dumps({"format": "something else"}))
    with pytest.raises(LocationPriorError, match="expected 'danli-location-prior'"):
        load_prior(path)
    (tmp_path / "empty").mkdir()
    with pytest.raises(LocationPriorError, match="no episode files"):
        fit_prior_from_episodes([tmp_path / "empty"], None)  # type: ignore[arg-type]


def test_the_domain_ships_a_prior_learned_on_seen_training_episodes(teach: DomainSpec) -> None:
    prior = load_prior(teach.folder / "location_prior.json")
    assert "split seen" in prior.trained_on and prior.episodes >= 100
    knife = prior.distribution(["Knife"])
    assert max(knife, key=knife.__getitem__) in ("CounterTop", "Drawer")


def test_danli_prior_fits_on_episode_files_and_eval_takes_it_or_none(teach: DomainSpec, tmp_path: Path) -> None:
    episodes = tmp_path / "train"
    episodes.mkdir()
    save_episode(generate_episode(0, seed=5, split="seen", domain=teach).episode, episodes / "seen_0000.json")
    done = danli("prior", "fit", str(episodes), "--out", str(tmp_path / "prior.json"), "--no-progress")
    assert done.returncode == 0, done.stderr
    assert "1 episode(s) of split seen" in done.stdout
    shown = danli("prior", "show", str(tmp_path / "prior.json"), "--class", "Plate")
    assert shown.returncode == 0 and "Plate:" in shown.stdout
    assert AgentSettings(location_prior=str(tmp_path / "prior.json")).label.endswith(f"prior={tmp_path / 'prior.json'}")
    assert AgentSettings(location_prior="none").label == "danli/oracle/oracle/no-prior"
    missing = danli("eval", str(episodes), "--location-prior", str(tmp_path / "missing.json"), "--out", str(tmp_path / "r.jsonl"))
    assert missing.returncode == 2 and "location prior" in missing.stderr and len(missing.stderr.strip().splitlines()) == 1


def test_an_empty_training_set_is_an_error(teach: DomainSpec) -> None:
    with pytest.raises(LocationPriorError, match="no pickupable instance with a receptacle"):
        fit_prior([world(teach, obj("CounterTop_0"))], teach.ontology)
    assert LocationPrior({}).distribution(["Fork"]) == {}

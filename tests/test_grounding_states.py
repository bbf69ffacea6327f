"""State fusion: scores accumulate, new evidence wins after a few frames, action effects are certain."""

from __future__ import annotations

from grounding.states import StateBelief, calibrated


def test_scores_accumulate_into_a_confident_value() -> None:
    belief = StateBelief()
    belief.add({"isDirty": 0.7})
    _, once = belief.fused()
    belief.add({"isDirty": 0.7})
    states, twice = belief.fused()
    assert states == {"isDirty": True} and twice["isDirty"] > once["isDirty"] > 0.5


def test_a_wrong_frame_after_many_right_ones_keeps_a_static_belief_at_a_goals_level_and_frames_that_disagree_turn_it() -> None:
    from danli_plan.agent.memory import ASSURED

    belief = StateBelief()
    right, wrong = calibrated(0.1, 0.8), calibrated(0.9, 0.8)  # an estimator right 80% of the time (DANLI's dirtiness)
    for _ in range(10):
        belief.add({"isDirty": right})
    belief.add({"isDirty": wrong})
    states, confidence = belief.fused()
    assert states == {"isDirty": False} and confidence["isDirty"] >= ASSURED
    for _ in range(5):
        belief.add({"isDirty": wrong})
    assert belief.fused()[0]["isDirty"] is True, "a change nobody foresaw is believed after a few frames"


def test_unsettling_one_state_keeps_the_evidence_of_the_others() -> None:
    belief = StateBelief()
    for _ in range(10):
        belief.add({"isDirty": 0.1, "isFilledWithLiquid": 0.1})
    before = dict(belief.evidence)
    belief.unsettle("isFilledWithLiquid")
    assert belief.evidence["isDirty"] == before["isDirty"]
    assert abs(belief.evidence["isFilledWithLiquid"]) < abs(before["isFilledWithLiquid"])


def test_after_the_agent_acted_nearby_the_next_frame_decides() -> None:
    belief = StateBelief()
    for _ in range(10):
        belief.add({"isCooked": 0.1})
    steady = belief.fused()[1]["isCooked"]
    belief.unsettle("isCooked")
    belief.add({"isCooked": 0.9})
    states, confidence = belief.fused()
    assert states["isCooked"] is True and 0.5 < confidence["isCooked"] < steady


def test_action_effects_override_with_full_confidence() -> None:
    belief = StateBelief()
    for _ in range(5):
        belief.add({"isOpen": 0.05})
    states, confidence = belief.fused({"isOpen": True, "isToggled": False})
    assert states == {"isOpen": True, "isToggled": False} and confidence == {"isOpen": 1.0, "isToggled": 1.0}


def test_one_frame_of_an_estimator_of_unstated_accuracy_is_no_belief_the_agent_acts_on_but_two_that_agree_are() -> None:
    from danli_plan.agent.memory import BELIEVED

    belief = StateBelief()
    belief.add({"isDirty": calibrated(0.99, None)})
    assert belief.fused()[1]["isDirty"] < BELIEVED
    belief.add({"isDirty": calibrated(0.9, None)})
    states, confidence = belief.fused()
    assert states == {"isDirty": True} and confidence["isDirty"] >= BELIEVED


def test_a_score_counts_as_its_estimators_stated_accuracy() -> None:
    from danli_plan.agent.memory import BELIEVED

    assert calibrated(0.62, 0.95) == 0.95 and round(calibrated(0.3, 0.95), 9) == 0.05 and calibrated(0.99, 0.8) == 0.8
    sure, unsure = StateBelief(), StateBelief()
    sure.add({"isDirty": calibrated(0.62, 0.95)})
    unsure.add({"isDirty": calibrated(0.99, 0.8)})
    assert sure.fused()[1]["isDirty"] >= BELIEVED > unsure.fused()[1]["isDirty"]

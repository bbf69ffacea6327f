"""The learned `SubgoalPredictor`: a trained model folder behind the core's protocol.

`load_predictor(folder).predict(instance)` reads an EDH-layout instance (the dialog and, unless the model was
trained without it, the driver's action history) and returns its completed and future subgoals.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

from danli_plan.subgoal_source import SubgoalPrediction
from learned.examples import Horizon, example_text
from learned.model import Codec, decode
from learned.model_folder import LoadedModel, load_folder


class LearnedSubgoalPredictor:
    """Greedy structure-out decoding with a loaded model; every predicted subgoal is valid in the ontology."""

    def __init__(self, loaded: LoadedModel) -> None:
        self.loaded = loaded
        self.codec = Codec(loaded.tokenizer, loaded.vocabulary, loaded.domain, loaded.config, loaded.options.future_only)

    def text(self, instance: Mapping[str, Any], where: str = "instance", horizon: Horizon | None = None) -> str:
        """The encoder's input for an instance, as the model was trained to read it."""
        return example_text(instance, self.loaded.domain, self.loaded.options.text_options(), horizon, where)

    def predict(self, instance: Mapping[str, Any], horizon: Horizon | None = None) -> SubgoalPrediction:
        return self.predict_many([instance], horizon=horizon)[0]

    def predict_many(self, instances: Sequence[Mapping[str, Any]], where: Sequence[str] = (),
                     batch_size: int = 32, horizon: Horizon | None = None) -> list[SubgoalPrediction]:
        """Predictions for many instances at once (faster than one by one); `where` names them in errors. The
        horizon (to the end of the task, or to the driver's next turn) is the instance's own by default
        (learned.examples.horizon_of)."""
        texts = [self.text(instance, where[n] if n < len(where) else "instance", horizon) for n, instance in enumerate(instances)]
        predictions = []
        for start in range(0, len(texts), batch_size):
            for completed, future in decode(self.loaded.model, self.codec, texts[start:start + batch_size]):
                predictions.append(SubgoalPrediction(completed, future))
        return predictions


def load_predictor(model_dir: Path) -> LearnedSubgoalPredictor:
    """Load a model folder offline (safetensors and JSON, nothing pickled); a SubgoalModelError naming the file
    when it is missing, incomplete or made for another ontology."""
    return LearnedSubgoalPredictor(load_folder(Path(model_dir)))

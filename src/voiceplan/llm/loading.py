"""Loading the planner's model, tokenizer and adapter so that every failure is one line (ModelUnavailable).

Why a module beside voiceplan.llm.models: `load_model` reports what is *missing* before slow work starts,
but a file that is present and broken (an adapter_model.safetensors cut in half, a config.json of another
architecture, tokenizer files deleted) failed deep inside transformers, peft or safetensors with a dozen
exception types and multi-line messages, or, for a config of another architecture, loaded a randomly
initialised model that planned noise. Here each becomes one ModelUnavailable naming the part (model,
tokenizer, adapter) and the stage that rebuilds it; `-v` logs the original traceback.
"""
from __future__ import annotations

import contextlib
import logging
from collections.abc import Iterator, Mapping
from pathlib import Path
from typing import Any

from voiceplan.llm.models import PREPARE_HINT, TRAIN_HINT, LoadedModel, ModelUnavailable, load_model

log = logging.getLogger(__name__)


def _culprit(exc: BaseException) -> str:
    """Which part a loading failure came from, by the code it was raised in: the adapter (peft), the
    tokenizer, else the model's weights or config."""
    tb, files = exc.__traceback__, []
    while tb is not None:
        files.append(tb.tb_frame.f_code.co_filename.replace("\\", "/"))
        tb = tb.tb_next
    if any("/peft/" in f for f in files):
        return "adapter"
    if any("tokeniz" in f.rsplit("/", 1)[-1] for f in files):
        return "tokenizer"
    return "model"


def _checkpoint_keys(folder: Path) -> set[str] | None:
    """The tensor names a local safetensors checkpoint holds (None: not one we can read the names of)."""
    from safetensors import safe_open

    files = sorted(folder.glob("*.safetensors"))
    if not files:
        return None
    keys: set[str] = set()
    for file in files:
        with safe_open(str(file), "pt") as fh:
            keys.update(fh.keys())
    return keys


def weights_misfit(folder: str | Path, model: Any) -> str | None:
    """Why the weights in `folder` do not fit `model` (built from its config.json), or None when they do.

    transformers only warns when a config names another architecture than the weights were saved from (it
    initialises the missing weights at random), so the names are compared here: every checkpoint tensor
    must be a model weight, and every model weight must come from the checkpoint unless it is tied to one
    that does (the tied output embedding is not saved)."""
    path = Path(folder)
    if not path.is_dir():
        return None  # a hub id: loaded as it is
    saved = _checkpoint_keys(path)
    if saved is None:
        return None
    state = model.state_dict()
    unexpected = sorted(saved - set(state))
    present = {state[k].data_ptr() for k in saved & set(state)}
    missing = sorted(k for k in set(state) - saved if state[k].data_ptr() not in present)
    if not unexpected and not missing:
        return None
    example = (unexpected or missing)[0]
    return (f"its weights do not fit its config.json ({len(unexpected)} saved tensors unused, {len(missing)} "
            f"weights not in the checkpoint, e.g. {example}): another architecture?")


@contextlib.contextmanager
def _quiet_progress() -> Iterator[None]:
    """No "Loading weights" bars from transformers while loading: a failing load then leaves exactly one line
    on stderr, and a local checkpoint loads in well under a second anyway."""
    from transformers.utils import logging as hf_logging

    was = hf_logging.is_progress_bar_enabled()
    hf_logging.disable_progress_bar()
    try:
        yield
    finally:
        if was:
            hf_logging.enable_progress_bar()


def _missing_adapter_weights(adapter: str | Path | None) -> str | None:
    """Why a local adapter folder cannot be loaded before peft tries (peft reports a missing weights file as
    an invalid hub repo id), or None."""
    if adapter is None or not Path(adapter).is_dir():
        return None
    if any((Path(adapter) / n).is_file() for n in ("adapter_model.safetensors", "adapter_model.bin")):
        return None
    return f"adapter {adapter} has no adapter_model.safetensors; rebuild it with {TRAIN_HINT}"


def load_or_explain(model_cfg: Mapping[str, Any], adapter: str | Path | None, dtype: str) -> LoadedModel:
    """`load_model(model_cfg, adapter=adapter, dtype=dtype)`, with every failure one ModelUnavailable line."""
    name = str(model_cfg["name"])
    missing = _missing_adapter_weights(adapter)
    if missing:
        raise ModelUnavailable(missing)
    try:
        with _quiet_progress():
            loaded = load_model(model_cfg, adapter=adapter, dtype=dtype)
    except ModelUnavailable:
        raise
    except Exception as exc:  # noqa: BLE001 - whatever the loaders raise, the user gets one line
        log.info("loading the model failed", exc_info=exc)
        part = _culprit(exc)
        what = {"adapter": f"adapter {adapter}", "tokenizer": f"the tokenizer of model {name}",
                "model": f"model {name}"}[part]
        hint = TRAIN_HINT if part == "adapter" else PREPARE_HINT
        detail = " ".join(str(exc).split())[:200] or "no message"
        raise ModelUnavailable(f"cannot load {what} (a truncated, corrupt or mismatched file?): "
                               f"{type(exc).__name__}: {detail}; rebuild it with {hint}") from None
    if not model_cfg.get("load_in_4bit"):
        from voiceplan.llm.models import weights_dir

        misfit = weights_misfit(weights_dir(model_cfg), loaded.model)
        if misfit:
            raise ModelUnavailable(f"cannot use model {name}: {misfit}; rebuild it with {PREPARE_HINT}")
    return loaded


__all__ = ["load_or_explain", "weights_misfit"]

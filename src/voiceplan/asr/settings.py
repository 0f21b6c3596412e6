"""The recogniser settings of a `conf/asr` option, for the command line (the stages get them composed
into params.yaml): `voiceplan transcribe --asr base` recognises exactly as the spoken stage does."""
from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from voiceplan.asr.recognize import Recognizer


def asr_settings(name: str) -> dict[str, Any]:
    """The recogniser settings of conf/asr/`name`.yaml, composed as the pipeline composes them."""
    from voiceplan.config import composed, conf_options, plain

    known = conf_options("asr")
    if name not in known:
        raise ValueError(f"unknown recogniser settings {name!r}; known (conf/asr): {', '.join(known)}")
    return plain(composed([f"asr={name}"]).asr)


def recognizer(settings: Mapping[str, Any], **options: Any) -> Recognizer:
    """A Recognizer with the settings `asr_settings` read, `options` that are not None over them (`model`, and
    Recognizer's own: `num_hypotheses`, `cpu_threads`, `cache_dir`): the one place that maps a conf/asr option
    to the recogniser, for the spoken stage, `plan --audio`, `transcribe` and `serve` alike."""
    from voiceplan.asr.recognize import Recognizer

    values = {**settings, **{k: v for k, v in options.items() if v is not None}}
    extra = {k: values[k] for k in ("num_hypotheses", "cache_dir") if k in values}
    return Recognizer(values["model"], beam_size=int(values["beam_size"]), diverse=bool(values["diverse"]),
                      diversity_penalty=float(values["diversity_penalty"]),
                      beams_per_group=int(values["beams_per_group"]), compute_type=str(values["compute_type"]),
                      cpu_threads=int(values["cpu_threads"]), bias=values["bias"],
                      sampling_temperature=float(values["sampling_temperature"]),
                      sampling_seed=int(values["sampling_seed"]),
                      prompt_template=str(values["prompt_template"]),
                      backend_env={str(k): str(v) for k, v in (values.get("backend_env") or {}).items()}, **extra)

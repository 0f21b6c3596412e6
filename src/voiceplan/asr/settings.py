"""The recogniser settings of a `conf/asr` option, for the command line (the stages get them composed
into params.yaml): `voiceplan transcribe --asr base` recognises exactly as the spoken stage does."""
from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from voiceplan.asr.recognize import Recognizer


def asr_settings(name: str) -> dict[str, Any]:
    """The recogniser settings of conf/asr/`name`.yaml, composed as the pipeline composes them."""
    from hydra import compose, initialize_config_dir
    from hydra.core.global_hydra import GlobalHydra
    from hydra.errors import MissingConfigException
    from omegaconf import OmegaConf

    from voiceplan.paths import conf_dir

    conf = conf_dir()
    known = sorted(p.stem for p in (conf / "asr").glob("*.yaml"))
    if name not in known:
        raise ValueError(f"unknown recogniser settings {name!r}; known (conf/asr): {', '.join(known)}")
    GlobalHydra.instance().clear()
    try:
        with initialize_config_dir(config_dir=str(conf.resolve()), version_base=None):
            cfg = compose("config", overrides=[f"asr={name}"])
    except MissingConfigException as exc:
        raise ValueError(str(exc)) from None
    finally:
        GlobalHydra.instance().clear()
    return OmegaConf.to_container(cfg.asr, resolve=True)


def recognizer(settings: Mapping[str, Any], **options: Any) -> Recognizer:
    """A Recognizer with the settings `asr_settings` read, `options` that are not None over them (`model`, and
    Recognizer's own: `num_hypotheses`, `cpu_threads`, `cache_dir`): the one place that maps a conf/asr option
    to the recogniser, for `plan --audio`, `transcribe` and `serve` alike."""
    from voiceplan.asr.recognize import Recognizer

    values = {**settings, **{k: v for k, v in options.items() if v is not None}}
    extra = {k: values[k] for k in ("num_hypotheses", "cpu_threads", "cache_dir") if k in values}
    return Recognizer(values["model"], beam_size=int(values["beam_size"]), diverse=bool(values["diverse"]),
                      diversity_penalty=float(values["diversity_penalty"]),
                      beams_per_group=int(values["beams_per_group"]), **extra)

"""Stage `prepare_model`: the configured model as a plain safetensors checkpoint + tokenizer under models/.

Why a stage: SmolLM2 ships as a quantised GGUF file in a wheel; transformers can read it but refuses to save
or train a model still marked GGUF-quantised, and dequantising on every load costs seconds. Doing it once
gives `train` and the `evaluate*` points an ordinary checkpoint (and DVC caches it). A model loaded as it is (Phi-3 from
a local folder or the hub) only has its availability checked and a manifest written.
"""
from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from omegaconf import DictConfig, OmegaConf

from voiceplan.io import atomic_dir
from voiceplan.llm.models import MANIFEST, ModelUnavailable, build_checkpoint, check_available, source_kind
from voiceplan.runner.stage import StageError
from voiceplan.tracking.mlflow_run import tracked_run


def run(cfg: DictConfig) -> dict[str, Any]:
    model_cfg = OmegaConf.to_container(cfg.model, resolve=True)
    out = Path(model_cfg["checkpoint"])  # models/<model.name>
    with tracked_run("prepare_model", {f"model.{k}": v for k, v in model_cfg.items() if k != "config"}, cfg) as log:
        try:
            with atomic_dir(out) as tmp:
                if source_kind(model_cfg) == "pretrained":
                    where = check_available(model_cfg)
                    manifest = {"name": model_cfg["name"], "source": model_cfg["source"], "weights": where}
                    (tmp / MANIFEST).write_text(json.dumps(manifest, indent=2) + "\n", encoding="utf-8")
                else:
                    manifest = build_checkpoint(model_cfg, tmp)
        except ModelUnavailable as exc:
            raise StageError(str(exc)) from None
        if "parameters" in manifest:
            log.metric("parameters", float(manifest["parameters"]))
    print(f"prepared {model_cfg['name']} in {out}")
    return manifest

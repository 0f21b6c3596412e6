"""Model loading: the number format chosen at run time (both paths), and one clear line for what is missing."""
from __future__ import annotations

import pytest
import torch

from voiceplan.llm import models, numerics
from voiceplan.llm.models import ModelUnavailable, load_model, pick_dtype


@pytest.fixture()
def fresh_detection():
    numerics.auto_choice.cache_clear()
    yield
    numerics.auto_choice.cache_clear()


def fake_timer(fp32_s: float, bf16_s: float):
    calls = []

    def timer(dtype):
        calls.append(dtype)
        return bf16_s if dtype is torch.bfloat16 else fp32_s
    return timer, calls


def test_bf16_units_that_pay_give_bf16_and_say_why():
    timer, _ = fake_timer(fp32_s=4.0e-3, bf16_s=1.0e-3)
    choice = numerics.choose_cpu_dtype(("avx512_bf16",), "AMD EPYC", timer=timer)
    assert choice.dtype is torch.bfloat16
    record = choice.record()
    assert record["dtype"] == "bfloat16" and record["flags_seen"] == ["avx512_bf16"]
    assert record["bf16_over_fp32"] == 4.0 and record["cpu_model"] == "AMD EPYC" and "avx512_bf16" in record["reason"]


def test_units_that_do_not_pay_keep_fp32():
    timer, _ = fake_timer(fp32_s=1.0e-3, bf16_s=3.0e-3)
    choice = numerics.choose_cpu_dtype(("amx_bf16",), timer=timer)
    assert choice.dtype is torch.float32 and choice.bf16_over_fp32 == pytest.approx(1 / 3)


def test_no_units_means_fp32_without_timing():
    timer, calls = fake_timer(fp32_s=1.0, bf16_s=1e-6)
    choice = numerics.choose_cpu_dtype((), timer=timer)
    assert choice.dtype is torch.float32 and calls == [] and "no bf16 units" in choice.reason


def test_auto_follows_the_cpu_flags(monkeypatch, fresh_detection):
    monkeypatch.setattr(torch.cuda, "is_available", lambda: False)
    monkeypatch.setattr(numerics, "cpu_bf16_flags", lambda: ("avx512_bf16",))
    monkeypatch.setattr(numerics, "gemm_seconds", lambda dtype, *a, **k: 1.0 if dtype is torch.bfloat16 else 4.0)
    assert pick_dtype("auto") is torch.bfloat16


def test_auto_without_units_is_fp32(monkeypatch, fresh_detection):
    monkeypatch.setattr(torch.cuda, "is_available", lambda: False)
    monkeypatch.setattr(numerics, "cpu_bf16_flags", lambda: ())
    assert pick_dtype("auto") is torch.float32


def test_the_probe_is_single_threaded_and_restores_threads():
    before = torch.get_num_threads()
    seconds = numerics.gemm_seconds(torch.float32, shape=(32, 32, 32), reps=3)
    assert seconds > 0 and torch.get_num_threads() == before


def test_explicit_dtypes_and_a_bad_one():
    assert pick_dtype("fp32") is torch.float32 and pick_dtype("bf16") is torch.bfloat16
    with pytest.raises(ValueError, match="unknown dtype"):
        pick_dtype("int3")


@pytest.mark.parametrize("dtype", ["fp32", "bf16"])
def test_the_model_runs_in_both_formats(tiny_cfg, dtype):
    loaded = load_model(tiny_cfg, dtype=dtype)
    assert loaded.dtype is pick_dtype(dtype) and next(loaded.model.parameters()).dtype is loaded.dtype
    ids = loaded.tokenizer("go to the kitchen", return_tensors="pt")["input_ids"]
    with torch.inference_mode():
        logits = loaded.model(input_ids=ids).logits
    assert logits.shape[-1] == len(loaded.tokenizer) and torch.isfinite(logits.float()).all()


def one_line(exc: pytest.ExceptionInfo) -> str:
    text = str(exc.value)
    assert "\n" not in text
    return text


def test_missing_checkpoint_names_the_stage(tiny_cfg, tmp_path):
    with pytest.raises(ModelUnavailable) as exc:
        load_model({**tiny_cfg, "checkpoint": str(tmp_path / "nowhere")})
    assert "dvc repro prepare_model" in one_line(exc)


def test_missing_adapter_names_the_stage(tiny_cfg, tmp_path):
    with pytest.raises(ModelUnavailable) as exc:
        load_model(tiny_cfg, adapter=tmp_path / "no-adapter")
    assert "dvc repro train" in one_line(exc)


def test_4bit_model_without_cuda_says_so_before_any_work(monkeypatch):
    monkeypatch.setattr(torch.cuda, "is_available", lambda: False)
    phi3 = {"name": "phi-3-mini-4k-instruct", "source": "microsoft/Phi-3-mini-4k-instruct", "load_in_4bit": True}
    with pytest.raises(ModelUnavailable) as exc:
        load_model(phi3)
    assert "CUDA" in one_line(exc)


def test_missing_weights_say_so(monkeypatch, tmp_path):
    monkeypatch.setattr(torch.cuda, "is_available", lambda: True)
    with pytest.raises(ModelUnavailable) as exc:
        load_model({"name": "phi", "source": "nobody/no-such-model", "load_in_4bit": True})
    assert "not found" in one_line(exc)
    with pytest.raises(ModelUnavailable):
        load_model({"name": "phi", "source": str(tmp_path / "missing-dir"), "load_in_4bit": False})


def test_packaged_gguf_is_hash_checked(tiny_cfg):
    path, digest = models.verified_file(tiny_cfg["tokenizer"], tiny_cfg["sha256"])
    assert path.suffix == ".gguf" and digest == tiny_cfg["sha256"]
    with pytest.raises(ModelUnavailable, match="sha256 mismatch"):
        models.verified_file(tiny_cfg["tokenizer"], "0" * 64)


def test_missing_package_says_how_to_install():
    with pytest.raises(ModelUnavailable, match="make setup"):
        models.package_file("package:no_such_wheel_pkg/model.gguf")


def test_prepared_checkpoint_is_plain_and_seeded(tiny_cfg, tmp_path):
    import json

    from voiceplan.llm.models import build_checkpoint

    manifest = build_checkpoint(tiny_cfg, tmp_path / "again")
    assert (tmp_path / "again" / "model.safetensors").is_file()
    assert json.loads((tmp_path / "again" / "config.json").read_text()).get("quantization_config") is None
    assert manifest["parameters"] < 10_000_000
    from safetensors.torch import load_file

    a = load_file(tmp_path / "again" / "model.safetensors")
    b = load_file(f"{tiny_cfg['checkpoint']}/model.safetensors")
    assert a.keys() == b.keys() and all(torch.equal(a[k], b[k]) for k in a)


@pytest.mark.slow
def test_prepared_checkpoint_does_not_depend_on_the_shell(tiny_cfg, tmp_path):
    """The same bytes with HF_HUB_OFFLINE set and unset: transformers writes the tokenizer's `local_files_only`
    into tokenizer_config.json, so a fresh clone's `make repro` (no variable) found `train` and every LLM point
    stale against a lock written with it. Subprocesses, because huggingface_hub reads the variable at import."""
    import hashlib
    import json
    import os
    import subprocess
    import sys
    from pathlib import Path

    root = Path(__file__).resolve().parents[2]
    script = ("import json, sys; from voiceplan.llm.models import build_checkpoint; "
              "build_checkpoint(json.loads(sys.argv[1]), sys.argv[2])")
    digests = []
    for offline in ("1", None):
        env = {k: v for k, v in os.environ.items() if k != "HF_HUB_OFFLINE"}
        env.update({"PYTHONPATH": str(root / "src"), "TQDM_DISABLE": "1"})
        if offline:
            env["HF_HUB_OFFLINE"] = offline
        out = tmp_path / f"offline-{offline}"
        subprocess.run([sys.executable, "-c", script, json.dumps(tiny_cfg), str(out)], env=env, check=True,
                       capture_output=True, timeout=300)
        digests.append({f.name: hashlib.sha256(f.read_bytes()).hexdigest() for f in sorted(out.iterdir())})
    assert digests[0] == digests[1]
    assert json.loads((tmp_path / "offline-None" / "tokenizer_config.json").read_text()).get("local_files_only")


def test_checkpoint_folder_is_replaced_atomically(tmp_path):
    from voiceplan.io import atomic_dir

    target = tmp_path / "models" / "m"
    with atomic_dir(target) as tmp:
        (tmp / "a.txt").write_text("one")
    with pytest.raises(RuntimeError):
        with atomic_dir(target) as tmp:
            (tmp / "a.txt").write_text("half")
            raise RuntimeError("killed mid-write")
    assert (target / "a.txt").read_text() == "one"
    with atomic_dir(target) as tmp:
        (tmp / "b.txt").write_text("two")
    assert sorted(p.name for p in target.iterdir()) == ["b.txt"]
    assert sorted(p.name for p in target.parent.iterdir()) == ["m"]


def test_stage_outputs_record_the_choice_without_the_timing() -> None:
    """training.json and the evaluation metrics are DVC outputs that must be byte-identical on a rerun: they
    keep the choice, its verdict, the CPU and its flags, but not the measured ratio (benchmark files do)."""
    from voiceplan.llm.numerics import choose_cpu_dtype

    runs = [choose_cpu_dtype(("avx512_bf16",), "EPYC", timer=lambda dt, s=slow: s if dt == torch.float32 else 1.0)
            for slow in (3.9, 4.4)]
    assert runs[0].record()["bf16_over_fp32"] != runs[1].record()["bf16_over_fp32"]
    stable = [r.record(measured=False) for r in runs]
    assert stable[0] == stable[1] and "bf16_over_fp32" not in stable[0] and stable[0]["dtype"] == "bfloat16"
    assert "beat fp32" in stable[0]["reason"] and stable[0]["flags_seen"] == ["avx512_bf16"]

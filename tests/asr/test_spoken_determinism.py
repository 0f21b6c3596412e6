"""The spoken stage's bytes: the same on a second run, and independent of the CPU's matrix kernels.

Across machines the spoken sample's transcripts used to differ (issue 36): CTranslate2 runs Intel MKL on
Intel CPUs and oneDNN elsewhere, each with kernels per instruction set, and int8 activations turned their
last-bit differences into other hypotheses. float32 (conf/asr) keeps the hypotheses; the kernel switches
below make one machine run the other machines' code paths (ONEDNN_MAX_CPU_ISA=AVX2: an AVX2-only CPU's;
CT2_USE_MKL=1: an Intel CPU's library)."""
from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

from speech_marks import needs_espeak, needs_tiny

ROOT = Path(__file__).resolve().parents[2]
COMMANDS = ["bring me a coke from the kitchen counter", "find Robin in the bedroom and follow her",
            "put the sponge on the side tables in the living room"]
RECOGNISE = """
import json, sys
from voiceplan.asr.recognize import Recognizer
rec = Recognizer("tiny.en", compute_type="float32")
print(json.dumps([rec.transcribe(w) for w in sys.argv[1:]]))
"""


@pytest.fixture(scope="module")
def wavs(tmp_path_factory):
    from voiceplan.asr.speech import speak_to_wav

    folder = tmp_path_factory.mktemp("kernels")
    return [str(speak_to_wav(c, folder / f"{i}.wav", snr_db=20.0, seed=[0, i])) for i, c in enumerate(COMMANDS)]


def _recognise(wavs: list[str], **env: str) -> list[list[str]]:
    full = {**os.environ, "PYTHONPATH": str(ROOT / "src"), **env}
    out = subprocess.run([sys.executable, "-c", RECOGNISE, *wavs], env=full, capture_output=True, text=True,
                         timeout=300)
    assert out.returncode == 0, out.stderr[-2000:]
    return json.loads(out.stdout.strip().splitlines()[-1])


@needs_espeak
@needs_tiny
def test_float32_transcripts_do_not_depend_on_the_cpu_kernels(wavs):
    here = _recognise(wavs)
    assert _recognise(wavs, ONEDNN_MAX_CPU_ISA="AVX2") == here
    assert _recognise(wavs, CT2_USE_MKL="1") == here


@needs_espeak
@needs_tiny
def test_the_spoken_stage_writes_the_same_bytes_twice(tmp_path):
    """Two runs of stage `spoken` (smoke sizes, the tiny recogniser): byte-identical samples and metrics."""
    from voiceplan.pipeline import generate_commands
    from voiceplan.config import composed

    data = tmp_path / "data"
    cfg = composed(["profile=smoke", f"paths.data={data}", f"paths.reports={tmp_path}/r0",
                    f"tracking.uri=sqlite:///{tmp_path}/gen.db"])
    generate_commands.run(cfg)
    env = {**os.environ, "PYTHONPATH": str(ROOT / "src")}
    env.pop("MLFLOW_TRACKING_URI", None)
    outputs = []
    for run in ("a", "b"):
        out = subprocess.run([sys.executable, "stages/spoken.py", "profile=smoke", "asr=tiny", f"paths.data={data}",
                              f"noise.spoken.out_dir={tmp_path}/{run}", f"paths.reports={tmp_path}/{run}/reports",
                              f"tracking.uri=sqlite:///{tmp_path}/{run}.db"],
                             cwd=ROOT, env=env, capture_output=True, text=True, timeout=300)
        assert out.returncode == 0, out.stderr[-3000:]
        files = sorted((tmp_path / run).glob("*.jsonl")) + [tmp_path / run / "reports/metrics/asr.json"]
        outputs.append([f.read_bytes() for f in files])
    assert len(outputs[0]) >= 2 and outputs[0] == outputs[1]   # a split or more, and asr.json
    record = json.loads(outputs[0][-1])["recogniser"]
    assert record["compute_type"] == "float32" and record["ctranslate2"]

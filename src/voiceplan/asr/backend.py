"""CTranslate2's CPU numerics, pinned, and the recogniser's environment, recorded.

CTranslate2 chooses its matrix library from the CPU it runs on (Intel MKL on Intel CPUs, oneDNN on others)
and oneDNN then chooses its kernels by instruction set (AVX2, AVX-512, AMX). Kernels sum in different orders,
a beam's scores move in their last bits, and close hypotheses swap places: the same WAVs gave other
transcripts on another machine (docs/reproducibility.md has the measurements). conf/asr `backend_env` sets
the libraries' own switches (CT2_USE_MKL, CT2_FORCE_CPU_ISA, ONEDNN_MAX_CPU_ISA) so that every x86-64
machine runs one code path. They are read when CTranslate2 first loads a model, so they are set before the
first recogniser loads, and one process keeps the first settings it pinned.
"""
from __future__ import annotations

import functools
import os
import shutil
import subprocess
from collections.abc import Mapping
from importlib import metadata

from voiceplan.asr.speech import ESPEAK, SpeechError

_pinned: dict[str, str] | None = None


def pin_backend(env: Mapping[str, str]) -> dict[str, str]:
    """Set the backend's environment variables `env` for this process (before CTranslate2 loads a model).

    A second recogniser in the same process must ask for the same settings: the libraries read them once."""
    global _pinned
    wanted = {str(k): str(v) for k, v in env.items()}
    if _pinned is None:
        os.environ.update(wanted)
        _pinned = wanted
    elif wanted != _pinned:
        raise SpeechError(f"the recogniser's backend is already pinned to {_pinned} in this process; "
                          f"{wanted} would need a new process (CTranslate2 reads these settings once)")
    return dict(_pinned)


@functools.lru_cache(maxsize=1)
def espeak_version() -> str | None:
    """espeak-ng's version line (e.g. "1.51"), or None when it is not installed."""
    if shutil.which(ESPEAK) is None:
        return None
    try:
        out = subprocess.run([ESPEAK, "--version"], capture_output=True, text=True, check=False, timeout=10).stdout
    except (OSError, subprocess.SubprocessError):
        return None
    words = out.split()
    return words[words.index("text-to-speech:") + 1] if "text-to-speech:" in words else out.strip()[:40] or None


def _version(package: str) -> str | None:
    try:
        return metadata.version(package)
    except metadata.PackageNotFoundError:
        return None


def recogniser_environment(backend_env: Mapping[str, str], compute_type: str, cpu_threads: int) -> dict[str, object]:
    """What a transcript's bytes depend on besides the audio and the model: library versions, the pinned
    backend, the compute type and the threads. Machine-independent by design (asr.json is committed); the
    CPU itself goes to MLflow."""
    return {
        "ctranslate2": _version("ctranslate2"),
        "faster_whisper": _version("faster-whisper"),
        "espeak_ng": espeak_version(),
        "compute_type": compute_type,
        "cpu_threads": cpu_threads,
        "backend_env": dict(sorted((str(k), str(v)) for k, v in backend_env.items())),
    }


def cpu_description() -> dict[str, str]:
    """This machine's CPU model and the vector extensions the backends dispatch on (for MLflow, not git)."""
    model, flags = "unknown", set()
    try:
        with open("/proc/cpuinfo", encoding="utf-8", errors="replace") as f:
            for line in f:
                key, _, value = line.partition(":")
                if key.strip() == "model name" and model == "unknown":
                    model = value.strip()
                elif key.strip() == "flags" and not flags:
                    flags = set(value.split())
    except OSError:
        pass
    isa = [f for f in ("avx2", "avx512f", "avx512_vnni", "avx512_bf16", "amx_bf16") if f in flags]
    return {"cpu_model": model, "cpu_isa": " ".join(isa) or "unknown"}

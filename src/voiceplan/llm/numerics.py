"""Which number format the model computes in on this machine, and why: a choice that holds under load.

Machines of this project differ from run to run (AMX one day, AVX512-BF16 on a Zen 4/5 EPYC another, AVX2 only
a third). bf16 pays only where the CPU has bf16 units: there a bf16 GEMM at the model's shapes runs about 4.5x
fp32; without them bf16 is emulated and slower. The decision therefore rests on the CPU's features, which no
other process can change. A timing is kept only as a check that the units really pay, and it is built to give
the same answer on a loaded machine: one thread (two-thread oneDNN calls stall in their barrier while another
process holds a core: a 512² bf16 matmul took 7.9 ms against 0.4 ms quiet), the model's own GEMM shape, and
the best of many repetitions. The choice and its evidence (CPU model, flags seen, measured ratio) go into every
training and planning record and benchmark file (`DtypeChoice.record`).
"""
from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import Any

import torch

BF16_FLAGS = ("amx_bf16", "avx512_bf16")         # /proc/cpuinfo names of the units bf16 needs
# one projection of SmolLM2-135M at a prefill of 600 tokens (m x k x n), the shape training and planning run
PROBE_SHAPE = (600, 576, 1536)
PROBE_REPS = 15

Timer = Callable[[torch.dtype], float]


@dataclass(frozen=True)
class DtypeChoice:
    """The compute dtype and the evidence it was chosen on."""

    dtype: torch.dtype
    reason: str
    cpu_model: str = ""
    flags_seen: tuple[str, ...] = ()
    bf16_over_fp32: float | None = None      # fp32 time / bf16 time, one thread, best of PROBE_REPS
    extra: dict[str, Any] = field(default_factory=dict)
    verdict: str = ""                        # the reason without the measured numbers (empty: `reason` has none)

    def record(self, measured: bool = True) -> dict[str, Any]:
        """The JSON-ready form. Benchmark files take it whole; stage outputs (training.json, evaluation
        metrics) take it with `measured=False`, without the timing, so a rerun writes the same bytes."""
        out = {"dtype": str(self.dtype).removeprefix("torch."), "reason": self.reason, "cpu_model": self.cpu_model,
               "flags_seen": list(self.flags_seen),
               "bf16_over_fp32": None if self.bf16_over_fp32 is None else round(self.bf16_over_fp32, 2),
               **self.extra}
        if not measured:
            out.pop("bf16_over_fp32")
            out["reason"] = self.verdict or self.reason
        return out


def cpu_model() -> str:
    """The CPU's model name (Linux /proc/cpuinfo; the platform's processor string elsewhere)."""
    try:
        for line in Path("/proc/cpuinfo").read_text(encoding="utf-8", errors="replace").splitlines():
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    import platform

    return platform.processor() or platform.machine()


def cpu_bf16_flags() -> tuple[str, ...]:
    """The bf16 units this CPU reports: the kernel's flag list where there is one, else torch's own probes."""
    try:
        text = Path("/proc/cpuinfo").read_text(encoding="utf-8", errors="replace")
    except OSError:
        text = ""
    flags: set[str] = set()
    for line in text.splitlines():
        if line.startswith("flags"):
            flags.update(line.split(":", 1)[1].split())
            break
    if flags:
        return tuple(f for f in BF16_FLAGS if f in flags)
    probes = {"amx_bf16": "_is_amx_tile_supported", "avx512_bf16": "_is_avx512_bf16_supported"}
    return tuple(name for name, probe in probes.items() if bool(getattr(torch.cpu, probe, lambda: False)()))


def gemm_seconds(dtype: torch.dtype, shape: tuple[int, int, int] = PROBE_SHAPE, reps: int = PROBE_REPS,
                 threads: int = 1) -> float:
    """Best-of-`reps` time of one (m x k) @ (k x n) GEMM on `threads` threads. The dtype probe uses ONE: a
    single thread does not wait on a barrier for a core another process holds, so the minimum is the same on
    a quiet and a loaded machine (the training bench also times two, on a quiet one)."""
    m, k, n = shape
    a = torch.randn(m, k).to(dtype)
    b = torch.randn(k, n).to(dtype)
    before = torch.get_num_threads()
    torch.set_num_threads(threads)
    try:
        a @ b                               # warm-up: oneDNN picks its kernel on the first call
        best = float("inf")
        for _ in range(reps):
            start = time.perf_counter()
            a @ b
            best = min(best, time.perf_counter() - start)
    finally:
        torch.set_num_threads(before)
    return best


def choose_cpu_dtype(flags: tuple[str, ...], model_name: str = "", timer: Timer | None = None) -> DtypeChoice:
    """bf16 when the CPU has bf16 units and a bf16 GEMM beats fp32 there (the timing only confirms the flags:
    a CPU that reports units but emulates them keeps fp32); fp32 otherwise, without timing anything."""
    if not flags:
        return DtypeChoice(torch.float32, "no bf16 units (amx_bf16 / avx512_bf16) on this CPU: bf16 would be "
                           "emulated", model_name, flags)
    timer = timer or gemm_seconds
    ratio = timer(torch.float32) / max(timer(torch.bfloat16), 1e-12)
    if ratio <= 1.0:
        return DtypeChoice(torch.float32, f"bf16 units present but a bf16 GEMM ran {ratio:.2f}x fp32 on one "
                           "thread", model_name, flags, ratio,
                           verdict="bf16 units present but a bf16 GEMM did not beat fp32 on one thread")
    return DtypeChoice(torch.bfloat16, f"bf16 units ({', '.join(flags)}): a bf16 GEMM ran {ratio:.2f}x fp32 on "
                       "one thread", model_name, flags, ratio,
                       verdict=f"bf16 units ({', '.join(flags)}): a bf16 GEMM beat fp32 on one thread")


@lru_cache(maxsize=1)
def auto_choice() -> DtypeChoice:
    """The `auto` choice on this machine, made once a process: bf16 on CUDA with bf16, else by the CPU."""
    if torch.cuda.is_available():
        name = torch.cuda.get_device_name(0)
        if torch.cuda.is_bf16_supported():
            return DtypeChoice(torch.bfloat16, "CUDA device with bf16", name)
        return DtypeChoice(torch.float32, "CUDA device without bf16", name)
    return choose_cpu_dtype(cpu_bf16_flags(), cpu_model())


_DTYPES = {"bf16": torch.bfloat16, "bfloat16": torch.bfloat16, "fp32": torch.float32, "float32": torch.float32,
           "fp16": torch.float16, "float16": torch.float16}


def choose_dtype(preference: str = "auto") -> DtypeChoice:
    """`auto` (see auto_choice) or an explicit "bf16" / "fp32" / "fp16", which always wins."""
    if preference == "auto":
        return auto_choice()
    if preference not in _DTYPES:
        raise ValueError(f"unknown dtype {preference!r}; use auto, bf16, fp32 or fp16")
    return DtypeChoice(_DTYPES[preference], f"set in the config (dtype: {preference})", cpu_model(),
                       cpu_bf16_flags() if not torch.cuda.is_available() else ())


def autocast(dtype: torch.dtype | None, device_type: str | None = None) -> Any:
    """The one autocast of the project: on for a bf16 compute dtype, a no-op context for None or fp32 (fp32
    master weights then compute in fp32). `device_type` defaults to CUDA when present, else the CPU."""
    device_type = device_type or ("cuda" if torch.cuda.is_available() else "cpu")
    on = dtype is not None and dtype != torch.float32
    return torch.autocast(device_type=device_type, dtype=dtype if on else torch.bfloat16, enabled=on)

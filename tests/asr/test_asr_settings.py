"""conf/asr: the recogniser settings the spoken stage composes are the ones the command line reads."""
from __future__ import annotations

import numpy as np
import pytest
import yaml

from voiceplan.asr import speech
from voiceplan.asr.settings import asr_settings
from voiceplan.cli import main
from voiceplan.runner.params import compose_params


@pytest.mark.parametrize("profile, name", [("quick", "base"), ("smoke", "tiny")])
def test_command_line_settings_match_the_profiles(profile: str, name: str) -> None:
    composed = yaml.safe_load(compose_params(overrides=[f"profile={profile}"]))
    assert asr_settings(name) == composed["asr"]


def test_tiny_is_base_with_the_small_model() -> None:
    assert asr_settings("tiny") == {**asr_settings("base"), "model": "tiny.en"}


def test_paper_profile_uses_diverse_beam_search() -> None:
    assert yaml.safe_load(compose_params(overrides=["profile=paper"]))["asr"]["diverse"] is True


def test_unknown_settings_are_one_line(tmp_path, capsys) -> None:
    wav = tmp_path / "tone.wav"
    speech.write_wav(wav, 0.1 * np.sin(np.arange(16_000) * 0.2).astype(np.float32))
    assert main(["transcribe", str(wav), "--asr", "huge"]) == 2
    err = capsys.readouterr().err
    assert "unknown recogniser settings 'huge'" in err and "base, tiny" in err and len(err.strip().splitlines()) == 1


def test_every_setting_reaches_the_recogniser(monkeypatch) -> None:
    """One map from conf/asr to Recognizer: each key of the settings arrives as its argument."""
    import voiceplan.asr.recognize as recognize
    from voiceplan.asr.settings import recognizer

    seen = {}

    class Capture:
        def __init__(self, model, **kwargs):
            seen.update(model=model, **kwargs)

    monkeypatch.setattr(recognize, "Recognizer", Capture)
    settings = {**asr_settings("base"), "bias": "hotwords", "compute_type": "int8", "cpu_threads": 3,
                "sampling_temperature": 0.5, "sampling_seed": 7, "backend_env": {"CT2_USE_MKL": 1}}
    recognizer(settings, num_hypotheses=4)
    for key, value in settings.items():
        if key == "backend_env":
            assert seen[key] == {"CT2_USE_MKL": "1"}
        else:
            assert seen[key] == value, key

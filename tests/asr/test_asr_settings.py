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

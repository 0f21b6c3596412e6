"""`voiceplan noise` prints numbered hypotheses; bad input is one clear line, exit code 2."""
from __future__ import annotations

import pytest

from voiceplan.cli import main


def test_prints_four_numbered_hypotheses(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["noise", "--wer", "0.3", "--seed", "0", "bring me the drink from the kitchen"]) == 0
    lines = capsys.readouterr().out.splitlines()
    assert [line.split(". ", 1)[0] for line in lines] == ["0", "1", "2", "3"]
    texts = [line.split(". ", 1)[1] for line in lines]
    assert len(set(texts)) == 4 and "bring me the drink from the kitchen" not in texts[1:]


def test_unquoted_words_n_and_catastrophic(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["noise", "-n", "2", "--wer", "0", "go", "to", "the", "kitchen"]) == 0
    assert capsys.readouterr().out.splitlines() == ["0. go to the kitchen", "1. go to the kitchen"]
    assert main(["noise", "--catastrophic", "find John at the side table"]) == 0
    assert len(capsys.readouterr().out.splitlines()) == 4


@pytest.mark.parametrize("text", ["", "   ", "?!"])
def test_empty_text_is_a_clear_error(capsys: pytest.CaptureFixture[str], text: str) -> None:
    assert main(["noise", "--wer", "0.3", text]) == 2
    err = capsys.readouterr().err
    assert "voiceplan noise: error:" in err and "empty" in err and "Traceback" not in err


def test_bad_wer_is_rejected(capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit) as exc:
        main(["noise", "--wer", "-1", "go"])
    assert exc.value.code == 2
    assert "WER must be" in capsys.readouterr().err

import subprocess
import sys


def test_help_works():
    out = subprocess.run([sys.executable, "-m", "voiceplan.cli", "--help"], capture_output=True, text=True)
    assert out.returncode == 0 and "voiceplan" in out.stdout


def test_user_errors_are_one_line_with_the_subcommand_named():
    out = subprocess.run([sys.executable, "-m", "voiceplan.cli", "plan", "--env", "nowhere", "go to the kitchen"],
                         capture_output=True, text=True)
    assert out.returncode == 2
    assert out.stderr.startswith("voiceplan plan: error: unknown arena 'nowhere'")
    assert "Traceback" not in out.stderr

import subprocess
import sys


def test_help_works():
    out = subprocess.run([sys.executable, "-m", "voiceplan.cli", "--help"], capture_output=True, text=True)
    assert out.returncode == 0 and "voiceplan" in out.stdout

"""Console entry point; subcommands are registered by each concern's package."""
import sys


def main(argv=None) -> int:
    print("voiceplan")
    return 0

"""voiceplan: voice-command transcripts to executable robot action plans."""
__version__ = "0.1.0"

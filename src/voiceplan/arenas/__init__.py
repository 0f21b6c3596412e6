"""Arenas: the competition environments (rooms, locations, objects, people) and semantic maps of them."""
from voiceplan.arenas.model import Arena, load_arena

__all__ = ["Arena", "load_arena"]

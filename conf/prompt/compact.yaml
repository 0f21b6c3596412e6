# The paper's prompt with a shorter map: one line per room instead of JSON (about half the map's tokens).
defaults:
  - paper
  - _self_
name: compact
map_format: compact
environment: "What you know about the environment (room: surface ~distance [objects on it]; locations):"

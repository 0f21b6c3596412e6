"""Operator commands: generated examples re-said the way people at a competition or at home say them.

The generators speak one dialect. This package renders an example's meaning (its frame, read together
with its ground-truth plan: `frames`) through templates written deliberately unlike the generators'
(`paraphrase`, `templates_eval.yaml`, `templates_train.yaml`), keeping the example's plan, goals, world and
map, so the simulator scores a paraphrase exactly like its source. How they differ from the generators:
  - politeness and hedges as wrappers ("could you ...?", "robot, please ...", "i need you to ...") and
    statements instead of imperatives ("i need the sponge", "the cola on the shelf belongs on the desk");
  - questions instead of "tell me ..." ("how many drinks are there on the shelf?", "what's the heaviest
    thing on the desk?");
  - other verbs (grab, hand, carry, set down, search, track down, go after, show the way, say hi, shut,
    get ... open, fill; the training set: pass, collect, drop off, seek out, tag along with, wave hello, ...)
    and word orders; compound verbs on one object or person ("pick up and hand me ...", "find and
    follow ..."); pronouns for a person or object referred back to ("... and hand it to me", "... then
    go after them");
  - persons described differently ("the one with the blue coat", "whoever is waving"), categories in the
    singular ("any drink"), places said loosely ("book case", "the counter in the kitchen") or without
    their article;
  - spoken fillers ("uh", "um") and restarts ("could you, uh, could you ...", "..., i mean, ...").
The eval templates make the held-out `operator_*` splits; the training templates, disjoint from them,
make `operator_train` for augmentation (`build.resay`; stage `make_operator`).

The package imports nothing (importing a submodule runs no other code): import from the submodules.
"""

"""Drafting for a lone row (the robot's path): guesses checked in one pass, the model's choices unchanged.

A lone row (the robot's path: batch 1) can go faster, greedy-exact in exact arithmetic: besides `fast_forward`
(voiceplan.llm.decoding), `draft_tokens` (prompt lookup) also feeds a guess of what follows: the tokens that
followed the latest earlier occurrence of the last few tokens in the prompt or the plan so far (a plan mostly copies names from the command, the map and
the retrieved examples' plans). One pass then scores every guessed position; the guesses are kept as long as
each is the (grammar-masked) argmax of the position before it, and the cache is cut back to the last kept
token. A pass of a few more tokens costs about what a pass of one does at batch 1 (the weights are read once).
A lone row may also bring a `hint`: a whole plan guessed by a cheap planner (the rule parser on the robot's
path, `decoding.draft_plan`), as tokens. Its first tokens (as many as the grammar takes, up to `hint_tokens`)
go into the prompt's own pass, so a plan the model agrees with is checked there, in one pass with the prompt;
after a miss the drafts follow the hint again where the plan so far meets it, else prompt lookup. Without a
hint the prompt's pass carries the tokens the grammar forces at the start. Either way the tokens are the
model's own choices: a guess only decides how many positions one pass scores.

Why its own module: only a lone row drafts (the robot's path, the benchmark); training's dev evaluation
plans in batches and never does, so the code that trains (the `train` stage's stamp) leaves this out. The
planner factory (voiceplan.planners.llm.factory) picks this decoder when the decoding drafts.
"""
from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Any

import torch

from voiceplan.llm.decoding import Decoder, Generation, Timings


def _grammar_cut(guess: list[int], constraint: Any) -> list[int]:
    """A lone row's guessed tokens up to the first one its grammar would refuse (all of them without one)."""
    return guess[:constraint.valid_prefix(0, guess)] if constraint is not None else guess


@dataclass
class DraftingDecoder(Decoder):
    """A Decoder whose lone rows draft (see the module doc); batches of several rows decode as Decoder's."""

    draft_tokens: int = 0                # batch 1: tokens guessed by prompt lookup and checked in one pass (0: off)
    draft_ngram: int = 3                 # the longest tail matched to find the guess (shorter ones after)
    hint_tokens: int = 96                # batch 1: the most tokens of a hinted plan checked in one pass

    def lookahead(self) -> int:
        return self.draft_tokens

    def _opening(self, hint: list[int], constraint: Any) -> list[int]:
        """What the prompt's own pass also checks: the hint's first tokens as far as the grammar takes them,
        else the tokens the grammar forces at the start."""
        guess = _grammar_cut(hint[:self.hint_tokens], constraint)
        return guess or (constraint.forced(0)[:self.hint_tokens] if constraint is not None else [])

    def _decode_drafting(self, prompt: list[int], logits: torch.Tensor, cache: Any, mask: torch.Tensor,
                         last_pos: torch.Tensor, constraint: Any, t: Timings, draft: list[int],
                         hint: list[int]) -> Generation:
        """Greedy decoding of a lone row with drafts (see the module doc).

        Each pass feeds what is chosen but not yet cached (`pending`: a token and what the grammar forces after
        it) and then the draft; `logits` holds a row for the position after `pending` and one after each drafted
        token (the first `logits`: the prompt's pass, which carried `draft`). The same choices as without drafts,
        and at most `max_new_tokens` of them (as the batch loop)."""
        dev = self.device
        generated: list[int] = []
        choices = 0
        while True:
            taken, pending, stopped, made = self._check_draft(logits, draft, constraint, t,
                                                              self.max_new_tokens - choices)
            choices += made
            generated.extend(taken + pending)
            t.decode_tokens += len(taken) + len(pending) + int(stopped)
            if len(taken) < len(draft):        # the guesses after the first miss leave the cache
                cut = len(draft) - len(taken)
                cache.crop(-cut)
                mask = mask[:, :mask.shape[1] - cut]
            last_pos = last_pos + len(taken)
            if stopped or choices >= self.max_new_tokens:
                return Generation(generated, "", stopped)
            draft = self._follow_hint(hint, generated, constraint) or self._draft(prompt + generated, constraint,
                                                                                  self.draft_tokens)
            feed = pending + draft
            step_ids = torch.tensor([feed], device=dev)
            mask = torch.cat([mask, torch.ones((1, len(feed)), dtype=mask.dtype, device=dev)], dim=1)
            step_pos = last_pos[:, None] + torch.arange(1, len(feed) + 1, device=dev)
            last_pos = step_pos[:, -1] - len(draft)
            logits = self._forward(step_ids, mask, step_pos, cache, keep=len(draft) + 1).logits[0].float()
            t.decode_steps += 1

    def _check_draft(self, logits: torch.Tensor, draft: list[int], constraint: Any, t: Timings,
                     budget: int) -> tuple[list[int], list[int], bool, int]:
        """Walk the positions one pass scored: the drafted tokens the model's own choices confirmed, the first
        choice (with what the grammar forces after it) that is not in the cache, whether the row stopped, and
        how many choices were made (at most `budget`)."""
        taken: list[int] = []
        made = 0
        while True:
            j = len(taken)                     # logits row j follows the first j drafted tokens
            row_logits = logits[j:j + 1]
            if constraint is not None:
                g = time.perf_counter()
                constraint.mask(row_logits, [0])
                t.grammar_s += time.perf_counter() - g
            tok = int(row_logits.argmax(dim=-1))
            made += 1
            if tok in self.stop_ids:
                return taken, [], True, made
            seq, more = self._choose(constraint, 0, tok, t, self.fast_forward)
            if not more:                           # the plan is complete: nothing but the end may follow
                return taken, seq, True, made
            if made >= budget or draft[j:j + len(seq)] != seq:
                return taken, seq, False, made
            taken.extend(seq)

    def _follow_hint(self, hint: list[int], generated: list[int], constraint: Any) -> list[int]:
        """The hint's continuation where the plan so far meets it: after the hint's occurrence of the plan's
        last n tokens (n = draft_ngram down to 1) nearest to the plan's own length, up to `hint_tokens`, cut
        where the grammar would refuse it; [] when the plan has left the hint."""
        if not hint or not generated:
            return []
        here = len(generated)
        for n in range(min(self.draft_ngram, here), 0, -1):
            tail = generated[-n:]
            ends = [i + n for i in range(len(hint) - n) if hint[i:i + n] == tail]
            if ends:
                end = min(ends, key=lambda e: (abs(e - here), e))
                return _grammar_cut(hint[end:end + self.hint_tokens], constraint)
        return []

    def _draft(self, context: list[int], constraint: Any, limit: int) -> list[int]:
        """Prompt lookup: the tokens after the latest earlier occurrence of the context's last n tokens
        (n = draft_ngram down to 1), cut where the grammar would refuse them."""
        if limit <= 0:
            return []
        for n in range(min(self.draft_ngram, len(context) - 1), 0, -1):
            tail = context[-n:]
            for start in range(len(context) - n - 1, -1, -1):
                if context[start:start + n] == tail:
                    guess = _grammar_cut(context[start + n:start + n + limit], constraint)
                    if guess:
                        return guess
                    break
        return []

"""Batched greedy generation with a shared prompt prefix computed once.

Why our own loop rather than `model.generate`: every prompt of an arena starts with the same system text
(about 370 of 860 tokens with SmolLM2), and on a CPU reading the prompt dominates planning. The prefix's KV
cache is computed once (batch 1), kept, and copied to each batch; each prompt's own part goes after it with
its padding *between* the prefix and the suffix, masked out, and explicit position ids, so every row sees
exactly the positions it would see alone. Decoding is greedy, stops a row at the end of its plan (the
template's end-of-turn / eos) and the batch when every row has stopped. A grammar (one llguidance matcher per
row, voiceplan.llm.grammar) masks the logits before the argmax.

A lone row (the robot's path: batch 1) can go faster: `fast_forward` feeds the tokens the grammar forces in
the same pass as the token chosen; drafting (guesses checked in one pass) is voiceplan.llm.drafting's
DraftingDecoder, which the robot's path and the benchmark use and training's dev evaluation never runs.
The KV cache's layers grow into spare room (`growing`) rather than by concatenation.
"""
from __future__ import annotations

import copy
import functools
import time
from collections import OrderedDict
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

import torch


@dataclass
class Generation:
    """One row's answer: the new token ids (stop token excluded), their text, and whether it stopped."""

    token_ids: list[int]
    text: str
    stopped: bool


@dataclass
class Timings:
    """Where a batch's time went (for the benchmark)."""

    prefill_s: float = 0.0
    decode_s: float = 0.0
    grammar_s: float = 0.0
    prefill_tokens: int = 0
    decode_tokens: int = 0
    decode_steps: int = 0
    prefix_reused: int = 0   # prompt tokens served from the prefix cache

    def add(self, other: "Timings") -> None:
        for name in self.__dataclass_fields__:
            setattr(self, name, getattr(self, name) + getattr(other, name))


@functools.cache
def _growing_layer_class() -> type:
    """transformers' DynamicLayer with room to grow (built on first use: transformers loads lazily).

    DynamicLayer appends with `torch.cat`, which copies the whole cache of every layer on every decode step (at
    batch 16 and 850 cached tokens 0.17 ms a tensor, 10 ms a step over 30 layers' keys and values, measured
    2026-12-21). This one writes the new positions into a buffer with spare room and hands out views of it;
    where the base class replaced the tensors (a batch's rows selected or repeated) the next write
    reallocates. `crop` keeps the view (the next write overwrites the cropped positions)."""
    from transformers.cache_utils import DynamicLayer

    class GrowingLayer(DynamicLayer):
        room = 256

        def update(self, key_states: torch.Tensor, value_states: torch.Tensor, *args: Any,
                   **kwargs: Any) -> tuple[torch.Tensor, torch.Tensor]:
            if not self.is_initialized:
                self.lazy_initialization(key_states, value_states)
            have, n = self.get_seq_length(), key_states.shape[-2]
            kbuf = getattr(self, "_kbuf", None)
            fits = (kbuf is not None and self.keys.numel() and self.keys.data_ptr() == kbuf.data_ptr()
                    and kbuf.shape[0] == key_states.shape[0] and have + n <= kbuf.shape[-2])
            if not fits:
                b, h, _, d = key_states.shape
                size = have + n + self.room
                self._kbuf = key_states.new_empty((b, h, size, d))
                self._vbuf = value_states.new_empty((b, h, size, value_states.shape[-1]))
                if have:
                    self._kbuf[:, :, :have] = self.keys
                    self._vbuf[:, :, :have] = self.values
            self._kbuf[:, :, have:have + n] = key_states
            self._vbuf[:, :, have:have + n] = value_states
            self.keys, self.values = self._kbuf[:, :, :have + n], self._vbuf[:, :, :have + n]
            return self.keys, self.values

    return GrowingLayer


def growing(cache: Any, room: int) -> Any:
    """`cache` (a DynamicCache) with its plain layers turned into growing ones (same keys and values)."""
    from transformers.cache_utils import DynamicLayer

    cls = _growing_layer_class()
    for i, layer in enumerate(cache.layers):
        if type(layer) is DynamicLayer:
            grown = cls.__new__(cls)
            grown.__dict__.update(layer.__dict__)
            grown.room = room
            cache.layers[i] = grown
    return cache


def common_prefix(rows: Sequence[Sequence[int]]) -> int:
    """Length of the longest token prefix all rows share."""
    if not rows:
        return 0
    first = rows[0]
    n = min(len(r) for r in rows)
    for i in range(n):
        t = first[i]
        if any(r[i] != t for r in rows):
            return i
    return n


@dataclass
class Decoder:
    """Greedy batched decoding for one loaded model (see the module doc)."""

    model: Any
    tokenizer: Any
    stop_ids: frozenset[int]
    max_new_tokens: int = 192
    prefix_cache: bool = True
    fast_forward: bool = False           # feed grammar-forced tokens in one pass (batch 1: the robot's path)
    min_prefix: int = 16                 # shorter shared prefixes are not worth a cache
    growing_cache: bool = True           # write new positions into spare room instead of concatenating
    _prefixes: "OrderedDict[tuple[int, ...], Any]" = field(default_factory=OrderedDict, repr=False)
    timings: Timings = field(default_factory=Timings, repr=False)
    calls: list[tuple[int, float]] = field(default_factory=list, repr=False)  # (rows, seconds) per batch

    @property
    def device(self) -> torch.device:
        return next(self.model.parameters()).device

    def _forward(self, ids: torch.Tensor, mask: torch.Tensor, positions: torch.Tensor, cache: Any,
                 keep: int = 1) -> Any:
        """The logits of each row's last `keep` positions.

        `logits_to_keep=1` slices the last position as a strided 3-D view, which `torch.matmul` cannot fold into
        one GEMM, so every multi-token pass of a single row (its prompt, a fast-forwarded run of forced tokens)
        copied the 49,152 x 576 tied LM head into a batched GEMM (90 ms a pass, measured at batch 1); an index
        tensor keeps one contiguous row and the head runs as one GEMM."""
        last = torch.arange(ids.shape[1] - keep, ids.shape[1], device=ids.device)
        return self.model(input_ids=ids, attention_mask=mask, position_ids=positions,
                          cache=cache, use_cache=True, logits_to_keep=last)

    def _prefix_kv(self, prefix: tuple[int, ...]) -> Any:
        """The KV cache of `prefix` at batch 1, computed once and kept (a few per decoder)."""
        if prefix in self._prefixes:
            self._prefixes.move_to_end(prefix)
            return self._prefixes[prefix]
        from transformers import DynamicCache

        ids = torch.tensor([prefix], device=self.device)
        cache = DynamicCache(config=self.model.config)
        self.model(input_ids=ids, cache=cache, use_cache=True, logits_to_keep=1)
        self._prefixes[prefix] = cache
        while len(self._prefixes) > 4:
            self._prefixes.popitem(last=False)
        return cache

    def generate(self, prompts: Sequence[Sequence[int]], grammar: Any = None,
                 shared_prefix: Sequence[int] | None = None,
                 hint: Sequence[int] | None = None) -> list[Generation]:
        """Greedy answers to `prompts` (token ids), as one batch. The prefix reused is the longer of
        `shared_prefix` (when every prompt starts with it) and what all prompts of the batch share.
        `grammar` (voiceplan.llm.grammar.Grammar) constrains every row; rows leave the batch when done.
        `hint`: a guessed answer's tokens, used by a lone drafting row only (see the module doc).
        On the CPU the attention is voiceplan.llm.attention's while it runs (a decode step's one query)."""
        from voiceplan.llm.attention import decoding_attention

        with decoding_attention(self.model), torch.inference_mode():
            return self._generate(prompts, grammar, shared_prefix, list(hint or []))

    def _generate(self, prompts: Sequence[Sequence[int]], grammar: Any,
                  shared_prefix: Sequence[int] | None, hint: list[int]) -> list[Generation]:
        from transformers import DynamicCache

        start = time.perf_counter()
        b = len(prompts)
        drafting = b == 1 and self.lookahead() > 0
        constraint = grammar.start(b) if grammar is not None else None
        opening = self._opening(hint, constraint) if drafting else []   # checked in the prompt's own pass
        p = self._prefix_length(prompts, shared_prefix)
        pad = self.tokenizer.pad_token_id if self.tokenizer.pad_token_id is not None else min(self.stop_ids)
        suffixes = [list(x[p:]) + opening for x in prompts]
        width = max(len(s) for s in suffixes)
        ids = torch.full((b, width), pad, dtype=torch.long)
        mask = torch.zeros((b, p + width), dtype=torch.long)
        mask[:, :p] = 1
        positions = torch.ones((b, width), dtype=torch.long)
        for i, s in enumerate(suffixes):
            ids[i, width - len(s):] = torch.tensor(s)
            mask[i, p + width - len(s):] = 1
            positions[i, width - len(s):] = torch.arange(p, p + len(s))
        dev = self.device
        ids, mask, positions = ids.to(dev), mask.to(dev), positions.to(dev)
        if p:
            cache = copy.deepcopy(self._prefix_kv(tuple(prompts[0][:p])))
            if b > 1:
                cache.batch_repeat_interleave(b)
        else:
            cache = DynamicCache(config=self.model.config)
        if self.growing_cache:
            cache = growing(cache, self.max_new_tokens + self.lookahead() + 1)
        if drafting:
            logits = self._forward(ids, mask, positions, cache, keep=len(opening) + 1).logits[0].float()
        else:
            logits = self._forward(ids, mask, positions, cache).logits[:, -1, :].float()
        t = Timings(prefill_tokens=sum(len(s) for s in suffixes), prefix_reused=p * b)
        t.prefill_s = time.perf_counter() - start

        decode_start = time.perf_counter()
        if drafting:
            row = self._decode_drafting(list(prompts[0]), logits, cache, mask, positions[:, -1] - len(opening),
                                        constraint, t, opening, hint)
            return self._finish([row], t, start, decode_start)
        alive = list(range(b))                   # batch position -> row
        last_pos = positions[:, -1]
        generated: list[list[int]] = [[] for _ in range(b)]
        stopped = [False] * b
        for step in range(self.max_new_tokens):
            if constraint is not None:
                g = time.perf_counter()
                constraint.mask(logits, alive)
                t.grammar_s += time.perf_counter() - g
            chosen = logits.argmax(dim=-1).tolist()
            feed: list[list[int]] = []
            keep: list[int] = []
            for k, (row, tok) in enumerate(zip(alive, chosen)):
                if tok in self.stop_ids:
                    stopped[row] = True
                    continue
                tokens, more = self._choose(constraint, row, tok, t, self.fast_forward and len(alive) == 1)
                generated[row].extend(tokens)
                if not more:                # the plan is complete: nothing but the end may follow
                    stopped[row] = True
                    continue
                keep.append(k)
                feed.append(tokens)
            t.decode_tokens += sum(len(f) for f in feed) + sum(1 for row in alive if stopped[row])
            if not keep or step == self.max_new_tokens - 1:
                break
            if len(keep) < len(alive):          # finished rows leave the batch (and its KV cache)
                index = torch.tensor(keep, device=dev)
                cache.batch_select_indices(index)
                mask, last_pos = mask[index], last_pos[index]
                alive = [alive[k] for k in keep]
            n = max(len(f) for f in feed)        # > 1 only for a fast-forwarded single row
            step_ids = torch.tensor(feed, device=dev)
            mask = torch.cat([mask, torch.ones((len(alive), n), dtype=mask.dtype, device=dev)], dim=1)
            step_pos = last_pos[:, None] + torch.arange(1, n + 1, device=dev)
            last_pos = step_pos[:, -1]
            logits = self._forward(step_ids, mask, step_pos, cache).logits[:, -1, :].float()
            t.decode_steps += 1
        return self._finish([Generation(row, "", stopped[i]) for i, row in enumerate(generated)], t, start,
                            decode_start)

    def _finish(self, rows: list[Generation], t: Timings, start: float, decode_start: float) -> list[Generation]:
        """Decode the rows' text and book the batch's timings."""
        t.decode_s = time.perf_counter() - decode_start
        self.timings.add(t)
        self.calls.append((len(rows), time.perf_counter() - start))
        for g in rows:
            g.text = self.tokenizer.decode(g.token_ids, skip_special_tokens=True)
        return rows

    # --- a lone row's drafts: voiceplan.llm.drafting.DraftingDecoder ----------------------------------------
    def lookahead(self) -> int:
        """How many guessed tokens a lone row's pass may carry (0: this decoder does not draft)."""
        return 0

    def _opening(self, hint: list[int], constraint: Any) -> list[int]:
        raise NotImplementedError("drafting is voiceplan.llm.drafting.DraftingDecoder's")

    def _decode_drafting(self, prompt: list[int], logits: torch.Tensor, cache: Any, mask: torch.Tensor,
                         last_pos: torch.Tensor, constraint: Any, t: Timings, draft: list[int],
                         hint: list[int]) -> Generation:
        raise NotImplementedError("drafting is voiceplan.llm.drafting.DraftingDecoder's")

    @staticmethod
    def _choose(constraint: Any, row: int, tok: int, t: Timings, forward_forced: bool) -> tuple[list[int], bool]:
        """The tokens one choice adds to `row` (`tok`, then what the grammar forces after it when
        `forward_forced`), and whether the grammar takes more; the one place a choice advances a row's grammar."""
        if constraint is None:
            return [tok], True
        g = time.perf_counter()
        tokens = [tok]
        more = constraint.consume(row, tok)
        if more and forward_forced:
            forced = constraint.forced(row)
            for f in forced:
                more = constraint.consume(row, f)
            tokens.extend(forced)
        t.grammar_s += time.perf_counter() - g
        return tokens, more

    def _prefix_length(self, prompts: Sequence[Sequence[int]], shared_prefix: Sequence[int] | None) -> int:
        if not self.prefix_cache:
            return 0
        shared = 0
        if shared_prefix and common_prefix([list(shared_prefix), *prompts]) == len(shared_prefix):
            shared = len(shared_prefix)          # the planner's own prefix: its cache is kept across batches
        if len(prompts) > 1:
            batch_shared = common_prefix(prompts)  # e.g. one arena map for all: worth its own cache
            if batch_shared - shared >= 64:
                shared = batch_shared
        p = min(shared, min(len(x) for x in prompts) - 1)  # each row keeps >= 1 token of its own
        return p if p >= self.min_prefix else 0


"""Simulated ASR errors: noisy N-best hypotheses of clean commands, at a calibrated word error rate.

Why (paper Sec. IV.B): the planner must survive *simple* recognition errors (one or two wrong words,
"find John at the side table" -> "... at the site table") and refuse *catastrophic* ones (a garbled or
cut-off transcript) with the empty plan. Training and evaluation sets are therefore expanded with
simulated errors, and the evaluation sweeps the word error rate (WER).

How: a hypothesis starts as the clean command and receives edits — a word swapped for a phonetic
neighbour or a word pair (`voiceplan.asr.phonetic`), two words heard as one, a word dropped, a short word
inserted. The number of edits per hypothesis is drawn at the target rate (binomial over its words); the
N-best list is then sorted likeliest (fewest errors) first, and its hypotheses are kept distinct, as a
diverse beam search would give them. Finally the corpus is *calibrated*: errors are added to or removed
from randomly chosen hypotheses until the corpus WER equals the target to the nearest error.

Measured WER: corpus-level, over **all** hypotheses of every example against the clean `command`, with
jiwer on lowercase words without punctuation (`normalise_words`). The first hypothesis alone has a lower
WER (it has the fewest errors; at 0.1 it is nearly always the clean command); `noise_summary` reports it
as `wer_first`. With `first_at_target=True` the first hypothesis is instead calibrated to the target on
its own (a real recogniser's 1-best), the alternatives too, sorted after it. Insertions make WER > 1
possible; a target of 1.0 is met as exactly as any other. Where four distinct hypotheses would need more
errors than the target allows (very low WER on one- or two-word commands), the WER target wins and some
hypotheses repeat. Hypotheses keep the command's case and punctuation; whitespace is normalised.

Regimes: "clean" (WER 0: four copies of the command), "simple" (0 < WER < `catastrophic_wer`),
"catastrophic" (WER >= `catastrophic_wer`, default 1.0: every word garbled; the expected plan becomes
empty, the original is kept in `noise["clean_plan"]`). `catastrophic_examples` adds training examples
whose transcript is garbled or cut off mid-sentence, with empty plans.

Everything is seeded: generators are derived from (seed, WER, example id) by SHA-256, so the output is
byte-identical across runs and machines and independent of hash or set order.
"""
from __future__ import annotations

import bisect
import dataclasses
import functools
import hashlib
import itertools
import math
import random
import unicodedata
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

from rapidfuzz.distance import Levenshtein
from tqdm import tqdm

from voiceplan.asr.phonetic import FUNCTION_WORDS, Candidate, PhoneticLexicon, default_lexicon
from voiceplan.asr.wer import normal_word, word_error_rate
from voiceplan.datasets.example import Example
from voiceplan.limits import default_limits
from voiceplan.plans.schema import Plan
from voiceplan.world.goals import GOALS


def derive_rng(seed: int, *parts: object) -> random.Random:
    """A generator that depends only on the seed and the given parts (stable across runs and Pythons)."""
    digest = hashlib.sha256(repr((int(seed), *parts)).encode("utf-8")).digest()
    return random.Random(int.from_bytes(digest[:8], "big"))


def _check_wer(wer: float) -> float:
    wer = float(wer)
    if not math.isfinite(wer) or wer < 0:
        raise ValueError(f"WER must be a finite number >= 0, got {wer}")
    return wer


# -- one hypothesis under construction ---------------------------------------------------------------
@dataclass(frozen=True)
class _Utterance:
    """A transcript split into whitespace tokens; `word_of[t]` is the word index of token t (-1: punctuation)."""

    tokens: tuple[str, ...]
    word_of: tuple[int, ...]
    ref: tuple[str, ...]
    word_tokens: tuple[int, ...]

    @classmethod
    def of(cls, text: str, max_word_chars: int | None = None) -> _Utterance:
        """The utterance of `text`; with `max_word_chars`, a longer word is a ValueError (checked before any
        phonetic work: the neighbour search costs about the square of a word's length)."""
        if not isinstance(text, str):
            raise ValueError(f"a transcript must be text, got {type(text).__name__}")
        tokens = tuple(text.split())
        if max_word_chars is not None:
            longest = max(map(len, tokens), default=0)
            if longest > max_word_chars:
                raise ValueError(f"a word of {longest} characters, over the limit of {max_word_chars} "
                                 "(max_word_chars in conf/limits)")
        word_of: list[int] = []
        ref: list[str] = []
        word_tokens: list[int] = []
        for t, tok in enumerate(tokens):
            w = normal_word(tok)
            if w:
                word_of.append(len(ref))
                ref.append(w)
                word_tokens.append(t)
            else:
                word_of.append(-1)
        if not ref:
            raise ValueError("empty transcript: there are no words to corrupt")
        return cls(tokens, tuple(word_of), tuple(ref), tuple(word_tokens))


@functools.lru_cache(maxsize=65536)
def _split_punct(token: str) -> tuple[str, str, str]:
    start, end = 0, len(token)
    while start < end and unicodedata.category(token[start]).startswith("P"):
        start += 1
    while end > start and unicodedata.category(token[end - 1]).startswith("P"):
        end -= 1
    return token[:start], token[start:end], token[end:]


@functools.lru_cache(maxsize=65536)
def _dress(token: str, words: tuple[str, ...], last_token: str | None = None) -> tuple[str, ...]:
    """Replacement words in the clothes of the token they replace: its case and its punctuation."""
    lead, core, _ = _split_punct(token)
    trail = _split_punct(last_token if last_token is not None else token)[2]
    out = list(words)
    if len(core) > 1 and core.isupper():
        out = [w.upper() for w in out]
    elif core[:1].isupper():
        out[0] = out[0][:1].upper() + out[0][1:]
    out[0] = lead + out[0]
    out[-1] = out[-1] + trail
    return tuple(out)


class _Draft:
    """A hypothesis: the clean utterance plus edits, with its text and its errors against `reference`.

    `ops[j]` edits word j: ("sub", words) | ("del", ()) | ("merge", words) — a merge also marks word j+1
    as ("cont", ()). `inserts[g]` is a word inserted before word g (g == n: at the end).
    """

    __slots__ = ("utt", "reference", "frozen", "ops", "inserts", "text", "norm", "errors")

    def __init__(self, utt: _Utterance, reference: tuple[str, ...] | None = None,
                 frozen: frozenset[int] = frozenset()) -> None:
        self.utt = utt
        self.reference = reference if reference is not None else utt.ref
        self.frozen = frozen  # word indices no edit may touch
        self.ops: dict[int, tuple[str, tuple[str, ...]]] = {}
        self.inserts: dict[int, str] = {}
        self.refresh()

    def snapshot(self) -> tuple[dict[int, tuple[str, tuple[str, ...]]], dict[int, str]]:
        return dict(self.ops), dict(self.inserts)

    def restore(self, snap: tuple[dict[int, tuple[str, tuple[str, ...]]], dict[int, str]]) -> None:
        self.ops, self.inserts = dict(snap[0]), dict(snap[1])
        self.refresh()

    @property
    def n_edits(self) -> int:
        return sum(1 for kind, _ in self.ops.values() if kind != "cont") + len(self.inserts)

    def out_len(self) -> int:
        """Words in the hypothesis, from the edits alone (valid before `refresh`)."""
        n = len(self.utt.ref) + len(self.inserts)
        for kind, words in self.ops.values():
            n += len(words) - 1 if kind in ("sub", "merge") else -1
        return n

    def refresh(self) -> None:
        utt, out, norm = self.utt, [], []
        for t, tok in enumerate(utt.tokens):
            j = utt.word_of[t]
            if j < 0:
                out.append(tok)
                continue
            if j in self.inserts:
                out.append(self.inserts[j])
                norm.append(self.inserts[j])
            op = self.ops.get(j)
            if op is None:
                out.append(tok)
                norm.append(utt.ref[j])
            elif op[0] in ("sub", "merge"):
                last = utt.tokens[utt.word_tokens[j + 1]] if op[0] == "merge" else None
                out.extend(_dress(tok, op[1], last))
                norm.extend(normal_word(w) for w in op[1])
        n = len(utt.ref)
        if n in self.inserts:
            out.append(self.inserts[n])
            norm.append(self.inserts[n])
        self.text = " ".join(out)
        self.norm = tuple(norm)
        self.errors = Levenshtein.distance(self.reference, self.norm)


def _binomial(n: int, p: float, rng: random.Random) -> int:
    return sum(1 for _ in range(n) if rng.random() < p)


def _distinct(draft: _Draft, group: Sequence[_Draft]) -> bool:
    return all(other is draft or other.norm != draft.norm for other in group)


@dataclass(frozen=True)
class NoisyNBest:
    """The N-best list of one transcript, likeliest first, with each hypothesis's word errors."""

    hypotheses: list[str]
    errors: list[int]
    reference_words: int
    info: dict[str, Any] = field(default_factory=dict)

    @property
    def wer(self) -> float:
        return sum(self.errors) / (self.reference_words * len(self.errors))


def _finish(drafts: Sequence[_Draft], info: dict[str, Any] | None = None, keep_first: bool = False) -> NoisyNBest:
    """Fewest errors first (stable: ties keep their draw order); with keep_first, only the
    alternatives after the 1-best are sorted."""
    head = list(drafts[:1]) if keep_first else []
    ordered = head + sorted(drafts[len(head):], key=lambda d: d.errors)
    return NoisyNBest([d.text for d in ordered], [d.errors for d in ordered], len(drafts[0].reference), info or {})


# -- the noise model ---------------------------------------------------------------------------------
@dataclass(frozen=True)
class NoiseModel:
    """An ASR error simulator. Weights say how often each kind of edit is drawn (relative).

    distance_scale and frequency_weight shape the choice among phonetic neighbours:
    P(candidate) ∝ exp(-distance_scale · phoneme_distance) · count^frequency_weight, i.e. nearer
    and more frequent words are likelier (what a recogniser's acoustic and language models favour).
    """

    seed: int = 0
    sub_weight: float = 0.7        # swap a word for a phonetic neighbour (or a word pair: a split)
    del_weight: float = 0.15       # drop a word (short words more often)
    ins_weight: float = 0.1        # insert a short function word
    merge_weight: float = 0.05     # hear two adjacent words as one
    distance_scale: float = 2.0
    frequency_weight: float = 0.2
    n_neighbours: int = 10
    vocabulary_size: int = 20000
    split_penalty: float = 1.0     # extra phoneme distance charged to a split or merge
    n_hypotheses: int = 4
    catastrophic_wer: float = 1.0  # targets at or above this are garbled, with an empty expected plan
    cutoff_share: float = 0.5      # share of catastrophic training examples that are cut off (rest garbled)
    cutoff_keep: float = 0.6       # a cut-off transcript keeps at most this share of the words
    cutoff_wer: float = 0.1        # simple errors in the words a cut-off transcript kept
    extra_vocabulary: tuple[str, ...] = ()  # domain words a neighbour may be (e.g. arena names)
    # False: the first hypothesis is the one with the fewest errors (at WER 0.1 it is almost always
    # clean). True: the first is a 1-best at the target WER on its own, as a real recogniser's is.
    first_at_target: bool = False
    # the longest word (whitespace token) corrupted: a longer one is a ValueError before any phonetic work
    max_word_chars: int = field(default_factory=lambda: default_limits().max_word_chars)
    _cum_weights: dict[tuple[str, ...], list[float]] = field(
        default_factory=dict, init=False, repr=False, compare=False, hash=False)
    _lexicon: dict[str, PhoneticLexicon] = field(
        default_factory=dict, init=False, repr=False, compare=False, hash=False)

    def __post_init__(self) -> None:
        weights = (self.sub_weight, self.del_weight, self.ins_weight, self.merge_weight)
        if min(weights) < 0 or self.sub_weight + self.merge_weight <= 0:
            raise ValueError("edit weights must be >= 0, with sub_weight or merge_weight > 0")
        if self.n_hypotheses < 1:
            raise ValueError("n_hypotheses must be >= 1")
        if not 0 <= self.cutoff_share <= 1 or not 0 < self.cutoff_keep < 1:
            raise ValueError("cutoff_share must be in [0, 1] and cutoff_keep in (0, 1)")
        if self.max_word_chars < 1:
            raise ValueError("max_word_chars must be >= 1")

    @property
    def lexicon(self) -> PhoneticLexicon:
        """The shared phonetic lexicon for this model's vocabulary settings (built on first use)."""
        lex = self._lexicon.get("lexicon")
        if lex is None:
            lex = self._lexicon["lexicon"] = default_lexicon(
                self.vocabulary_size, self.n_neighbours, tuple(self.extra_vocabulary),
                self.split_penalty, self.split_penalty)
        return lex

    def _utterance(self, text: str) -> _Utterance:
        """`text` split for editing, its words within `max_word_chars`: every public entry goes through here,
        so the work per word is bounded and a corpus costs time linear in its words."""
        return _Utterance.of(text, self.max_word_chars)

    def regime(self, wer: float) -> str:
        wer = _check_wer(wer)
        return "clean" if wer == 0 else "catastrophic" if wer >= self.catastrophic_wer else "simple"

    # -- single edits ---------------------------------------------------------------------------
    def _pick(self, cands: Sequence[Candidate], rng: random.Random, key: tuple[str, ...] | None = None) -> Candidate:
        """A candidate with P ∝ exp(-distance_scale·distance)·count^frequency_weight; `key` names a
        candidate list that never changes (e.g. ("sub", word)) so its weights are computed once."""
        cum = self._cum_weights.get(key) if key is not None else None
        if cum is None:
            cum = list(itertools.accumulate(
                math.exp(-self.distance_scale * c.distance + self.frequency_weight * c.log_frequency) for c in cands))
            if key is not None:
                self._cum_weights[key] = cum
        return rng.choices(cands, cum_weights=cum)[0]

    def _insert_word(self, rng: random.Random) -> str:
        """A short function word, by corpus frequency (what a recogniser hallucinates out of noise)."""
        cum = self._cum_weights.get(("insert",))
        if cum is None:
            lex = self.lexicon
            cum = self._cum_weights[("insert",)] = list(itertools.accumulate(
                math.exp(self.frequency_weight * lex.log_frequency(w)) for w in FUNCTION_WORDS))
        return rng.choices(FUNCTION_WORDS, cum_weights=cum)[0]

    def _apply(self, kind: str, d: _Draft, free: list[int], rng: random.Random) -> bool:
        utt, lex = d.utt, self.lexicon
        if kind == "sub":
            for j in rng.sample(free, min(3, len(free))):
                cands = lex.substitutes(utt.ref[j])
                if cands:
                    d.ops[j] = ("sub", self._pick(cands, rng, ("sub", utt.ref[j])).words)
                    return True
            return False
        if kind == "del":
            j = rng.choices(free, weights=[1.0 / len(utt.ref[j]) for j in free])[0]
            d.ops[j] = ("del", ())
            return True
        if kind == "merge":
            free_set = set(free)
            pairs = [j for j in free if j + 1 in free_set]
            for j in rng.sample(pairs, min(3, len(pairs))):
                cands = lex.merges(utt.ref[j], utt.ref[j + 1])
                if cands:
                    d.ops[j] = ("merge", self._pick(cands, rng, ("merge", utt.ref[j], utt.ref[j + 1])).words)
                    d.ops[j + 1] = ("cont", ())
                    return True
            return False
        n = len(utt.ref)
        gaps = [g for g in range(n + 1) if g not in d.inserts and not (g == n and n - 1 in d.frozen)]
        if not gaps:
            return False
        d.inserts[rng.choice(gaps)] = self._insert_word(rng)
        return True

    def _add_edit(self, d: _Draft, rng: random.Random, garble: bool = False, refresh: bool = True) -> bool:
        """One more edit on `d` (garble: positions first, insertions only once every word is edited).
        With refresh=False the caller refreshes `d` (its text and errors) once after a batch of edits."""
        n = len(d.utt.ref)
        free = [j for j in range(n) if j not in d.ops and j not in d.frozen]
        kinds: list[tuple[str, float]] = []
        if free:
            kinds.append(("sub", self.sub_weight))
            if d.out_len() > 1:
                kinds.append(("del", self.del_weight))
            if len(free) > 1:
                kinds.append(("merge", self.merge_weight))
        if not (garble and free):
            kinds.append(("ins", self.ins_weight))
        kinds = [(k, w) for k, w in kinds if w > 0]
        while kinds:
            kind = rng.choices([k for k, _ in kinds], weights=[w for _, w in kinds])[0]
            if self._apply(kind, d, free, rng):
                if refresh:
                    d.refresh()
                return True
            kinds = [(k, w) for k, w in kinds if k != kind]
        return False

    def _remove_edit(self, d: _Draft, rng: random.Random, garble: bool = False) -> bool:
        """Undo one edit of `d` (garble: drop an insertion or shorten a split before restoring a word)."""
        inserts = sorted(d.inserts)
        edits = sorted(j for j, (kind, _) in d.ops.items() if kind != "cont")
        splits = [j for j in edits if d.ops[j][0] == "sub" and len(d.ops[j][1]) > 1]
        if garble and inserts:
            del d.inserts[rng.choice(inserts)]
        elif garble and splits:
            j = rng.choice(splits)
            singles = self.lexicon.neighbours(d.utt.ref[j])
            if not singles:
                return False
            d.ops[j] = ("sub", self._pick(singles, rng, ("single", d.utt.ref[j])).words)
        else:
            options = [("ins", g) for g in inserts] + [("op", j) for j in edits]
            if not options:
                return False
            what, where = rng.choice(options)
            if what == "ins":
                del d.inserts[where]
            else:
                if d.ops.pop(where)[0] == "merge":
                    d.ops.pop(where + 1, None)
        d.refresh()
        return True

    # -- N-best lists ---------------------------------------------------------------------------
    def _simple_group(self, utt: _Utterance, wer: float, rng: random.Random, n_hyp: int,
                      reference: tuple[str, ...] | None = None, frozen: frozenset[int] = frozenset()) -> list[_Draft]:
        drafts: list[_Draft] = []
        for _ in range(n_hyp):
            d = _Draft(utt, reference, frozen)
            for _ in range(_binomial(len(utt.ref), min(wer, 1.0), rng)):
                if not self._add_edit(d, rng):
                    break
            drafts.append(d)
        if wer > 0:
            self._make_distinct(drafts, rng)
        return drafts

    def _make_distinct(self, drafts: list[_Draft], rng: random.Random, garble: bool = False) -> None:
        """A diverse N-best list: no two hypotheses alike. A repeat first has one of its edits drawn
        anew (same error count), then, failing that, gets one more edit; a few tries each."""
        for i, d in enumerate(drafts):
            for attempt in range(8):
                if all(o.norm != d.norm for o in drafts[:i]):
                    break
                if d.n_edits and (garble or attempt < 4):
                    snap = d.snapshot()
                    self._remove_edit(d, rng)
                    if not self._add_edit(d, rng, garble):
                        d.restore(snap)
                else:
                    self._add_edit(d, rng, garble)

    def _garble_group(self, utt: _Utterance, wer: float, rng: random.Random, n_hyp: int) -> list[_Draft]:
        drafts: list[_Draft] = []
        target = round(wer * len(utt.ref))
        for _ in range(n_hyp):
            d = _Draft(utt)
            while len(d.ops) < len(utt.ref) and self._add_edit(d, rng, garble=True, refresh=False):
                pass
            d.refresh()
            for _ in range(4 * len(utt.ref) + 8):
                if d.errors == target:
                    break
                changed = self._add_edit(d, rng, True) if d.errors < target else self._remove_edit(d, rng, True)
                if not changed:
                    break
            drafts.append(d)
        self._make_distinct(drafts, rng, garble=True)
        return drafts

    def _group(self, utt: _Utterance, wer: float, rng: random.Random, n_hyp: int) -> list[_Draft]:
        regime = self.regime(wer)
        if regime == "clean":
            return [_Draft(utt) for _ in range(n_hyp)]
        if regime == "catastrophic":
            return self._garble_group(utt, wer, rng, n_hyp)
        return self._simple_group(utt, wer, rng, n_hyp)

    def _calibrate(self, flat: Sequence[tuple[list[_Draft], _Draft]], wer: float, rng: random.Random,
                   garble: bool) -> tuple[int, int]:
        """Add or remove errors on random hypotheses (each given with its N-best list) until they
        have round(wer · words) errors together.

        Hypotheses stay distinct within their N-best list while that is possible; if the target
        cannot be met that way (very low WER on very short commands), the constraint is dropped.
        Returns (errors, reference words)."""
        if not flat:
            return 0, 0
        cumulative: list[int] = []
        total_words = 0
        for _, d in flat:
            total_words += len(d.reference)
            cumulative.append(total_words)
        goal = round(wer * total_words)
        errors = sum(d.errors for _, d in flat)
        constrained, failures, steps = True, 0, 0
        max_steps = 40 * abs(goal - errors) + 2000
        while errors != goal and steps < max_steps:
            steps += 1
            adding = errors < goal
            for _ in range(100):  # a hypothesis, by length; to remove from, one that has an edit
                group, d = flat[bisect.bisect_right(cumulative, rng.random() * total_words)]
                if adding or d.n_edits:
                    break
            else:
                continue
            snap, before = d.snapshot(), d.errors
            changed = self._add_edit(d, rng, garble) if adding else self._remove_edit(d, rng, garble)
            if changed and constrained and wer > 0 and not _distinct(d, group):
                d.restore(snap)
                changed = False
            if not changed:
                failures += 1
                if failures > 200:
                    constrained = False
                continue
            failures = 0
            errors += d.errors - before
        return errors, total_words

    def noisy_nbest(self, texts: Sequence[str], wer: float, seed: int | None = None,
                    keys: Sequence[str] | None = None, progress: bool = False) -> list[NoisyNBest]:
        """N-best lists for many transcripts at one WER, calibrated together (the core of `noisy_copy`).

        `keys` (default: positions) name the transcripts for seeding, so an example's draws do not
        depend on which other examples are in the corpus; only the final calibration does."""
        wer = _check_wer(wer)
        seed = self.seed if seed is None else seed
        keys = list(keys) if keys is not None else [str(i) for i in range(len(texts))]
        if len(keys) != len(texts):
            raise ValueError("keys and texts differ in length")
        seen: dict[str, int] = {}
        groups: list[list[_Draft]] = []
        for key, text in tqdm(list(zip(keys, texts)), desc=f"ASR noise (WER {wer:g})", disable=not progress,
                              unit="cmd", leave=False):
            try:
                utt = self._utterance(text)
            except ValueError as exc:
                raise ValueError(f"transcript {key!r}: {exc}") from None
            occurrence = seen[key] = seen.get(key, -1) + 1
            groups.append(self._group(utt, wer, derive_rng(seed, f"{wer:.6f}", key, occurrence), self.n_hypotheses))
        regime = self.regime(wer)
        if regime != "clean":
            rng = derive_rng(seed, f"{wer:.6f}", "calibration")
            members = [(g, d) for g in groups for d in g]
            if self.first_at_target:  # the 1-best on its own, then the alternatives, each at the target
                self._calibrate([(g, g[0]) for g in groups], wer, rng, regime == "catastrophic")
                members = [(g, d) for g in groups for d in g[1:]]
            self._calibrate(members, wer, rng, regime == "catastrophic")
        return [_finish(g, {"regime": regime}, keep_first=self.first_at_target) for g in groups]

    def corrupt(self, text: str, wer: float, rng: random.Random) -> str:
        """One noisy transcript: edits drawn at rate `wer` per word (no calibration; garbled at >= 1)."""
        utt = self._utterance(text)
        return self._group(utt, _check_wer(wer), rng, 1)[0].text

    def hypotheses(self, text: str, wer: float, n: int | None = None, seed: int | None = None) -> list[str]:
        """A diverse N-best list of `text`, likeliest first, its WER calibrated to the nearest error."""
        self._utterance(text)  # a clear error for an empty transcript or an over-long word
        n = self.n_hypotheses if n is None else n
        if n < 1:
            raise ValueError("the number of hypotheses must be >= 1")
        model = self if n == self.n_hypotheses else dataclasses.replace(self, n_hypotheses=n)
        return model.noisy_nbest([text], wer, seed)[0].hypotheses

    # -- catastrophic errors --------------------------------------------------------------------
    def _cutoff_group(self, utt: _Utterance, rng: random.Random) -> tuple[list[_Draft], dict[str, Any]]:
        """The microphone cut off mid-sentence: a prefix of the command, ending in a function word or
        in a word heard from the first half of the cut word; then simple errors, N distinct variants."""
        n = len(utt.ref)
        keep = min(rng.randint(1, max(1, int(n * self.cutoff_keep))), max(1, n - 1))
        last = keep - 1
        tokens = list(utt.tokens[: utt.word_tokens[last] + 1])
        if n == 1 or utt.ref[last] not in FUNCTION_WORDS:
            pron = self.lexicon.pronounce(utt.ref[last])
            cands = self.lexicon.nearest_to_phonemes(pron[: max(1, math.ceil(len(pron) / 2))],
                                                     exclude={utt.ref[last]})
            if cands:
                lead, core, _ = _split_punct(tokens[-1])  # the cut word loses its punctuation
                tokens[-1] = _dress(lead + core, self._pick(cands, rng).words)[0]
        prefix = _Utterance.of(" ".join(tokens))
        # The cut word stays: an edit there could turn the fragment back into a complete command.
        drafts = self._simple_group(prefix, self.cutoff_wer, rng, self.n_hypotheses, reference=utt.ref,
                                    frozen=frozenset({len(prefix.ref) - 1}))
        self._make_distinct(drafts, rng)  # also where cutoff_wer is 0
        return drafts, {"kind": "cutoff", "kept_words": keep}

    def _catastrophic_group(self, text: str, rng: random.Random) -> tuple[list[_Draft], dict[str, Any]]:
        utt = self._utterance(text)
        if rng.random() < self.cutoff_share:
            return self._cutoff_group(utt, rng)
        return self._garble_group(utt, 1.0, rng, self.n_hypotheses), {"kind": "garble"}

    def catastrophic(self, text: str, rng: random.Random) -> list[str]:
        """N hypotheses of a failed recognition: garbled (WER 1.0) or cut off mid-sentence."""
        drafts, _ = self._catastrophic_group(text, rng)
        return _finish(drafts).hypotheses

    # -- corpora --------------------------------------------------------------------------------
    def noisy_copy(self, examples: Sequence[Example], wer: float, seed: int | None = None,
                   progress: bool = True) -> list[Example]:
        """Copies of `examples` with `hypotheses` (N, likeliest first) and `noise` set, the corpus WER
        calibrated to `wer`. `command` stays the clean reference. In the catastrophic regime the
        expected plan and goals become empty ("please repeat"); the originals go to noise["clean_plan"]
        and noise["clean_goals"]."""
        seed = self.seed if seed is None else seed
        nbests = self.noisy_nbest([ex.command for ex in examples], wer, seed, [ex.id for ex in examples], progress)
        if not examples:
            return []
        corpus = word_error_rate([ex.command for ex, nb in zip(examples, nbests) for _ in nb.hypotheses],
                                 [h for nb in nbests for h in nb.hypotheses])
        regime = self.regime(wer)
        out: list[Example] = []
        for ex, nb in zip(examples, nbests):
            noise: dict[str, Any] = {"wer_target": wer, "regime": regime, "wer_example": round(nb.wer, 6),
                                     "wer_corpus": round(corpus, 6), "seed": seed}
            update: dict[str, Any] = {"hypotheses": nb.hypotheses, "noise": noise}
            if regime == "catastrophic":
                noise.update(kind="garble", clean_plan=ex.plan.to_dict(),
                             clean_goals=GOALS.dump_python(ex.goals, mode="json"))
                update.update(plan=Plan(), goals=[])
            out.append(ex.model_copy(update=update, deep=True))
        return out

    def catastrophic_examples(self, examples: Sequence[Example], n: int, seed: int | None = None) -> list[Example]:
        """`n` training examples whose recognition failed (garbled or cut off), each expecting the empty
        plan: ids suffixed "#catastrophic" ("#catastrophic2", ... when examples are reused), task_type
        "catastrophic", noise regime "catastrophic". Sources are drawn without replacement while they last."""
        if n < 0:
            raise ValueError("n must be >= 0")
        if n and not examples:
            raise ValueError("no examples to draw catastrophic errors from")
        seed = self.seed if seed is None else seed
        rng = derive_rng(seed, "catastrophic-examples")
        picks: list[int] = []
        while len(picks) < n:
            order = list(range(len(examples)))
            rng.shuffle(order)
            picks.extend(order)
        out: list[Example] = []
        for k, idx in enumerate(picks[:n]):
            ex, reuse = examples[idx], k // len(examples)
            drafts, info = self._catastrophic_group(ex.command, derive_rng(seed, "catastrophic", ex.id, reuse))
            nb = _finish(drafts, info)
            noise = {"wer_target": 1.0 if info["kind"] == "garble" else None, "regime": "catastrophic", **info,
                     "wer_example": round(nb.wer, 6), "seed": seed, "source_id": ex.id,
                     "clean_plan": ex.plan.to_dict(), "clean_goals": GOALS.dump_python(ex.goals, mode="json")}
            suffix = "#catastrophic" if reuse == 0 else f"#catastrophic{reuse + 1}"
            out.append(ex.model_copy(update={
                "id": ex.id + suffix, "task_type": "catastrophic", "plan": Plan(), "goals": [],
                "hypotheses": nb.hypotheses, "noise": noise}, deep=True))
        return out


# -- module-level API (default model) ----------------------------------------------------------------
def corrupt(text: str, wer: float, rng: random.Random, model: NoiseModel | None = None) -> str:
    """One noisy transcript of `text` at rate `wer` (see NoiseModel.corrupt)."""
    return (model or NoiseModel()).corrupt(text, wer, rng)


def hypotheses(text: str, wer: float, n: int = 4, seed: int = 0, model: NoiseModel | None = None) -> list[str]:
    """A diverse N-best list of `text` at `wer`, likeliest first (see NoiseModel.hypotheses)."""
    return (model or NoiseModel(seed=seed)).hypotheses(text, wer, n, seed)


def catastrophic(text: str, rng: random.Random, model: NoiseModel | None = None) -> list[str]:
    """Hypotheses of a failed recognition of `text` (see NoiseModel.catastrophic)."""
    return (model or NoiseModel()).catastrophic(text, rng)


def noisy_copy(examples: Sequence[Example], wer: float, seed: int = 0, model: NoiseModel | None = None,
               progress: bool = True) -> list[Example]:
    """Noisy copies of `examples` at corpus WER `wer` (see NoiseModel.noisy_copy)."""
    return (model or NoiseModel(seed=seed)).noisy_copy(examples, wer, seed, progress)


def catastrophic_examples(examples: Sequence[Example], n: int, seed: int = 0,
                          model: NoiseModel | None = None) -> list[Example]:
    """`n` catastrophic training examples with empty plans (see NoiseModel.catastrophic_examples)."""
    return (model or NoiseModel(seed=seed)).catastrophic_examples(examples, n, seed)

"""Batched greedy decoding with a reused prefix gives the tokens one-at-a-time decoding gives, and the
tokens transformers' own greedy `generate` gives."""
from __future__ import annotations

import pytest
import torch

from voiceplan.llm.decoding import Decoder, common_prefix
from voiceplan.llm.drafting import DraftingDecoder
from voiceplan.llm.grammar import grammar_for
from voiceplan.planners.llm.planner import shared_prompt_prefix, stop_ids
from voiceplan.llm.prompt import render_prompt

COMMANDS = [["bring me a cola from the kitchen cabinet"], ["go to the office"],
            ["tell me how many people in the living room are sitting", "tell me how many people are sitting"],
            ["follow Angel"], ["find the biggest fruit on the desk and give it to me"], ["what"]]


def test_common_prefix():
    assert common_prefix([[1, 2, 3], [1, 2, 4], [1, 2]]) == 2
    assert common_prefix([[5], [6]]) == 0 and common_prefix([]) == 0


@pytest.fixture(scope="module")
def prompts(tiny, paper_prompt, arena_map):
    tok = tiny.tokenizer
    return [tok(render_prompt(tok, h, arena_map, paper_prompt), add_special_tokens=False)["input_ids"]
            for h in COMMANDS] + [tok(render_prompt(tok, COMMANDS[0], None, paper_prompt),
                                      add_special_tokens=False)["input_ids"]]


def decoder(tiny, **kw) -> Decoder:
    cls = DraftingDecoder if "draft_tokens" in kw else Decoder
    return cls(tiny.model, tiny.tokenizer, stop_ids=stop_ids(tiny.tokenizer), max_new_tokens=16, **kw)


@pytest.mark.parametrize("gcd", [False, True])
def test_batched_equals_one_at_a_time(tiny, paper_prompt, arena, prompts, gcd):
    grammar = grammar_for(arena, tiny.model, tiny.tokenizer) if gcd else None
    prefix = shared_prompt_prefix(tiny.tokenizer, paper_prompt)
    alone = [decoder(tiny, prefix_cache=False).generate([p], grammar)[0].token_ids for p in prompts]
    together = decoder(tiny).generate(prompts, grammar, prefix)
    assert [g.token_ids for g in together] == alone
    cached = decoder(tiny)
    assert [cached.generate([p], grammar, prefix)[0].token_ids for p in prompts] == alone
    assert cached.timings.prefix_reused == len(prefix) * len(prompts)


def test_same_tokens_as_transformers_generate(tiny, prompts):
    dec = decoder(tiny)
    ours = dec.generate(prompts[:3])
    for p, g in zip(prompts[:3], ours):
        with torch.inference_mode():
            out = tiny.model.generate(torch.tensor([p]), attention_mask=torch.ones(1, len(p), dtype=torch.long),
                                      max_new_tokens=16, do_sample=False, eos_token_id=sorted(dec.stop_ids),
                                      pad_token_id=tiny.tokenizer.pad_token_id)
        new = out[0, len(p):].tolist()
        new = [t for t in new if t not in dec.stop_ids][:len(new)]
        assert g.token_ids == new[:len(g.token_ids)] and len(g.token_ids) == len(new)


def test_fast_forward_keeps_the_grammar(tiny, arena, prompts):
    from jsonschema import Draft202012Validator

    from voiceplan.llm.grammar import plan_schema

    grammar = grammar_for(arena, tiny.model, tiny.tokenizer)
    dec = Decoder(tiny.model, tiny.tokenizer, stop_ids=stop_ids(tiny.tokenizer), max_new_tokens=64, fast_forward=True)
    validator = Draft202012Validator(plan_schema(arena))
    import json

    for p in prompts:
        g = dec.generate([p], grammar)[0]
        if g.stopped:
            assert validator.is_valid(json.loads(g.text))
    assert dec.timings.decode_steps < dec.timings.decode_tokens


def test_lookup_draft_follows_the_latest_earlier_occurrence(tiny):
    dec = decoder(tiny, draft_tokens=3)
    assert dec._draft([7, 1, 2, 3, 9, 1, 2, 5, 6, 1, 2], None, 3) == [5, 6, 1]   # the later "1 2" wins
    assert dec._draft([4, 5, 6, 4], None, 2) == [5, 6]                            # falls back to one token
    assert dec._draft([1, 2, 3], None, 3) == []                                   # nothing seen before
    assert dec._draft([1, 2, 1], None, 0) == []


@pytest.mark.parametrize("gcd", [False, True])
def test_drafts_change_no_token(tiny, arena, prompts, gcd):
    """Prompt-lookup drafts are checked against the model's own choices: the tokens are those of decoding
    without them (fp32, so one pass of several tokens rounds as several passes of one), also where a guess
    fails and the cache is cut back, and the token budget ends a row at the same place."""
    grammar = grammar_for(arena, tiny.model, tiny.tokenizer) if gcd else None
    for budget in (16, 40):
        plain = Decoder(tiny.model, tiny.tokenizer, stop_ids=stop_ids(tiny.tokenizer), max_new_tokens=budget,
                        fast_forward=True)
        drafting = DraftingDecoder(tiny.model, tiny.tokenizer, stop_ids=stop_ids(tiny.tokenizer),
                                   max_new_tokens=budget, fast_forward=True, draft_tokens=6)
        for p in prompts:
            want, got = plain.generate([p], grammar)[0], drafting.generate([p], grammar)[0]
            assert (got.token_ids, got.stopped, got.text) == (want.token_ids, want.stopped, want.text)
        assert drafting.timings.decode_steps <= plain.timings.decode_steps


@pytest.mark.parametrize("gcd", [False, True])
def test_a_hinted_answer_changes_no_token(tiny, arena, prompts, gcd):
    """A hint (a guessed answer) only decides how many positions a pass scores: the right answer, one with a
    token changed half-way, another prompt's answer and nonsense all give the tokens of decoding without one
    (fp32). The right answer, given whole, is checked in the prompt's own pass: no pass after it."""
    grammar = grammar_for(arena, tiny.model, tiny.tokenizer) if gcd else None
    plain = Decoder(tiny.model, tiny.tokenizer, stop_ids=stop_ids(tiny.tokenizer), max_new_tokens=96,
                    fast_forward=True)
    hinted = DraftingDecoder(tiny.model, tiny.tokenizer, stop_ids=stop_ids(tiny.tokenizer), max_new_tokens=96,
                             fast_forward=True, draft_tokens=6)
    answers = [plain.generate([p], grammar)[0] for p in prompts]
    assert any(a.stopped for a in answers) or not gcd
    for k, (p, want) in enumerate(zip(prompts, answers)):
        right = want.token_ids
        changed = right[:len(right) // 2] + [(right[len(right) // 2] + 1) % 1000] + right[len(right) // 2 + 1:]
        for hint in (right, changed, answers[(k + 1) % len(answers)].token_ids, [5, 6, 7, 8] * 5):
            steps = hinted.timings.decode_steps
            got = hinted.generate([p], grammar, hint=hint)[0]
            assert (got.token_ids, got.stopped, got.text) == (want.token_ids, want.stopped, want.text)
            if hint is right and want.stopped:
                assert hinted.timings.decode_steps == steps


def test_drafts_follow_the_hint_where_the_answer_meets_it(tiny):
    dec = decoder(tiny, draft_tokens=3)
    dec.hint_tokens = 4
    hint = [1, 2, 3, 4, 5, 1, 2, 6, 7, 8]
    assert dec._follow_hint(hint, [1, 2], None) == [3, 4, 5, 1]        # "1 2" nearest the answer's length (2)
    assert dec._follow_hint(hint, [9, 9, 9, 9, 9, 1, 2], None) == [6, 7, 8]   # the later "1 2" is nearer
    assert dec._follow_hint(hint, [9, 9, 4], None) == [5, 1, 2, 6]     # one token of the tail is enough
    assert dec._follow_hint(hint, [9, 9], None) == [] and dec._follow_hint([], [1], None) == []
    assert dec._follow_hint(hint, [7, 8], None) == []                  # the hint has nothing after it


def test_growing_cache_holds_what_concatenation_holds():
    """The decoder's cache layers write into spare room instead of concatenating; appends, a crop (drafts cut
    back), rows leaving and a batch repeat leave the same keys and values as transformers' DynamicCache."""
    from transformers import DynamicCache

    from voiceplan.llm.decoding import growing

    gen = torch.Generator().manual_seed(0)
    kv = lambda b, n: (torch.randn(b, 3, n, 8, generator=gen), torch.randn(b, 3, n, 8, generator=gen))  # noqa: E731
    k0, v0 = kv(1, 1)
    plain = DynamicCache(ddp_cache_data=[(k0, v0)])
    grown = growing(DynamicCache(ddp_cache_data=[(k0.clone(), v0.clone())]), room=4)
    steps = [("update", kv(1, 5)), ("repeat", 3), ("update", kv(3, 1)), ("update", kv(3, 2)), ("crop", -2),
             ("update", kv(3, 6)), ("select", torch.tensor([0, 2])), ("update", kv(2, 1))]
    for what, arg in steps:
        for cache in (plain, grown):
            if what == "update":
                k, v = cache.update(arg[0], arg[1], 0)
            elif what == "repeat":
                cache.batch_repeat_interleave(arg)
            elif what == "crop":
                cache.crop(arg)
            else:
                cache.batch_select_indices(arg)
        assert torch.equal(plain.layers[0].keys, grown.layers[0].keys), what
        assert torch.equal(plain.layers[0].values, grown.layers[0].values), what
        assert plain.get_seq_length() == grown.get_seq_length()
    assert type(grown.layers[0]).__name__ == "GrowingLayer"


def test_a_plain_decoder_refuses_to_draft(tiny, paper_prompt):
    """Drafting lives in voiceplan.llm.drafting (training never runs it): a planner asked to draft on the
    plain decoder says so instead of silently decoding without drafts."""
    from voiceplan.planners.llm.planner import LLMPlanner

    with pytest.raises(ValueError, match="drafting decoder"):
        LLMPlanner(None, loaded=tiny, gcd=False, prompt_cfg=paper_prompt, draft_tokens=6)
    planner = LLMPlanner(None, loaded=tiny, gcd=False, prompt_cfg=paper_prompt, draft_tokens=6,
                         decoder_class=DraftingDecoder)
    assert planner.decoder.lookahead() == 6 and Decoder(tiny.model, tiny.tokenizer, frozenset()).lookahead() == 0


def test_training_code_leaves_the_drafting_out():
    """The code that trains (the train stage's stamp) holds the batched decoder, not the robot's drafting."""
    from voiceplan.runner.closure import closure
    from voiceplan.training.fingerprint import TRAINING_ENTRY

    modules = closure([TRAINING_ENTRY])
    assert "voiceplan.llm.decoding" in modules
    assert not modules & {"voiceplan.llm.drafting", "voiceplan.planners.llm.factory", "voiceplan.planners.rule",
                          "voiceplan.bench"}

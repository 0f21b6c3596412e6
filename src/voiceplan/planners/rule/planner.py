"""RulePlanner: the planner of the `rule` family (hypotheses + semantic map -> PlanResult), and its registry
factory `rule_planner`."""
from __future__ import annotations

from collections import OrderedDict
from collections.abc import Mapping, Sequence
from typing import Any

from voiceplan.arenas.model import Arena
from voiceplan.language.vocabulary import vocabulary
from voiceplan.limits import Limits, default_limits
from voiceplan.planners.base import PlanResult, plan_each
from voiceplan.planners.request import refusal
from voiceplan.planners.rule.lexicon import Lexicon, build_lexicon
from voiceplan.planners.rule.mapview import MapError, MapView, read_map
from voiceplan.planners.rule.parser import Frame, Parser, Unparsed, default_grammar, grammar_spec
from voiceplan.planners.rule.frame_to_plan import Knowledge, PlanningError, check_clause_kinds, plan_frame
from voiceplan.plans.schema import Action


class RulePlanner:
    """Parses each hypothesis (likeliest first) with the command grammar; the first one with a complete
    reading that can be planned gives the plan. Otherwise the plan is empty and `reason` says why.

    `arena` gives the words of the competition environment; None (ALFRED) uses only the map's names.
    Options: `max_readings` (readings of one hypothesis tried before giving up, default 64), `limits` (the
    input bounds, voiceplan.planners.request; default conf/limits).
    """

    name = "rule"

    def __init__(self, arena: Arena | None = None, max_readings: int = 64, limits: Limits | None = None,
                 **options: Any) -> None:
        if options:
            raise ValueError(f"unknown option(s) for the rule planner: {', '.join(sorted(options))}")
        if max_readings < 1:
            raise ValueError("max_readings must be at least 1")
        self.arena = arena
        self.max_readings = max_readings
        self.limits = limits or default_limits()
        self.grammar = default_grammar()
        check_clause_kinds(list(self.grammar.clauses))
        self._lexicons: OrderedDict[tuple[Any, ...], Lexicon] = OrderedDict()

    # ------------------------------------------------------------------------------------------------
    def plan(self, hypotheses: list[str], semantic_map: dict[str, Any] | None = None) -> PlanResult:
        """The plan of the first hypothesis that parses fully and can be planned."""
        if isinstance(hypotheses, str):
            hypotheses = [hypotheses]
        why = refusal(hypotheses, semantic_map, self.limits)  # the check every planner shares
        if why is not None:
            return PlanResult(reason=why)
        try:
            view = read_map(semantic_map)
        except MapError as exc:  # not reached after refusal(); kept so read_map's contract stays local
            return PlanResult(reason=str(exc))
        parser, knowledge = self._parser(view), self._knowledge(view)
        reasons: list[str] = []
        for hypothesis in hypotheses:
            _, actions, reason = self._first_plan(parser, knowledge, hypothesis)
            if actions:
                return PlanResult(actions=actions)
            reasons.append(reason)
        if len(reasons) == 1:
            return PlanResult(reason=reasons[0])
        return PlanResult(reason="; ".join(f"hypothesis {i}: {r}" for i, r in enumerate(reasons, 1)))

    def plan_batch(self, items: Sequence[tuple[list[str], Mapping[str, Any] | None]]) -> list[PlanResult]:
        """One parse per command: batching gains a parser nothing."""
        return plan_each(self, items)

    def frame(self, text: str, semantic_map: dict[str, Any] | None = None) -> dict[str, Any] | None:
        """The task frame the plan of `text` comes from (None when there is no plan): for inspection."""
        view = read_map(semantic_map)
        reading, _, _ = self._first_plan(self._parser(view), self._knowledge(view), text)
        return reading.to_dict() if reading else None

    # ------------------------------------------------------------------------------------------------
    @staticmethod
    def _first_plan(parser: Parser, knowledge: Knowledge, text: str) -> tuple[Frame | None, list[Action], str]:
        """The first reading of `text` that can be planned, its plan, else the reason there is none."""
        readings = parser.readings(text)
        if isinstance(readings, Unparsed):
            return None, [], readings.reason
        first_error: str | None = None
        for reading in readings:
            try:
                return reading, plan_frame(reading, knowledge, vocabulary()["dialogue"]), ""
            except PlanningError as exc:
                first_error = first_error or f"{exc} (read as {_describe(reading)})"
        return None, [], first_error or "no reading of the command can be planned"

    def _knowledge(self, view: MapView) -> Knowledge:
        start = None
        if self.arena is None:  # the robot's start is the map's place at distance 0, if any
            start = next((name for name, d in view.distances.items() if d == 0), None)
        return Knowledge(self.arena, view, start)

    def _parser(self, view: MapView) -> Parser:
        key = (tuple(view.rooms), tuple(view.locations), tuple(view.placements), tuple(view.object_names))
        lexicon = self._lexicons.get(key)
        if lexicon is None:
            lexicon = build_lexicon(self.arena, view, vocabulary(), grammar_spec().get("lexicon", {}))
            self._lexicons[key] = lexicon
            if len(self._lexicons) > 32:
                self._lexicons.popitem(last=False)
        else:
            self._lexicons.move_to_end(key)
        return Parser(self.grammar, lexicon, max_readings=self.max_readings)


def _describe(frame: Frame) -> str:
    return " + ".join(c.kind for c in frame.clauses)


__all__ = ["RulePlanner"]


def rule_planner(arena: Arena | None, *, cfg: Any = None, limits: Limits | None = None,
                 **options: Any) -> RulePlanner:
    """The registry's factory. The rule parser reads no pipeline setting (`cfg` is accepted, as every
    factory's is, and unused): its words come from the arena and the map, its bounds from `limits` (default
    conf/limits)."""
    return RulePlanner(arena, limits=limits, **options)

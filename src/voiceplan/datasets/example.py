"""One dataset example: instruction, semantic frame, ground-truth plan, goals and world (docs/data.md)."""
from __future__ import annotations

from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field

from voiceplan.plans.schema import Plan
from voiceplan.world.goals import Goal
from voiceplan.world.state import WorldState

Source = Literal["gpsr", "egpsr", "gpsr2024", "alfred"]


class Example(BaseModel):
    model_config = ConfigDict(extra="forbid")

    id: str
    source: Source
    split: str
    task_type: str
    command: str
    frame: dict[str, Any]
    plan: Plan
    goals: list[Goal]
    world: WorldState
    map: dict[str, Any]
    # Filled by the ASR noise stage: four hypotheses (likeliest first) and the noise regime.
    hypotheses: list[str] | None = None
    noise: dict[str, Any] | None = Field(default=None)
    # Filled by the make_operator stage: which generated example this re-says, and with which template.
    paraphrase: dict[str, Any] | None = Field(default=None)

    def to_record(self) -> dict[str, Any]:
        rec = self.model_dump(mode="json", exclude_none=True)
        rec["plan"] = self.plan.to_dict()
        return rec

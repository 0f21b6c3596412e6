"""The LLM planner's parts: models (loading, number format), prompt (the paper's Fig. 2), grammar (per-arena
constrained decoding) and decoding (batched greedy generation with a shared prompt prefix)."""
from voiceplan.llm.models import LoadedModel, ModelUnavailable, load_model, pick_dtype

__all__ = ["LoadedModel", "ModelUnavailable", "load_model", "pick_dtype"]

"""The LLM planner family: the planner (`planner`), its settings from the configuration (`spec`) and the
registry factory with the one model loader (`factory`)."""

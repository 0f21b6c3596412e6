# The rule-based parser (SocRob@Home's baseline): the planner family's factory, called as
# factory(arena, cfg=..., **options) by voiceplan.planners.registry.
factory: voiceplan.planners.rule.planner:rule_planner
adapted: false   # no model: an evaluation point plans every command of its split

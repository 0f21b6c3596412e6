"""World states (the truth a plan is executed in) and goal conditions (what a command asks for)."""

"""Pipeline plumbing shared by every stage: project paths, params composition, the stage runner."""

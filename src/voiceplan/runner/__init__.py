"""Pipeline plumbing, apart from the stage bodies: the stage runner (`stage`: one thin Hydra app per
stage, `StageError`) and the params composition (`params`: conf/ -> params.yaml, `make params`)."""

"""A training run in its own process (tests/training: the kill-and-resume test, the accelerate launch test):
`python train_driver.py '{"model": ..., "data": ..., "prompt": ..., "work": ..., "max_steps": N}'`."""
import dataclasses, json, sys
from voiceplan.llm.models import load_model, pick_dtype
from voiceplan.datasets.splits import load_examples
from voiceplan.training.data import split_training_data, to_records
from voiceplan.training.sft import TrainSpec, train_adapter

args = json.loads(sys.argv[1])
loaded = load_model(args["model"], dtype="fp32")
loaded = dataclasses.replace(loaded, dtype=pick_dtype("auto"))
data = split_training_data(load_examples(args["data"]), dev_per_split=2, seed=0)
records = to_records(data.train, loaded.tokenizer, args["prompt"])
spec = TrainSpec(max_steps=args.get("max_steps", 12), eval_every=4, patience=10, grad_accum=1, learning_rate=1e-3)
scores = iter([0.1, 0.2, 0.3, 0.4, 0.5, 0.6])
evaluate = lambda model: {"n": 1, "action_success": next(scores), "sr": 0.0, "gc": 0.0, "ec": 0.0, "empty": 0.0,
                          "invalid": 0.0}
out = train_adapter(loaded, records, spec, work_dir=args["work"], evaluate=evaluate, seed=0)
print("OUTCOME " + json.dumps({"steps": out.steps, "resumed_from": out.resumed_from, "stopped": out.stopped,
                               "losses": [e["step"] for e in out.losses], "curve": [e["step"] for e in out.curve]}))

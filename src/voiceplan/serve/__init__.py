"""`voiceplan serve`: the planner as an HTTP service on localhost (issue 36): one process loads the model once,
batches concurrent requests into one `plan_batch` on a worker thread that owns the model, and answers each like
one line of `voiceplan plan --input`."""

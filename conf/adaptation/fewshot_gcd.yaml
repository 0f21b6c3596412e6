# The untrained model prompted with the k training commands most like the command and their plans, as
# LLM-Planner does (retrieval over the training set only, voiceplan.llm.fewshot): what fine-tuning buys over
# in-context examples. This is `fewshot` with grammar-constrained decoding.
name: fewshot_gcd
lora: false
gcd: true
fewshot:
  k: 3                    # examples per prompt (after the map, before the hypotheses)
  # scikit-learn TfidfVectorizer settings; similarity is cosine
  ngram_range: [1, 2]     # words and word pairs
  sublinear_tf: true      # 1 + log(tf): a repeated word counts less
  lowercase: true

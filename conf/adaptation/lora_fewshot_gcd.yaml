# Retrieval-tuned LoRA: the adapter trained on prompts that carry the k training commands most like each
# command and their plans (train.fewshot), prompted the same way at inference (voiceplan.llm.fewshot), so
# the model adapts the nearest plans rather than writing one from nothing. A lever the paper lacks; the
# probe in docs/training.md (SR 0.35-0.58 after 12 minutes where plain LoRA had 0.0) made it one.
# This is `lora_fewshot` with grammar-constrained decoding.
name: lora_fewshot_gcd
lora: true
gcd: true
fewshot:
  k: 3                    # examples per prompt (after the map, before the hypotheses)
  # scikit-learn TfidfVectorizer settings; similarity is cosine
  ngram_range: [1, 2]     # words and word pairs
  sublinear_tf: true      # 1 + log(tf): a repeated word counts less
  lowercase: true

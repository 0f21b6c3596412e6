# The paper's model: Phi-3-mini-4k-instruct in 4 bits. Point `source` at a local copy or a hub id.
# It is loaded from `source` as it is and needs a CUDA GPU for 4-bit NF4 (bitsandbytes).
name: phi-3-mini-4k-instruct
source: microsoft/Phi-3-mini-4k-instruct
checkpoint: models/${.name}   # prepare_model only checks the weights and writes a manifest here
load_in_4bit: true
chat_template: Phi-3   # <|user|> ... <|end|><|assistant|>, the tokenizer's own

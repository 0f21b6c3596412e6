# The paper's model: Phi-3-mini-4k-instruct in 4 bits. Point `source` at a local copy or a hub id.
name: phi-3-mini-4k-instruct
source: microsoft/Phi-3-mini-4k-instruct
load_in_4bit: true

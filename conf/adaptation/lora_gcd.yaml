name: lora_gcd
lora: true
gcd: true
fewshot: null          # no retrieved examples (conf/adaptation/fewshot.yaml has them)

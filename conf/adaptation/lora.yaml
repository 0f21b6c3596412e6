name: lora
lora: true
gcd: false
fewshot: null          # no retrieved examples (conf/adaptation/fewshot.yaml has them)

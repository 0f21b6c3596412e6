name: none
lora: false
gcd: false
fewshot: null          # no retrieved examples (conf/adaptation/fewshot.yaml has them)

name: gcd
lora: false
gcd: true
fewshot: null          # no retrieved examples (conf/adaptation/fewshot.yaml has them)

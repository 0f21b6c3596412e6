name: lora_gcd
lora: true
gcd: true

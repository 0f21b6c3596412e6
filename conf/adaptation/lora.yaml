name: lora
lora: true
gcd: false

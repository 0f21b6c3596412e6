name: gcd
lora: false
gcd: true

name: none
lora: false
gcd: false

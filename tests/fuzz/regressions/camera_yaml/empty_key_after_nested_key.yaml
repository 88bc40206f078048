%YAML:1.0
---
m:
   a: 1
   : "x"

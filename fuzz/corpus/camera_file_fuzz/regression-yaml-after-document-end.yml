%YAML:1.0
fx: 1
...
-

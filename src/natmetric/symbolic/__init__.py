"""The symbolic core (sympy): geometry of a Lagrangian map, the natural metric, the law.

No scene knowledge and no numerics: every function takes labels, maps and metrics.
"""

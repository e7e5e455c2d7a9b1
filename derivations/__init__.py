"""Derivation scripts: one per topic, each checking the paper's claims by label.

Shipped inside the package as ``natmetric.derivations``; ``natmetric verify``
runs every topic listed in :data:`TOPICS` in order, and each script also runs on
its own (``python derivations/slope_reduction.py``).
"""

TOPICS = (
    "geometry",
    "constitutive",
    "slope_reduction",
    "steady_state",
    "navier_stokes",
    "appendix_b",
    "relabeling",
    "three_d",
    "maxwell_1d",
)

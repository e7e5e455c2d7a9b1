"""Derive the slope flow's reduced system (eqs:1D) from the general law, in one call.

    python examples/slope_system.py

Prints d_t(alpha, sigma~, U) as the symbolic core derives them from (u1) and
(g1), the strain energy (Eps) and the plasticity law (*3).  The steady solution
(z1)-(z4) and the yield height of Fig. E are derived in derivations/steady_state.py
(`natmetric verify --topic steady_state`).
"""

import sympy as sp
from natmetric.derivations.harness import compact

from natmetric.scenes.slope.model import derive_system

system = derive_system()
for field in system.fields:
    print(f"d_t {compact(field)} =", sp.simplify(compact(system.rates[field])))
print("Eps =", compact(system.eps))
print("nu(Eps) =", compact(system.nu_law))

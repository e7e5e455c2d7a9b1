"""The paper's dimensional symbols, shared by every derivation and scene.

Names follow the paper: S (shear modulus), rho (density),
eta_p (the plastic viscosity of (*3)), sigma_Y (yield stress), G_x = G sin theta
(streamwise gravity, (Gravity)), p (the pressure p~ of (d6)), tau = 1/nu.
"""

from __future__ import annotations

import sympy as sp

S = sp.Symbol("S", positive=True)
rho = sp.Symbol("rho", positive=True)
eta_p = sp.Symbol("eta_p", positive=True)
sigma_Y = sp.Symbol("sigma_Y", nonnegative=True)
G = sp.Symbol("G", positive=True)
G_x = sp.Symbol("G_x", real=True)
theta = sp.Symbol("theta", real=True)
H = sp.Symbol("H", positive=True)
tau = sp.Symbol("tau", positive=True)
nu = sp.Symbol("nu", nonnegative=True)
nu_star = sp.Symbol("nu_*", nonnegative=True)
K = sp.Symbol("K", positive=True)
p_atm = sp.Symbol("p_atm", real=True)

"""The rheometer's protocols as declarations: homogeneous simple shear in 3-D.

r = (xi + gamma(t) zeta, eta, zeta) with the natural left tensor b as the state
(its six components), so that the normal-stress differences N1 = S (b_xx - b_zz)
and N2 = S (b_yy - b_zz) come out beside the shear stress sigma_xz = S b_xz.  Two
declarations cover the standard protocols:

* ``rheo_rate``: an imposed shear rate, d gamma/dt = rate for t < t_stop and 0
  after (steady flow curve, startup, stress relaxation after cessation);
* ``rheo_oscillation``: an imposed oscillation gamma = amplitude sin(omega t),
  d gamma/dt = amplitude omega cos(omega t) (SAOS, LAOS);

and the imposed stress (creep) is ``rheo_stress``: b_xz held at ``stress``, the
shear rate solved from d_t b_xz = 0.  Units of section IV D (stress S, time
tau0 = eta_p/S).
"""

from __future__ import annotations

import sympy as sp

from natmetric.scenes.base import (
    SOLVED,
    Bingham,
    LeftTensor,
    Param,
    Scene,
    Schedule,
    left_tensor,
    time,
)

YIELD = Param(0.3, "sigma_Y/S", "[0, 1)", "yield stress")
T_END = Param(100.0, "tau0", "> 0", "end of the run")

#: The committed kernels the declarations are derived into, and their parameters for
#: declared values (the schedule's factor first).
COMMITTED = {
    "rheo_rate": ("rheo_rate_kernel",
                  lambda v: (1.0, v["rate"], v["t_stop"], v["yield"], v["t_end"])),
    "rheo_oscillation": ("rheo_oscillation_kernel",
                         lambda v: (1.0, v["amplitude"], v["omega"], v["yield"], v["t_end"])),
    "rheo_stress": ("rheo_stress_kernel", lambda v: (1.0, v["stress"], v["yield"], v["t_end"])),
}  # fmt: skip


def _shear(name: str, rate, params: dict, **kw) -> Scene:
    xi, eta, zeta = sp.symbols("xi eta zeta", real=True)
    gamma = sp.Function("gamma")(time)
    b = left_tensor(3)
    observables = {
        "n1": b[0, 0] - b[2, 2],  # (sigma_xx - sigma_zz)/S
        "n2": b[1, 1] - b[2, 2],  # (sigma_yy - sigma_zz)/S
        **kw.pop("observables", {"sigma": b[0, 2]}),  # sigma_xz / S
    }
    return Scene(
        name=name,
        labels=(xi, eta, zeta),
        map=(xi + gamma * zeta, eta, zeta),
        drive={gamma: rate},
        state=LeftTensor(),
        plasticity=Bingham(yield_="yield"),
        params={**params, "yield": YIELD, "t_end": T_END},
        observables=observables,
        **kw,
    )


def rate_scene() -> Scene:
    """Simple shear at an imposed rate, stopped at t_stop (flow curve, startup, relaxation)."""
    return _shear(
        "rheo_rate",
        sp.Symbol("rate", real=True),
        {
            "rate": Param(0.1, "1/tau0", ">= 0", "shear rate"),
            "t_stop": Param(1e6, "tau0", "> 0", "the shear stops at t_stop"),
        },
        schedule=Schedule("step", off="t_stop"),
        doc="3-D simple shear at an imposed rate, stopped at t_stop",
    )


def oscillation_scene() -> Scene:
    """Simple shear oscillating as gamma = amplitude sin(omega t) (SAOS and LAOS)."""
    amplitude, omega = sp.symbols("amplitude omega", real=True)
    return _shear(
        "rheo_oscillation",
        amplitude * omega,
        {
            "amplitude": Param(0.1, "1", "> 0", "strain amplitude"),
            "omega": Param(1.0, "1/tau0", "> 0", "angular frequency"),
        },
        schedule=Schedule("formula", formula=sp.cos(omega * time)),
        doc="3-D simple shear oscillating at a strain amplitude and frequency",
    )


def stress_scene() -> Scene:
    """Simple shear at an imposed shear stress sigma_xz/S = stress (creep)."""
    return _shear(
        "rheo_stress",
        SOLVED,
        {"stress": Param(0.2, "sigma_xz/S", "[0, 1)", "imposed shear stress")},
        held={"bxz": "stress"},
        observables={"rate": "dgamma_dt"},
        doc="3-D simple shear at an imposed shear stress: the creep",
    )


def _spec(scene_of):
    """The committed kernel of a declaration: its law, derived (natmetric.scenes.law)."""
    from natmetric.scenes.law import derive, kernel_spec

    return kernel_spec(derive(scene_of()))


def rate_kernel_spec():
    return _spec(rate_scene)


def oscillation_kernel_spec():
    return _spec(oscillation_scene)


def stress_kernel_spec():
    return _spec(stress_scene)

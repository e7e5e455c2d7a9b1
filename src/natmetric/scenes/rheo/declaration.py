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

from natmetric.declaration.scene import (
    SOLVED,
    Bingham,
    LeftTensor,
    Scene,
    Schedule,
    left_tensor,
    time,
)
from natmetric.scenes.rheo.params import AMPLITUDE, OMEGA, RATE, STRESS, T_END, T_STOP, YIELD

#: The declared parameters of each scene in its committed kernel's order (after the
#: schedule's factor).
KERNEL_PARAMS = {
    "rheo_rate": ("rate", "t_stop", "yield", "t_end"),
    "rheo_oscillation": ("amplitude", "omega", "yield", "t_end"),
    "rheo_stress": ("stress", "yield", "t_end"),
}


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
        {"rate": RATE, "t_stop": T_STOP},
        schedule=Schedule("step", off="t_stop"),
        doc="3-D simple shear at an imposed rate, stopped at t_stop",
    )


def oscillation_scene() -> Scene:
    """Simple shear oscillating as gamma = amplitude sin(omega t) (SAOS and LAOS)."""
    amplitude, omega = sp.symbols("amplitude omega", real=True)
    return _shear(
        "rheo_oscillation",
        amplitude * omega,
        {"amplitude": AMPLITUDE, "omega": OMEGA},
        schedule=Schedule("formula", omega="omega", formula=sp.cos(omega * time)),
        doc="3-D simple shear oscillating at a strain amplitude and frequency",
    )


def stress_scene() -> Scene:
    """Simple shear at an imposed shear stress sigma_xz/S = stress (creep)."""
    return _shear(
        "rheo_stress",
        SOLVED,
        {"stress": STRESS},
        held={"bxz": "stress"},
        units={"rate": "1/tau0"},
        observables={"rate": "dgamma_dt"},
        doc="3-D simple shear at an imposed shear stress: the creep",
    )


def committed_kernel(name: str):
    """The committed kernel of a rheometer scene and its parameters for declared values."""
    from natmetric.declaration.entry import Committed
    from natmetric.generated import rheo_oscillation_kernel, rheo_rate_kernel, rheo_stress_kernel

    module = {"rheo_rate": rheo_rate_kernel, "rheo_oscillation": rheo_oscillation_kernel,
              "rheo_stress": rheo_stress_kernel}[name]  # fmt: skip
    order = KERNEL_PARAMS[name]
    return Committed(module, lambda v, drive: (drive, *(v[k] for k in order)))


def _spec(scene_of):
    """A committed kernel of a declaration: its law, derived (natmetric.declaration.law) and
    printed by code generation (natmetric.codegen.declared)."""
    from natmetric.codegen.declared import kernel_spec
    from natmetric.declaration.law import derive

    return kernel_spec(derive(scene_of()))


def rate_kernel_spec():
    """The committed kernel of :func:`rate_scene`."""
    return _spec(rate_scene)


def oscillation_kernel_spec():
    """The committed kernel of :func:`oscillation_scene`."""
    return _spec(oscillation_scene)


def stress_kernel_spec():
    """The committed kernel of :func:`stress_scene`."""
    return _spec(stress_scene)


def kernel_targets():
    """The committed rheometer kernels, by module name."""
    return (("rheo_rate_kernel", rate_kernel_spec),
            ("rheo_oscillation_kernel", oscillation_kernel_spec),
            ("rheo_stress_kernel", stress_kernel_spec))  # fmt: skip

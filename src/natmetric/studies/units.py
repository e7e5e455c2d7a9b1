"""A paste in SI units: its material parameters, the model's units, and the fit file.

The model is nondimensional (section IV D): stress in S, time in
tau0 = eta_p/S, length in l0 = eta_p/sqrt(rho S).  A :class:`Material` holds
S, sigma_Y and eta_p in SI units and converts at the edge; a fit file
(``natmetric fit --json``) carries a material with its uncertainties,
correlations and what the data determine (:class:`MaterialFit`), which
:func:`read_material` reads for every command that takes one.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path

from natmetric.errors import NatmetricInputError
from natmetric.params import check_number

#: the material parameters, in the order of a fit's correlation matrix
PARAMETERS = ("S", "sigma_Y", "eta_p")
#: their SI units
UNITS_OF = {"S": "Pa", "sigma_Y": "Pa", "eta_p": "Pa s"}
#: the largest sigma_Y/S a fit lets the model take, and a sample draw ((*3) needs sigma_Y < S)
CEILING = 0.999


#: standard gravity (m/s^2), for a body given in metres
STANDARD_GRAVITY = 9.80665


@dataclass(frozen=True)
class Material:
    """A paste's parameters in SI units: S (Pa), sigma_Y (Pa), eta_p (Pa s)."""

    S: float
    sigma_Y: float
    eta_p: float

    def __post_init__(self) -> None:
        for name in ("S", "sigma_Y", "eta_p"):
            check_number(name, getattr(self, name))
        if not (self.S > 0 and self.eta_p > 0 and 0 <= self.sigma_Y < self.S):
            raise NatmetricInputError(
                f"the material needs S > 0, eta_p > 0 and 0 <= sigma_Y < S, got S = {self.S}, "
                f"sigma_Y = {self.sigma_Y}, eta_p = {self.eta_p}",
                ("S", "sigma_Y", "eta_p"),
            )

    @property
    def tau0(self) -> float:
        """The relaxation time eta_p/S (s)."""
        return self.eta_p / self.S

    @property
    def yield_(self) -> float:
        """sigma_Y/S."""
        return self.sigma_Y / self.S

    def l0(self, density: float) -> float:
        """The unit of length eta_p/sqrt(rho S) (m) for a paste of ``density`` (kg/m^3)."""
        return self.eta_p / math.sqrt(check_number("density", density, "> 0", "kg/m^3") * self.S)


#: how a fit can leave a parameter undetermined (a fit's ``status`` besides "identified")
HELD = {"lower-bound": "held at its lower bound", "upper-bound": "held at its upper bound",
        "ceiling": f"at the model's ceiling sigma_Y/S = {CEILING}",
        "unidentified": "unidentified by the data"}  # fmt: skip
#: the bounds of every parameter unless given, SI units
DEFAULT_BOUNDS = (1e-3, 1e12)


def body_in_model_units(material: Material, density: float, metres: dict[str, tuple[str, float]],
                        g: float = STANDARD_GRAVITY) -> dict[str, float]:  # fmt: skip
    """A body of ``material`` and ``density`` (kg/m^3) under gravity ``g`` (m/s^2) in the
    model's units: each length of ``metres`` (its name -> (the model's parameter, metres))
    in l0, ``gravity`` = rho g in S/l0 and ``yield_`` = sigma_Y/S.  Converted here, at the
    edge: the model runs nondimensional."""
    l0 = material.l0(density)
    out = {param: check_number(name, value, "> 0", "m") / l0
           for name, (param, value) in metres.items()}  # fmt: skip
    return {**out, "gravity": density * g * l0 / material.S, "yield_": material.yield_}


@dataclass(frozen=True)
class MaterialFit:
    """A material and what the data said of it: the parameters (SI), their standard
    uncertainties (None: not determined), the correlation matrix (PARAMETERS order), each
    parameter's ``status`` ("identified" or one of HELD) and the ``bounds`` it was fitted
    within.  What a fit file holds, for every command that takes one."""

    parameters: dict[str, float]
    uncertainties: dict[str, float | None]
    correlation: list
    status: dict[str, str]
    bounds: dict[str, tuple[float, float]]

    @property
    def material(self) -> Material:
        return Material(**self.parameters)

    @property
    def held(self) -> dict[str, str]:
        """The parameters the data do not determine, with their status."""
        return {p: s for p, s in self.status.items() if s != "identified"}

    @classmethod
    def from_json(cls, obj, source: str = "the fit") -> MaterialFit:
        """A fit's JSON object (``natmetric fit --json``), checked; older fit files without
        ``status`` or ``bounds`` are read with what they hold."""
        try:
            params = {p: float(obj["parameters"][p]) for p in PARAMETERS}
            unc = obj.get("uncertainties") or {}
            unc = {p: (float(unc[p]) if unc.get(p) is not None else None) for p in PARAMETERS}
            status = obj.get("status") or {
                p: ("identified" if unc[p] is not None else "unidentified") for p in PARAMETERS
            }
            bounds = {p: tuple(float(v) for v in (obj.get("bounds") or {}).get(p, DEFAULT_BOUNDS))
                      for p in PARAMETERS}  # fmt: skip
            corr = obj.get("correlation")
            corr = corr.get("matrix") if isinstance(corr, dict) else corr
        except (ValueError, KeyError, TypeError, AttributeError) as exc:
            raise NatmetricInputError(f"{source}: not a fit file ({exc!r})", ("fit",)) from None
        bad = [p for p in PARAMETERS if status.get(p) not in (*HELD, "identified")]
        if bad:
            raise NatmetricInputError(f"{source}: not a fit file (the status of "
                                      f"{', '.join(bad)})", ("fit",))  # fmt: skip
        _check_fit(source, obj, (params, unc, status), corr)
        return cls(parameters=params, uncertainties=unc, correlation=corr or [],
                   status=dict(status), bounds=bounds)  # fmt: skip


#: the largest relative uncertainty of a determined parameter a fit file may hold (a factor
#: e either way: beyond it the parameter is not determined, and its draws mean nothing)
MAX_RELATIVE_UNCERTAINTY = 1.0


def _check_fit(source: str, obj: dict, values: tuple, corr) -> None:
    """A fit file's numbers as a fit makes them, or an error naming the first that is not:
    parameters finite and > 0; uncertainties None or finite numbers (not strings) in
    [0, MAX_RELATIVE_UNCERTAINTY] of their value; the correlation a 3 x 3 symmetric
    matrix of numbers in [-1, 1] (None where undetermined), 1 on its diagonal, positive
    semi-definite.  ``values``: the parameters, uncertainties and status as read."""
    params, unc, status = values

    def refuse(what: str):
        raise NatmetricInputError(f"{source}: {what}", ("fit",))

    for p, v in params.items():
        if not (math.isfinite(v) and v > 0):
            refuse(f"the parameter {p} = {v} is not a finite number > 0")
    raw = obj.get("uncertainties") or {}
    for p in PARAMETERS:
        if (raw.get(p) is not None and not isinstance(raw[p], int | float)) or isinstance(
                raw.get(p), bool):  # fmt: skip
            refuse(f"the uncertainty of {p} is {raw[p]!r}, not a number")
        u = unc[p]
        bound = MAX_RELATIVE_UNCERTAINTY * params[p] if status[p] == "identified" else math.inf
        if u is not None and not (math.isfinite(u) and 0 <= u <= bound):
            refuse(f"the uncertainty of {p} is {u:g}, not a finite number in [0, "
                   f"{MAX_RELATIVE_UNCERTAINTY:g} x {params[p]:g}]")  # fmt: skip
    if not corr:
        return
    ok = isinstance(corr, list) and len(corr) == 3 and all(
        isinstance(r, list) and len(r) == 3 and all(
            v is None or (isinstance(v, int | float) and not isinstance(v, bool)) for v in r)
        for r in corr)  # fmt: skip
    if not ok:
        refuse("the correlation is not a 3 x 3 matrix of numbers (or null)")
    import numpy as np

    c = np.array([[0.0 if v is None else float(v) for v in r] for r in corr])
    if (not np.isfinite(c).all() or np.abs(c).max() > 1 + 1e-9 or not np.allclose(c, c.T)
            or not np.allclose(np.diag(c)[np.diag(c) != 0], 1.0)
            or np.linalg.eigvalsh(c).min() < -1e-9):  # fmt: skip
        refuse("the correlation is not a correlation matrix (symmetric, entries in [-1, 1], "
               "1 on the diagonal, positive semi-definite)")


def fit_object(path: str | Path) -> dict:
    """The JSON object of a fit file (``natmetric fit --json > fit.json``), refused by
    name when the file cannot be read or is not one JSON object."""
    try:
        obj = json.loads(Path(path).read_text(encoding="utf-8"))
    except (OSError, ValueError) as exc:
        raise NatmetricInputError(f"{path}: not a fit file ({exc})", ("fit",)) from None
    if not isinstance(obj, dict):
        raise NatmetricInputError(f"{path}: not a fit file (not a JSON object)", ("fit",))
    return obj


def read_material(path: str | Path) -> MaterialFit:
    """A fit file (``natmetric fit --json > fit.json``), checked."""
    return MaterialFit.from_json(fit_object(path), str(path))


def material_arguments(p, lengths: bool = True, yield_flag: str = "--yield") -> None:
    """The flags of a command whose saved results can also be given in SI units:
    ``--fit`` (a fit's material) and, where lengths need it, ``--density``;
    ``yield_flag``: how the command is otherwise given sigma_Y/S."""
    p.add_argument("--fit", metavar="FIT.json", default=None,
                   help="a fit's material (natmetric fit --json): sigma_Y/S is the fit's, "
                        "and the --save file holds every result in SI units too (default: "
                        f"model units only; not with {yield_flag})")  # fmt: skip
    if lengths:
        p.add_argument("--density", type=float, metavar="RHO", default=None,
                       help="the paste's density, kg/m^3, > 0, with --fit: lengths and "
                            "velocities in SI units too (default: none; stresses, times "
                            "and rates only)")  # fmt: skip


def material_from(args) -> tuple[Material | None, float | None]:
    """(Material or None, density or None) from the flags of :func:`material_arguments`;
    ``args.yield_`` is set to the material's sigma_Y/S (giving both is refused)."""
    path = getattr(args, "fit", None)
    density = getattr(args, "density", None)
    if path is None:
        if density is not None:
            raise NatmetricInputError("density converts lengths with a fit's material: "
                                      "give a fit too", ("density", "fit"))  # fmt: skip
        return None, None
    if getattr(args, "yield_", None) is not None:
        raise NatmetricInputError("yield_ and fit both give sigma_Y/S: give one (the fit's "
                                  "is sigma_Y/S of its material)", ("yield_", "fit"))  # fmt: skip
    material = read_material(path).material
    if density is not None:
        density = check_number("density", density, "> 0", "kg/m^3")
    if hasattr(args, "yield_"):
        args.yield_ = material.yield_
    return material, density

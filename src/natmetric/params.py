"""Named parameters with units and ranges, and the one checker every input goes through.

A :class:`Param` is what a scene declares for each of its parameters: the
default, the units (section IV D: stress S, time tau0, length l0) and the valid
range, written as a comparison (``">= 0"``, ``"> 0"``) or an interval
(``"[0, 1)"``, ``"(0, inf)"``).  :func:`check_number` is the checker behind
``Param.check`` and behind every other number natmetric takes (a case's cells,
a Courant number, a drying rate): a finite number, not a bool or a string, in
its range, or a :class:`~natmetric.errors.NatmetricInputError` that names the
parameter and the range.  No sympy here: ``natmetric slope`` checks its case
without loading it.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass

from natmetric.errors import NatmetricInputError

#: the model units a result is measured in (section IV D): "1" for a pure number, else
#: a combination of the stress S, the time tau0 = eta_p/S and the length l0 = S/(rho g)
MODEL_UNITS = ("1", "S", "tau0", "1/tau0", "l0", "l0/tau0", "S l0", "S l0^2", "l0^2")

_NUMBER = r"[-+]?(?:\d+\.?\d*(?:[eE][-+]?\d+)?|inf)"
_RANGE = re.compile(
    rf"^\s*(?:(?P<op>>=|>|<=|<)\s*(?P<bound>{_NUMBER})"
    rf"|(?P<lb>[\[(])\s*(?P<lo>{_NUMBER})\s*,\s*(?P<hi>{_NUMBER})\s*(?P<rb>[\])]))\s*$"
)


def check_range(valid: str) -> str:
    """``valid`` if it is a range this module reads, else an error saying how to write one."""
    if valid and not _RANGE.match(valid):
        raise NatmetricInputError(
            f"parameter range {valid!r}: write '>= 0', '> 0', '[0, 1)' or '(0, inf)'"
        )
    return valid


def in_range(value: float, valid: str) -> bool:
    """Whether ``value`` lies in the range ``valid`` (empty: any number)."""
    if not valid:
        return True
    m = _RANGE.match(check_range(valid))
    assert m is not None
    if m["op"]:
        b = float(m["bound"])
        return {">=": value >= b, ">": value > b, "<=": value <= b, "<": value < b}[m["op"]]
    lo, hi = float(m["lo"]), float(m["hi"])
    ok_lo = value >= lo if m["lb"] == "[" else value > lo
    ok_hi = value <= hi if m["rb"] == "]" else value < hi
    return ok_lo and ok_hi


def is_number(value) -> bool:
    """A real number: Python's or numpy's, never a bool or a string."""
    import numbers

    return isinstance(value, numbers.Real) and not isinstance(value, bool)


def check_number(
    name: str, value, valid: str = "", units: str = "", *, integer: bool = False, why: str = ""
) -> float:
    """``value`` as a float (an int with ``integer``) if it is a finite number in ``valid``.

    Otherwise a :class:`NatmetricInputError` naming ``name``, its ``units`` and the
    range (and ``why``, a reason the range holds, when given), with ``name`` in its
    ``parameters`` so that the command line can say it as its flag.
    """
    label = f"{name} ({units})" if units and units != "-" else name
    if not is_number(value):
        raise NatmetricInputError(f"{name} must be a number, got {value!r}", (name,))
    number = float(value)
    if not math.isfinite(number):
        raise NatmetricInputError(f"{label} must be finite, got {number}", (name,))
    if integer:
        if number != int(number):
            raise NatmetricInputError(f"{label} must be an integer, got {number}", (name,))
        number = int(number)
    if not in_range(number, valid):
        because = f" ({why})" if why else ""
        where = valid.strip()
        where = f"in {where}" if where[0] in "[(" else where
        raise NatmetricInputError(f"{label} must be {where}{because}, got {number}", (name,))
    return number


@dataclass(frozen=True)
class Param:
    """A named parameter: default value, units and the valid range (see the module docstring)."""

    default: float
    units: str = "-"
    valid: str = ""
    doc: str = ""

    def __post_init__(self) -> None:
        check_range(self.valid)

    def check(self, name: str, value) -> float:
        """``value`` as a float, or a :class:`NatmetricInputError` naming the range."""
        return check_number(name, value, self.valid, self.units)

    def describe(self) -> str:
        """One line for a command's help: the meaning, the range with units and the default."""
        units = "" if self.units in ("-", "1", "") else f" ({self.units})"
        where = self.valid.strip()
        valid = f", {'in ' if where[:1] in '[(' else ''}{where}" if where else ""
        return f"{self.doc or 'a parameter'}{units}{valid}; default {self.default:g}"

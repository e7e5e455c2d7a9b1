"""The parameters of the slump, as its declaration and its command check them (no sympy:
listing the commands stays light)."""

from natmetric.params import Param

PARAMS = {
    "h": Param(0.7, "l0", "> 0", "the block's initial height H0"),
    "width": Param(0.7, "l0", "> 0", "the block's initial half-width L0"),
    "gravity": Param(0.5714, "S/l0", "(0, 10]", "the weight per unit volume rho g "
                                                "(rho g H0 < S)"),
    "yield": Param(0.012, "sigma_Y/S", "[0, 1)", "yield stress"),
    "kappa": Param(400.0, "S", "[10, 1e5]", "the bulk modulus (the paste nearly "
                                            "incompressible: kappa >> S)"),
    "slip": Param(0.0625, "l0", "[0, 10]", "the wall's slip length (Navier, kinematic)"),
    "t_end": Param(1000.0, "tau0", "> 0", "end of the run"),
}  # fmt: skip

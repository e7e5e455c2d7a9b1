"""The parameters of the finite layer on an incline, as its declaration and its command
check them (no sympy: listing the commands stays light)."""

from natmetric.params import Param

PARAMS = {
    "h": Param(1.0, "l0", "> 0", "the layer's initial thickness H0"),
    "length": Param(8.0, "l0", "> 0", "the layer's initial length"),
    "gravity": Param(0.5657, "S/l0", "(0, 10]", "the weight per unit volume rho g"),
    "angle": Param(0.7854, "rad", "(0, 1.5]", "the incline's angle to the horizontal"),
    "yield": Param(0.2, "sigma_Y/S", "[0, 1)", "yield stress"),
    "kappa": Param(400.0, "S", "[10, 1e5]", "the bulk modulus (the paste nearly "
                                            "incompressible: kappa >> S)"),
    "slip": Param(0.0625, "l0", "[0, 10]", "the wall's slip length (Navier, kinematic)"),
    "t_end": Param(1000.0, "tau0", "> 0", "end of the run"),
}  # fmt: skip

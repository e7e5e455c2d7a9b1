"""The parameters of the slope's layer on the 2-D label space (no sympy)."""

from natmetric.params import Param

PARAMS = {
    "h": Param(5.0, "l0", "> 0", "layer thickness H/l0"),
    "width": Param(5.0 / 90 * 8, "l0", "> 0", "the period along the slope (a whole number of "
                                             "cells)"),
    "forcing": Param(0.6, "S", ">= 0", "rho G_x H, the wall stress of the forcing"),
    "yield": Param(0.3, "sigma_Y/S", "[0, 1)", "yield stress"),
    "t_star": Param(100.0, "tau0", "> 0", "the forcing's switch-off time T*"),
    "kappa": Param(800.0, "S", "[10, 1e5]", "the bulk modulus (kappa >> S)"),
    "t_end": Param(200.0, "tau0", "> 0", "end of the run, after t_star"),
}  # fmt: skip

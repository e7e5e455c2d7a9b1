"""The parameters of the deposits a drying starts from, as ``natmetric deposit`` checks
them (no sympy: listing the commands stays light): a release on an incline, whose
defaults are a slow, shallow release (Re < 0.3, the deposit 20 times longer than thick)
where the shallow-layer theory applies; and a supply-fed layer whose supply is cut, whose
defaults are the paper's Fig. E material (sigma_Y/S = 0.3 at the forcing ratio 2)."""

from natmetric.params import Param

RELEASE = {
    "h": Param(1.0, "l0", "> 0", "the block's thickness H0"),
    "length": Param(8.0, "l0", "> 0", "the block's length L0"),
    "gravity": Param(0.629, "S/l0", "(0, 10]", "the weight per unit volume rho g"),
    "angle": Param(0.2, "rad", "(0, 1.5]", "the incline's angle to the horizontal"),
    "yield": Param(0.05, "sigma_Y/S", "(0, 1)", "yield stress"),
    "kappa": Param(400.0, "S", "[10, 1e5]", "the bulk modulus (the paste nearly "
                                            "incompressible: kappa >> S)"),
    "slip": Param(0.0625, "l0", "[0, 10]", "the wall's slip length (Navier, kinematic)"),
    "t_end": Param(6000.0, "tau0", "> 0", "end of the run"),
}  # fmt: skip

SUPPLY = {
    "h": Param(5.0, "l0", "(0, 100]", "the layer's thickness H"),
    "length": Param(70.0, "l0", "> 0", "the layer downstream of the supply's gate at t = 0 "
                                       "(at least 14 H)"),
    "gravity": Param(0.406, "S/l0", "(0, 10]", "the weight per unit volume rho g"),
    "angle": Param(0.3, "rad", "(0, 1.5]", "the incline's angle to the horizontal"),
    "yield": Param(0.3, "sigma_Y/S", "(0, 1)", "yield stress"),
    "kappa": Param(800.0, "S", "[10, 1e5]", "the bulk modulus (the paste nearly "
                                            "incompressible: kappa >> S)"),
}  # fmt: skip

"""The 3-D slope: r = (xi + X(zeta, t), eta, zeta) with the general det-1 natural metric."""

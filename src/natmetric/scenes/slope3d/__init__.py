"""The 3-D slope: r = (xi + X(zeta, t), eta, zeta) with the general det-1 natural metric."""

from natmetric.scenes.entry import SceneEntry

ENTRY = SceneEntry(
    name="slope3d",
    doc="the 3-D slope (beyond the paper)",
    declaration="natmetric.scenes.slope3d.declaration:scene",
    kernels=(("slope3d_kernel", "natmetric.scenes.slope3d.model:kernel_spec"),),
    commands="natmetric.scenes.slope3d.cli:add_commands",
)

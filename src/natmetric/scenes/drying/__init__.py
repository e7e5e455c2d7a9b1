"""Drying after a flow or a shaking: the stored memory, the shrinkage and the crack pattern."""

from natmetric.scenes.entry import SceneEntry

ENTRY = SceneEntry(
    name="drying",
    doc="a layer drying on a substrate, and where and how it cracks",
    declaration="natmetric.scenes.drying.declaration:scene",
    kernels=(("drying_kernel", "natmetric.scenes.drying.declaration:kernel_spec"),),
    commands="natmetric.scenes.drying.cli:add_commands",
)

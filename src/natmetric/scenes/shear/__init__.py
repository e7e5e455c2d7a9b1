"""Simple shear at an imposed rate or stress: Bingham's law from the natural metric."""

from natmetric.scenes.entry import SceneEntry

ENTRY = SceneEntry(
    name="shear",
    doc="simple shear at an imposed rate or stress",
    declaration="natmetric.scenes.shear.declaration:scene",
    kernels=(
        ("shear_kernel", "natmetric.scenes.shear.model:kernel_spec"),
        ("shear_stress_kernel", "natmetric.scenes.shear.model:stress_kernel_spec"),
    ),
    commands="natmetric.scenes.shear.cli:add_commands",
)

STRESS = SceneEntry(
    name="shear_stress",
    doc="simple shear at an imposed stress (natmetric shear --stress S)",
    declaration="natmetric.scenes.shear.declaration:stress_scene",
)

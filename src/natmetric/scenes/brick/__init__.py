"""Duran's brick on a slowly tilted slope (section V B, Fig. H)."""

from natmetric.scenes.entry import SceneEntry

ENTRY = SceneEntry(
    name="brick",
    doc="Duran's brick: a point mass on a tilted slope, not a continuum map; run it with "
    "natmetric brick",
    kernels=(
        ("brick_bingham_kernel", "natmetric.scenes.brick.model:bingham_spec"),
        ("brick_unified_kernel", "natmetric.scenes.brick.model:unified_spec"),
    ),
    commands="natmetric.scenes.brick.cli:add_commands",
)

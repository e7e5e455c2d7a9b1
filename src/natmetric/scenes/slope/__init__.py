"""The slope of uniform thickness (section IV of the paper) and the shaken layer."""

from natmetric.scenes.entry import SceneEntry

ENTRY = SceneEntry(
    name="slope",
    doc="the slope of uniform thickness (section IV) and the shaken layer",
    declaration="natmetric.scenes.slope.declaration:scene",
    kernels=(("slope_kernel", "natmetric.scenes.slope.model:kernel_spec"),),
    commands="natmetric.scenes.slope.cli:add_commands",
    derive="natmetric.scenes.slope.cli:derive",
)

SHAKEN = SceneEntry(
    name="shaken_layer",
    doc="the slope's layer shaken along x (natmetric slope --omega W)",
    declaration="natmetric.scenes.slope.declaration:shaken_scene",
)

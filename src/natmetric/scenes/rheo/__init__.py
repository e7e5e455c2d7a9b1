"""The rheometer's protocols on the model, fitting it to data, and the memory it predicts."""

from natmetric.scenes.entry import SceneEntry

ENTRY = SceneEntry(
    name="rheo_rate",
    doc="3-D simple shear at an imposed rate (flow curve, startup, relaxation)",
    declaration="natmetric.scenes.rheo.declaration:rate_scene",
    kernels=(
        ("rheo_rate_kernel", "natmetric.scenes.rheo.declaration:rate_kernel_spec"),
        ("rheo_oscillation_kernel", "natmetric.scenes.rheo.declaration:oscillation_kernel_spec"),
        ("rheo_stress_kernel", "natmetric.scenes.rheo.declaration:stress_kernel_spec"),
    ),
    commands="natmetric.scenes.rheo.cli:add_commands",
)
OSCILLATION = SceneEntry(
    name="rheo_oscillation",
    doc="3-D simple shear oscillating (SAOS, LAOS)",
    declaration="natmetric.scenes.rheo.declaration:oscillation_scene",
)
STRESS = SceneEntry(
    name="rheo_stress",
    doc="3-D simple shear at an imposed stress (creep)",
    declaration="natmetric.scenes.rheo.declaration:stress_scene",
)

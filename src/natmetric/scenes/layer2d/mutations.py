"""The mutations of this scene's code that its tests must catch (tools/mutate.py runs them).

Each is one textual change to one file (paths from the repository root), with the
reason it matters; ``tests`` are run first.  These edit the committed 2-D kernel.
"""

MUTATIONS = (
    {
        "key": "mpm-law-apic-gradient",
        "path": "src/natmetric/generated/layer2d_kernel.py",
        "old": "_law(q[p, 0], q[p, 1], q[p, 2], l11, l12, l21, l22,",
        "new": "_law(q[p, 0], q[p, 1], q[p, 2], c11, c12, c21, c22,",
        "reason": "the law driven by APIC's affine C, not the B-splines' velocity gradient: "
                  "the two rows of points in a cell shear at different rates",
        "tests": ("tests/scenes/layer2d/test_layer2d.py",),
    },
    {
        "key": "mpm-wall-parabola-ghosts",
        "path": "src/natmetric/generated/layer2d_kernel.py",
        "old": "return 2.0 * wall - v1, 2.0 * wall - v2",
        "new": "return 8.0 / 3.0 * wall - 2.0 * v1 + v2 / 3.0, 8.0 * wall - 9.0 * v1 + 2.0 * v2",
        "reason": "the ghost rows on the parabola through the wall's value and the rows' "
                  "values, read as point values: the B-spline field then misses the wall's "
                  "condition at z = 0 (a sinking plug's W there is a third of its speed)",
        "tests": ("tests/scenes/layer2d/test_layer2d.py",),
    },
    {
        "key": "mpm-wall-on-a-node-row",
        "path": "src/natmetric/generated/layer2d_kernel.py",
        "old": "gz = z * inv + GHOST - 0.5",
        "new": "gz = z * inv + GHOST",
        "reason": "the grid's rows shifted by half a cell, so that the wall no longer lies "
                  "midway between the first row and the ghost row where its condition is "
                  "imposed",
        "tests": ("tests/scenes/layer2d/test_layer2d.py",),
    },
    {
        "key": "mpm-jbar-cells-on-rows",
        "path": "src/natmetric/generated/layer2d_kernel.py",
        "old": "int(z * inv + 0.5) + GHOST",
        "new": "int(z * inv) + GHOST",
        "reason": "J-bar over cells centred on the rows of nodes, not spanning between them: "
                  "a pattern of two cells' wavelength in the residual alpha near the wall",
        "tests": ("tests/scenes/layer2d/test_layer2d.py",),
    },
)  # fmt: skip

"""The mutations of this scene's code that its tests must catch (tools/mutate.py runs them).

Each is one textual change to one file (paths from the repository root), with the
reason it matters; ``tests`` are run first.  These two edit the committed 2-D kernel.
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
        "key": "mpm-wall-odd-image",
        "path": "src/natmetric/generated/layer2d_kernel.py",
        "old": "gv[i, GHOST - 1, comp] = 3.0 * wall - 3.0 * v1 + v2",
        "new": "gv[i, GHOST - 1, comp] = 2.0 * wall - v1",
        "reason": "the ghost velocity below a wall as an odd image: the velocity's curvature "
                  "forced to zero at the wall, alpha there 2 % low",
        "tests": ("tests/scenes/layer2d/test_layer2d.py",),
    },
)  # fmt: skip

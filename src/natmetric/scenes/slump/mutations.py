"""The mutations of this scene's code that its tests must catch (tools/mutate.py runs them).

Each is one textual change to one file (paths from the repository root), with the
reason it matters; ``tests`` are run first.
"""

MUTATIONS = (
    {
        "key": "slump-arrest",
        "path": "src/natmetric/scenes/slump/flow.py",
        "old": "x_f=h_max * h_max / (2.0 * B)",
        "new": "x_f=h_max * h_max / (4.0 * B)",
        "reason": "the arrested runout of lubrication theory with a wrong base stress balance",
        "tests": ("tests/scenes/slump/test_slump.py",),
    },
    {
        "key": "plane-j-tolerance",
        "path": "src/natmetric/studies/plane.py",
        "old": "J_TOLERANCE = 0.1",
        "new": "J_TOLERANCE = 10.0",
        "reason": "a paste compressed by 10 % or more reported as an incompressible result",
        "tests": ("tests/scenes/slump/test_slump.py",),
    },
    {
        "key": "plane-reach",
        "path": "src/natmetric/studies/plane.py",
        "old": "x_hi, nxper = L + reach[0], 0",
        "new": "x_hi, nxper = L + 10 * reach[0], 0",
        "reason": "a particle past the asked reach not flagged (the grid silently larger)",
        "tests": ("tests/scenes/slump/test_slump.py",),
    },
    {
        "key": "plane-yield-stress",
        "path": "src/natmetric/studies/plane.py",
        "old": "return yield_ * math.sqrt(4.0 + y2) / (2.0 + y2)",
        "new": "return yield_",
        "reason": "the yield stress in shear taken as sigma_Y (3 Y^2/8 too high)",
        "tests": ("tests/scenes/slump/test_slump.py",),
    },
    {
        "key": "mpm-wall-mean-without-its-mirror",
        "path": "src/natmetric/generated/slump_kernel.py",
        "old": "held[GHOST + k, 1] += held[GHOST - k, 1]",
        "new": "held[GHOST + k, 1] += 0.0 * held[GHOST - k, 1]",
        "reason": "the wall's quadrature next to the symmetry line without the mirror "
                  "image's share: the mean traction there too large",
        "tests": ("tests/numerics/test_mpm.py",),
    },
)

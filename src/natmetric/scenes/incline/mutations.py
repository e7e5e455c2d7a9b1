"""The mutations of this scene's code that its tests must catch (tools/mutate.py runs them).

Each is one textual change to one file (paths from the repository root), with the
reason it matters; ``tests`` are run first.
"""

MUTATIONS = (
    {
        "key": "incline-yield-thickness",
        "path": "src/natmetric/scenes/incline/flow.py",
        "old": "h_f = tau / g_x",
        "new": "h_f = tau / gravity",
        "reason": "the yield thickness from the whole weight, not its component along the wall",
        "tests": ("tests/scenes/incline/test_incline.py",),
    },
    {
        "key": "incline-middle",
        "path": "src/natmetric/scenes/incline/flow.py",
        "old": "MIDDLE = (1 / 3, 2 / 3)",
        "new": "MIDDLE = (0.0, 2 / 3)",
        "reason": "the thickness measured over the thick tail, not away from the ends",
        "tests": ("tests/scenes/incline/test_incline.py",),
    },
    {
        "key": "incline-balance-pull-sign",
        "path": "src/natmetric/scenes/incline/flow.py",
        "old": "+ g_z * h * slope - grad",
        "new": "+ g_z * h * slope + grad",
        "reason": "a layer hanging from the paste upslope of it (dT/dx < 0) balanced as if "
                  "pushed: it would stop thinner than the wall can hold, not thicker",
        "tests": ("tests/scenes/incline/test_incline.py",),
    },
    {
        "key": "incline-balance-normal-gravity",
        "path": "src/natmetric/scenes/incline/flow.py",
        "old": "g_x, g_z = gravity * math.sin(angle), gravity * math.cos(angle)",
        "new": "g_x, g_z = gravity * math.sin(angle), gravity * math.sin(angle)",
        "reason": "the surface's push from the weight along the slope, not normal to it "
                  "(the same at 45 degrees only)",
        "tests": ("tests/scenes/incline/test_incline.py",),
    },
    {
        "key": "mpm-supply-adds-to-the-flow",
        "path": "src/natmetric/generated/incline_kernel.py",
        "old": "gv[i, j, 0] = f * drive[j]",
        "new": "gv[i, j, 0] += f * drive[j]",
        "reason": "a supply's reservoir driven at the profile on top of its own flow under "
                  "gravity: it feeds more than the steady layer's flux",
        "tests": ("tests/studies/test_plane_inflow.py",),
    },
)

"""The mutations of this scene's code that its tests must catch (tools/mutate.py runs them).

Each is one textual change to one file (paths from the repository root), with the
reason it matters; ``tests`` are run first.
"""

MUTATIONS = (
    {
        "key": 'drying-rest-det',
        "path": 'src/natmetric/scenes/drying/flow.py',
        "old": '        c = (1.0 / bzz - (rxx * ryy - rxy**2)) / along',
        "new": '        c = 0.0 * along',
        "reason": "the history brought to rest without restoring det b = 1 (the scheme's drift)",
        "tests": ('tests/scenes/drying/test_drying.py',),
    },
    {
        "key": 'crack-frame',
        "path": 'src/natmetric/scenes/drying/flow.py',
        "old": '    return mean + radius, mean - radius, 0.5 * np.arctan2(2 * sxy, sxx - syy)',
        "new": '    return mean + radius, mean - radius, 0.5 * np.arctan2(2 * sxy, syy - sxx)',
        "reason": 'the crack normal read in the wrong frame (x and y exchanged)',
        "tests": ('tests/scenes/drying/test_drying.py',),
    },
    {
        "key": 'crack-onset',
        "path": 'src/natmetric/scenes/drying/flow.py',
        "old": '    hit = np.nonzero(top >= case.strength)[0]',
        "new": '    hit = np.nonzero(top >= 2 * case.strength)[0]',
        "reason": 'cracks at twice the tensile strength',
        "tests": ('tests/scenes/drying/test_drying.py',),
    },
    {
        "key": 'predict-held',
        "path": 'src/natmetric/scenes/drying/predict.py',
        "old": '    if held and not accept_unidentified:',
        "new": '    if False:',
        "reason": 'a prediction from parameters the data do not determine, given without a word',
        "tests": ('tests/scenes/drying/test_predict.py',),
    },
    {
        "key": 'thickness-onset',
        "path": 'src/natmetric/scenes/drying/flow.py',
        "old": 'thickness_onset=math.exp(-3.0 * case.dry_rate * t_on)',
        "new": 'thickness_onset=math.exp(-case.dry_rate * t_on)',
        "reason": 'the thickness at onset as exp(-R t) instead of exp(-3 R t) (det(g_nat g^-1) = 1)',
        "tests": ('tests/scenes/drying/test_drying.py',),
    },
    {
        "key": 'drying-K-det',
        "path": 'src/natmetric/generated/drying_kernel.py',
        "old": 'K = 3*det_b**(2/3)/tr_adj_b',
        "new": 'K = 3/tr_adj_b',
        "reason": "(r3): the drying kernel's K without its det b factor (right only on det b = 1)",
        "tests": ('tests/scenes/drying/test_drying.py',),
    },
    {
        "key": 'predict-slope-cos',
        "path": 'src/natmetric/scenes/drying/predict.py',
        "old": 'forcing = rho * G * math.sin(math.radians(exp.angle))',
        "new": 'forcing = rho * G * math.cos(math.radians(exp.angle))',
        "reason": 'a slope driven by the normal gravity g cos(theta) instead of G_x = g sin(theta)',
        "tests": ('tests/scenes/drying/test_predict.py',),
    },
    {
        "key": 'shrink-step',
        "path": 'src/natmetric/scenes/drying/flow.py',
        "old": 'MAX_SHRINK_STEP = 1e-3',
        "new": 'MAX_SHRINK_STEP = 1e-1',
        "reason": 'fast drying taken in steps of 10 % shrinkage (the onset not resolved)',
        "tests": ('tests/scenes/drying/test_drying.py',),
    },
    {
        "key": 'onset-midpoint',
        "path": 'src/natmetric/scenes/drying/flow.py',
        "old": 'w = (case.strength - a) / (c - a) if c > a else 1.0',
        "new": 'w = 0.5',
        "reason": 'the crack onset put half-way between the samples around it, not where the tension reaches sigma_c',
        "tests": ('tests/scenes/drying/test_drying.py',),
    },
    {
        "key": 'deposit-wall-alpha',
        "path": 'src/natmetric/scenes/drying/deposit.py',
        "old": '    alpha_wall = np.where(wall, alpha[:, 0], np.nan)',
        "new": '    alpha_wall = np.where(wall, alpha[:, -1], np.nan)',
        "reason": "the deposit's residual alpha at the wall read at the top of the grid instead",
        "tests": ('tests/scenes/drying/test_deposit.py',),
    },
    {
        "key": 'deposit-embedding',
        "path": 'src/natmetric/scenes/drying/deposit.py',
        "old": '    out[0], out[1], out[2], out[4] = rows[:, 0], 1.0, rows[:, 1], rows[:, 2]',
        "new": '    out[0], out[1], out[2], out[4] = rows[:, 0], 1.0, rows[:, 1], 0.0',
        "reason": "the deposit dried without the shear it holds (b_xz dropped before rest)",
        "tests": ('tests/scenes/drying/test_deposit.py',),
    },
)

"""The problem data a generated integrator takes, grouped, and its status codes.

Grouping follows pyclaw's ``state.problem_data``: an integrator takes the
state, one :class:`ColumnProblem` (or :class:`OdeProblem`) with everything
fixed for the run, the window of steps, and one recorder of what is sampled.
The namedtuples are numba-compatible and live in an importable module so that
the on-disk cache of a generated integrator can name their types.
"""

from __future__ import annotations

import math
from collections import namedtuple

OK, NON_FINITE, RUNAWAY, CFL_EXCEEDED, UNRESOLVED = 0, 1, 2, 3, 4
STATUS = {OK: "ok", NON_FINITE: "non-finite", RUNAWAY: "runaway", CFL_EXCEEDED: "cfl-exceeded",
          UNRESOLVED: "unresolved"}  # fmt: skip

#: Richtmyer's scheme is stable for Courant numbers up to 1.
CFL_LIMIT = 1.0
#: Steps between the checks for non-finite values, runaway and the Courant number
#: (each costs as much as a third of a step; an instability or a NaN that starts
#: between two checks is caught at the next, a few steps later, before any output).
CHECK_EVERY = 8


#: The most steps a run may take (about half an hour for a 0-D scene, hours for a
#: column) and the most node updates (steps times nodes: hours at about 5e7 node
#: updates per second on one core): beyond them a run is refused before it starts,
#: not left running for days.
MAX_STEPS = 10**8
MAX_NODE_STEPS = 10**11
#: The most RK4 steps of one homogeneous run (about a minute of RK4).
MAX_ODE_STEPS = 2 * 10**7
#: The largest phase a scheduled forcing (a sine, a scene's formula) may advance in one
#: step, omega dt: 16 steps per period.  A coarser step aliases the forcing (a shaking
#: at omega and at omega + 2 pi k/dt give the same run), so it is refused or refined.
MAX_PHASE_STEP = math.pi / 8
#: The most cases one sweep takes (a grid or a file beyond it is refused before any is
#: built: 1e5 cases are hours on a few cores, and each holds memory until it is run).
MAX_CASES = 100_000
#: A field beyond this magnitude is a runaway: the run stops there (status "runaway").
RUNAWAY_LIMIT = 1e6
#: The default Courant number of a column: close to the scheme's limit of 1, where
#: Lax-Wendroff's dispersion error is smallest (the residual alpha of thin layers has
#: half the error at 0.95 as at 0.8, measured), with a margin for alpha down to -0.1
#: (wave speed e^{-alpha/2} > 1; past it the run stops with cfl-exceeded).
DEFAULT_CFL = 0.95
#: Cells across a column: the boundary closure needs three nodes per side; a declared
#: column's default, the slope's default-accuracy grid outside its unsteady regime.
MIN_CELLS, MAX_CELLS = 8, 100_000
DEFAULT_CELLS = 45
#: The most values a run keeps of its samples (400 MB of floats): beyond it a run is
#: refused before it starts rather than exhausting memory.
MAX_SAMPLE_VALUES = 50_000_000
#: tau0 between the samples a run keeps of its fields and histories.
SAMPLE_INTERVAL = 0.05
#: The RK4 step of a homogeneous scene (tau0): RK4's error at it is far below what any
#: observable is read to (the planar extension's closed form holds to 1e-10).
ODE_DT = 0.005
#: Node updates per call of a compiled column integrator (about 0.05 s): between calls
#: Python sees signals, so Ctrl-C stops a run at once.  Chunks do not change the result.
CHUNK_NODE_STEPS = 2_000_000


def check_steps(t_end: float, dt: float, why: str, limit: int = MAX_ODE_STEPS) -> int:
    """The steps t_end/dt, or an error saying that ``why`` (the inputs behind t_end and
    dt) asks for more than ``limit`` (a homogeneous run's MAX_ODE_STEPS by default)."""
    steps = t_end / dt
    if not steps <= limit:
        from natmetric.errors import NatmetricInputError

        raise NatmetricInputError(
            f"{why} needs {steps:.3g} steps of {dt:.3g}; at most {limit:.0e} are taken"
        )
    return math.ceil(steps)


def time_grid(t_end: float, dt_max: float) -> tuple[float, int]:
    """(dt, steps): the fewest equal steps of at most ``dt_max`` that end exactly at t_end."""
    n_steps = max(1, math.ceil(t_end / dt_max - 1e-9))
    return t_end / n_steps, n_steps


ColumnProblem = namedtuple(
    "ColumnProblem",
    "dz dt p_on p_off schedule sched limit",
)
ColumnProblem.__doc__ = """What a column run holds fixed.

dz, dt: node spacing and time step; p_on, p_off: kernel parameters with the
forcing fully on and off, each step using p_off + f(t) (p_on - p_off);
schedule: the index of f in the generated module's SCHEDULES, sched its
parameters; limit: a field beyond it is a runaway.  The boundary conditions are
the generated module's own (``apply_boundary``).
"""

ColumnRecord = namedtuple(
    "ColumnRecord", "sample_every watch history snap_steps snaps kinds budget"
)
ColumnRecord.__doc__ = """What a column run records.

Every ``sample_every`` steps: the max over nodes of field ``watch`` in
history[0], its value at node 0 in history[1] and (if history has more rows)
field f at the top in history[2 + f]; q into snaps[k] at step snap_steps[k];
the energy budget: depth integrals of each density, integrated in time where
kinds is 1 ("rate") and taken at the last step where it is 0 ("state"); an
empty budget skips the energy densities.
"""

OdeProblem = namedtuple("OdeProblem", "dt p_on p_off schedule sched sample_every limit")
OdeProblem.__doc__ = """What a homogeneous (0-D) run holds fixed: the step, the parameters
on and off with the forcing schedule (as in :class:`ColumnProblem`), the
sampling interval in steps and the runaway limit."""

#: 2-D label scenes (natmetric.numerics.mpm): material points per grid cell along each
#: direction; grid cells across the height (default, and the range accepted); the
#: Courant number of the fastest (the pressure) wave; the most material points of a run
#: (memory: a few hundred bytes each, per sample); output times per run (default)
PPC = 2
DEFAULT_CELLS_2D, MIN_CELLS_2D, MAX_CELLS_2D = 16, 4, 256
MPM_CFL = 0.3
MAX_PARTICLES = 400_000
DEFAULT_SAMPLES = 100
#: below this many material points a 2-D run uses one thread: each step opens two short
#: parallel regions, whose start and barriers cost more than the work they share
#: (measured by `natmetric bench`: 2 threads were slower than 1 at 1440 points)
PARALLEL_MIN_POINTS = 50_000
#: the grids the particles are scattered into, summed after (one per thread, at most this
#: many threads sharing the scatter): fixed, so that a run's numbers do not depend on how
#: many threads ran it
P2G_CHUNKS = 2

#: A 2-D label scene's material points (natmetric.numerics.mpm): positions x [n, 2],
#: velocities v [n, 2], affine velocity fields C [n, 4] (APIC; the velocity gradient),
#: the fields q [n, 3] (b_xx, b_zz, b_xz), the volume ratio J [n], the deformation
#: gradient F [n, 4] and the mass m [n] and volume V [n] at t = 0.
PlaneParticles = namedtuple("PlaneParticles", "x v C q J F m V")
#: Its background grid: mass and momentum per thread ``nodes`` [threads, nx, nz, 3],
#: per thread ``held`` [threads, nx, 2] on each node column the ghost row's shear moment
#: and the first cell's wall quadrature Q (under the wall's mean traction, the traction
#: is their ratio), the node
#: velocities ``velocity`` [nx, nz, 2], the cells' J-bar sums ``cells``
#: [nx, nz, 2]; ``geom`` (dx, x_lo, kappa, zeta_b, cfl, j_tol, z_hi, x_hi, the supply's
#: ramp time), ``conf``
#: (periodic, periodic cells, the wall's kinds for U and W, symmetry, P2G_CHUNKS, the
#: supply's node columns: 0 without one, the wall's traction: 0 the points' sum, 1 their
#: mean) and the wall conditions ``walls`` [2, 3] (a, c, e
#: of a f + c f' + e = 0 for U and W), ``wall`` [nx, 2] the wall's values of U and W at
#: the last step, and ``drive`` [nz] the supply's U on each row of nodes.
PlaneGrid = namedtuple("PlaneGrid", "nodes held velocity cells geom conf walls wall drive")
#: What a 2-D run reads and records: the scene's parameters ``p``, its schedule (the
#: index ``kind`` and parameters ``sched``), ``clock`` [t, dt], ``budget`` [work,
#: plastic, bulk, wall, largest speed], ``report`` [particle, reason] when unresolved,
#: and per-particle scratch: ``released`` energy and ``flags``.
PlaneRecord = namedtuple("PlaneRecord", "p kind sched clock budget report released flags")

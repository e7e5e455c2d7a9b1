"""natmetric.scenes.drying.deposit: a release on an incline, its deposit's fields along x
against hand-made states, the shallow-layer theory and the switch-off, and its drying
x by x."""

import math
from types import SimpleNamespace

import numpy as np
import pytest

from natmetric.errors import NatmetricInputError
from natmetric.scenes.drying.deposit import (
    Deposit,
    DepositCracks,
    _creep,
    along_x,
    dry_deposit,
    embedded,
    extensional_alpha,
    release,
    switch_off,
)
from natmetric.scenes.drying.flow import DryingCase
from natmetric.studies.plane import shear_yield_stress


def _slab(a: float = 0.04, length: float = 4.0, h: float = 0.5, n: int = 32, rows: int = 8):
    """Material points filling 0 <= x <= length, 0 <= z <= h in a stretched state (pure
    extension along x: b_xx = e^2a, b_zz = e^-2a, alpha = 2a), each holding its area."""
    xs = (np.arange(n) + 0.5) * length / n
    zs = (np.arange(rows) + 0.5) * h / rows
    x, z = np.meshgrid(xs, zs, indexing="ij")
    b = (np.full(x.shape, math.exp(2 * a)), np.full(x.shape, math.exp(-2 * a)),
         np.zeros(x.shape))  # fmt: skip
    return x, z, b, length * h / x.size


def test_a_uniformly_stretched_slab_gives_its_alpha_and_tension_at_every_x():
    x, z, b, area = _slab()
    edges = np.arange(-1.0, 5.5, 0.25)
    f = along_x(x, z, b, edges, 0.125, area)
    inside = (edges[:-1] >= 0.25) & (edges[1:] <= 3.75)  # each bin joined with its neighbours
    assert f["alpha_wall"][inside] == pytest.approx(0.08)
    assert f["alpha_max"][inside] == pytest.approx(0.08)
    assert f["tension_wall"][inside] == pytest.approx(2 * math.sinh(0.08))
    # at rest already (no shear): the in-plane tension along x is b_xx - b_zz
    assert f["tension"][inside] == pytest.approx(2 * math.sinh(0.08))
    assert f["area"][inside] == pytest.approx(0.5)  # the paste's area per bin, its thickness
    assert np.isnan(f["alpha_wall"][edges[1:] < -0.3]).all()  # no paste: NaN
    assert f["area"][edges[:-1] > 4.3] == pytest.approx(0)


def test_the_largest_alpha_is_over_the_depth_and_the_wall_value_is_the_first_cell():
    x, z, b, area = _slab()
    bzz = b[1].copy()
    bzz[z > 0.4] = math.exp(-0.2)  # the top rows more stretched
    f = along_x(x, z, (1 / bzz, bzz, b[2]), np.arange(0.0, 4.25, 0.25), 0.125, area)
    assert f["alpha_max"] == pytest.approx(0.2)
    assert f["alpha_wall"] == pytest.approx(0.08)


@pytest.mark.parametrize("y", [0.03, 0.3])
def test_the_extensional_yield_alpha_is_where_a_stretch_reaches_yield(y):
    a = extensional_alpha(y)
    assert math.exp(a) + math.exp(-a) - 2 == pytest.approx(y * y)  # Eps = Y^2
    assert 2 * math.sinh(a) == pytest.approx(y * math.sqrt(4 + y * y))  # its tension
    assert a == pytest.approx(y, rel=y * y / 20)  # about Y, not Y^2


def test_the_embedding_keeps_the_plane_state_and_leaves_y_untouched():
    rows = np.array([[1.2, 1 / 1.2 + 0.01, 0.1], [1.0, 1.0, 0.0]])
    b = embedded(rows)
    assert b[1] == pytest.approx(1.0) and b[3] == pytest.approx(0) and b[5] == pytest.approx(0)
    det3 = b[0] * b[1] * b[2] - b[4] ** 2 * b[1]
    assert det3 == pytest.approx(rows[:, 0] * rows[:, 1] - rows[:, 2] ** 2)


def test_the_switch_off_column_keeps_its_residual_alpha_as_the_paper_reports_it():
    out = switch_off(2.0, 0.36, 0.3)  # rho G_x H / sigma_Y = 1.2, inside (*r)'s range
    assert out["status"] == "ok" and out["fit_in_range"]
    assert out["fit"] == pytest.approx(0.09 * (0.75 * 1.2 - 0.2))
    # Fig. A2: the computed residual alpha scatters about (*r) by a few hundredths of Y^2
    assert abs(out["alpha_max"] - out["fit"]) < 0.25 * 0.09
    assert out["tension_wall"] == pytest.approx(2 * math.sinh(out["alpha_wall"]))


@pytest.fixture(scope="module")
def early():
    """The default slow, shallow release to t = 400, on 4 cells (about 15 s)."""
    return release(t_end=400.0, samples=20, cells=4)


def test_the_release_runs_out_as_the_shallow_layer_theory_says_early_on(early):
    cmp = early.comparison()
    assert early.run.status == "ok"
    assert abs(cmp["runout_error"]) < 0.03  # the front: 14.88 against 14.84 at t = 500 (4 cells)
    assert abs(cmp["height_error"]) < 0.15
    assert early.theory_status == "ok"
    summary = early.summary()
    assert summary["lubrication"]["front"] == pytest.approx(cmp["front"])
    assert summary["run"]["area_drift"] < 1e-3


def test_a_release_still_moving_is_not_a_deposit_and_is_not_dried(early):
    assert early.regime == "moving" and early.summary()["front_creep"] > 0.01
    with pytest.raises(NatmetricInputError, match="not frozen"):
        dry_deposit(early, DryingCase(dry_rate=0.01, strength=0.2, yield_=0.05))


def test_the_release_refuses_a_block_without_yield_stress_or_one_that_runs_away():
    with pytest.raises(NatmetricInputError, match="yield"):
        release(yield_=0.0, t_end=1.0, cells=4)
    with pytest.raises(NatmetricInputError, match="runs away"):
        release(gravity=6.0, angle=1.2, t_end=1.0, cells=4)


def _deposit_of(a: float) -> Deposit:
    """A frozen deposit made by hand: the stretched slab of :func:`_slab`."""
    x, z, b, area = _slab(a)
    edges = np.arange(-1.0, 5.5, 0.25)
    f = along_x(x, z, b, edges, 0.125, area)
    centres = edges[:-1] + 0.125
    thick = np.where(f["area"] > 0, f["area"], np.nan)
    return Deposit(run=None, h0=0.5, length=4.0, yield_=0.05, g_x=0.1, x=centres,
                   thickness=thick, alpha_wall=f["alpha_wall"], alpha_max=f["alpha_max"],
                   tension_wall=f["tension_wall"], tension=f["tension"], theory=thick,
                   theory_status="ok", fronts=np.array([4.0]), switch_off={},
                   regime="frozen", columns={n: f[n] for n in ("rows", "count", "z")})


def test_a_deposit_stretched_along_x_cracks_across_the_flow_and_one_at_rest_isotropically():
    # the strength below the extensional yield Y sqrt(4 + Y^2) = 0.1, which caps the
    # drying's tension, and above the stretch's own 2 sinh(0.02) = 0.04
    drying = DryingCase(dry_rate=0.01, strength=0.07, yield_=0.05)
    stretched = dry_deposit(_deposit_of(0.01), drying)
    assert stretched.summary()["crack_normals"] == {"x": 1.0}
    assert stretched.summary()["first_crack_normal"] == "x"
    assert len(stretched.x) == 18  # every bin of paste and its two neighbours (SPAN)
    rest = dry_deposit(_deposit_of(0.0), drying, columns=5)
    assert rest.summary()["crack_normals"] == {"isotropic": 1.0}
    assert len(rest.x) <= 5  # every k-th column when there are more
    rows = stretched.rows()
    assert rows[0]["sigma_xx_onset"] == pytest.approx(0.07)  # the strength reached


def test_the_table_runs_each_case_through_the_sweep_store_and_resumes(tmp_path):
    from natmetric.scenes.drying.memory_table import read_table, run_table, table_cases

    cases = table_cases(quick=True, t_end=20.0, xs=(1.5,))
    (case,) = cases
    assert case["forcing"] == pytest.approx(1.5 * 0.05)
    assert case["gravity"] * math.sin(case["angle"]) * case["h"] == pytest.approx(0.075)
    out = tmp_path / "table.csv"
    first = run_table(cases, out, jobs=1)
    assert (first.written, first.failed) == (1, 0)
    (row,) = read_table(out)
    assert row["regime"] == "moving" and row["status"] == "ok"  # 20 tau0: still flowing
    assert row["fit"] == pytest.approx(0.0025 * (0.75 * 1.5 - 0.2))
    assert row["alpha_max_over_switch_off"] == pytest.approx(
        row["alpha_max_mean"] / row["switch_off_alpha_max"])
    again = run_table(cases, out, jobs=1, resume=True)
    assert (again.written, again.already) == (0, 1)  # nothing run twice


def test_the_supply_cut_table_runs_its_cases_with_their_own_times(tmp_path):
    from natmetric.scenes.drying.memory_table import read_table, run_table, table_cases

    (case,) = table_cases(history="supply-cut", quick=True, xs=(2.5,), cells=4, t_end=300.0)
    assert case["t_cut"] == 60.0  # 43 / its steady wall rate 0.80, rounded up to 10
    assert case["gravity"] * math.sin(case["angle"]) * case["h"] == pytest.approx(0.75)
    (release_case,) = table_cases(quick=True, xs=(1.5,))
    assert "history" not in release_case  # a release's store key as before
    out = tmp_path / "fed.csv"
    assert run_table([case], out, jobs=1).failed == 0
    (row,) = read_table(out)
    assert row["history"] == "supply-cut" and row["status"] == "ok"
    assert row["runout_error"] is None and row["far_layer2d_error"] < -0.1  # 4 cells
    assert row["alpha_max_over_switch_off"] == pytest.approx(
        row["alpha_max_mean"] / row["switch_off_alpha_max"])


def test_the_command_and_the_function_feed_the_same_layer_by_default():
    import inspect

    from natmetric.scenes.drying.deposit import supply_cut
    from natmetric.scenes.drying.params import SUPPLY

    defaults = {n: p.default for n, p in inspect.signature(supply_cut).parameters.items()}
    for name, param in SUPPLY.items():
        assert defaults["yield_" if name == "yield" else name] == param.default, name


def test_the_command_and_the_function_release_the_same_block_by_default():
    import inspect

    from natmetric.scenes.drying.params import RELEASE

    defaults = {n: p.default for n, p in inspect.signature(release).parameters.items()}
    for name, param in RELEASE.items():
        assert defaults["yield_" if name == "yield" else name] == param.default, name


def test_the_front_creep_is_over_the_last_tenth_of_the_run_and_unknown_with_few_samples():
    times = np.linspace(0.0, 100.0, 11)
    fronts = 10.0 + np.array([0, 5, 7, 8, 8.5, 8.8, 9.0, 9.1, 9.15, 9.18, 9.2])
    assert _creep(fronts, times, 10.0) == pytest.approx(0.02 / 9.2)  # 90 to 100 tau0
    assert math.isnan(_creep(fronts[:2], times[:2], 10.0))  # two samples: not known
    # no sample in the last tenth before the last one: not known (four samples, evenly)
    assert math.isnan(_creep(fronts[:4], times[:4], 10.0))
    late = np.array([0.0, 1.0, 2.0, 2.1])  # one at 2.0 >= 0.9 * 2.1
    assert _creep(fronts[:4], late, 10.0) == pytest.approx(1 / 8)


def test_a_deposit_with_no_column_two_rows_thick_dries_nowhere_and_says_so():
    empty = DepositCracks(x=np.zeros(0), results=[])
    assert empty.summary() == {"columns": 0, "crack_normals": {}, "first_crack_x": None,
                               "first_crack_normal": None, "first_t_onset": None}


@pytest.fixture(scope="module")
def fed():
    """The Fig. E material's supply-fed layer on 8 cells, cut at t = 100, to t = 200."""
    from natmetric.scenes.drying.deposit import supply_cut

    return supply_cut(cells=8, kappa=200.0, t_end=200.0, samples=20)


def test_a_fed_layer_far_from_its_ends_is_the_steady_column_and_drains_after_the_cut(fed):
    far = fed.far_field
    s_w = fed.g_x * fed.h0
    assert far["alpha_wall_steady"] == pytest.approx(-0.5 * math.log(1 - s_w * s_w))
    # the column started up the same way is steady by t_cut = 100 (0.06 %)
    assert far["alpha_wall_column"] == pytest.approx(far["alpha_wall_steady"], rel=2e-3)
    assert far["thickness"] == pytest.approx(fed.h0, rel=0.02)  # fed at the steady flux
    # 8 cells do not resolve the wall's alpha (the periodic layer on them is 14 % low): said
    assert far["grid_resolves_wall"] is False and far["layer2d_error"] < -0.1
    # after the cut the layer drains toward H_f = tau_Y/(rho G_x) from above
    h_f = shear_yield_stress(0.3) / fed.g_x
    assert far["yield_thickness"] == pytest.approx(h_f)
    assert h_f < far["frozen_thickness"] < 0.9 * fed.h0
    # the far window 100 tau0 after the cut: thinning, as the kinematic drain's fan says
    # (measured 3.40 against 3.28 on these 8 cells)
    assert 1.2 * h_f < far["drain_far_thickness"] < 0.8 * far["thickness"]
    assert far["frozen_far_thickness"] == pytest.approx(far["drain_far_thickness"], rel=0.1)
    # the far window's wall cell is filled evenly (the crowding is the front's paste)
    assert 0.9 < far["frozen_far_quadrature"] < 1.1
    wall = fed.summary()["wall"]
    assert wall["quadrature_max"] > wall["quadrature_mean"] and "crowded_patches" in wall
    summary = fed.summary()
    assert summary["history"] == "supply-cut" and "lubrication" not in summary
    assert summary["forcing_ratio"] == pytest.approx(2.0, rel=1e-3)


def test_a_fed_layers_deposit_has_its_fields_where_the_cut_left_paste(fed):
    k = fed.run.reached - 1
    gone = ~np.isfinite(fed.run.x[k])
    assert gone.any()  # the reservoir taken away
    tail, front = fed.extent
    assert tail >= fed.far_field["gate"] - 2 * fed.run.dx
    inside = (fed.x > tail) & (fed.x < front) & np.isfinite(fed.thickness)
    assert np.isfinite(fed.alpha_max[inside]).all() and np.isfinite(fed.tension[inside]).all()
    ds = fed.to_dataset()
    assert ds.attrs["deposit_history"] == "supply-cut" and "theory" not in ds
    assert ds.attrs["wall_traction"] == "sum"
    assert ds["wall_quadrature"].dims == ("x",)
    assert ds["far_field_frozen_far_thickness"].attrs["scale"] == "l0"


def test_a_fed_layer_that_cannot_be_run_is_refused():
    from natmetric.scenes.drying.deposit import supply_cut

    with pytest.raises(NatmetricInputError, match="length"):
        supply_cut(length=10.0)  # the far field 6 H past the gate outside the layer
    with pytest.raises(NatmetricInputError, match="t_cut"):
        supply_cut(t_cut=2000.0, t_end=1000.0)  # after the end
    with pytest.raises(NatmetricInputError, match="wall stress"):
        supply_cut(gravity=0.1)  # below its yield stress: it never flows


@pytest.mark.parametrize("traction", ["sum", "mean"])
@pytest.mark.parametrize("crowd", [False, True])
def test_the_walls_traction_is_the_first_cells_stress_summed_by_wall_share_or_its_mean(
        crowd, traction):  # fmt: skip
    """One step of the solver's transfers (p2g, then the wall's fold in grid_update) from
    rest under a uniform shear stress: the x-momentum the grid gains is the wall's
    traction, to rounding.  Summed, it is -dt sum V tau_xz wall_share(z)/dx: the paste's
    own stress over the wall's length where the first cell's points lie on the solver's
    lattice (the quadrature 1), more where they crowd toward the wall (1.63).  Their
    mean (the Shepard normalisation by the quadrature the kernel keeps in held[:, 1]) is
    the paste's own stress however they lie."""
    from natmetric.declaration.registry import committed_kernel, declared
    from natmetric.numerics.mpm import GHOST
    from natmetric.scenes.drying.deposit import wall_share
    from natmetric.studies.plane import _particles

    sc = declared("layer2d")
    vals = sc.values({"h": 1.0, "width": 2.0, "forcing": 0.0, "yield": 0.3, "t_star": 10.0,
                      "kappa": 200.0, "t_end": 1.0})  # fmt: skip
    kernel = committed_kernel(sc).module
    P, G, _, _, dx, _, _ = _particles(kernel, sc, vals, 4, (1.0, 0.5),
                                      wall_traction=traction)  # fmt: skip
    s = 0.2  # uniform simple shear, det b = 1
    P.q[:, 0] = P.q[:, 1] = math.sqrt(1 + s * s)
    P.q[:, 2] = s
    if crowd:  # the first cell's points pressed toward the wall, unevenly
        first = P.x[:, 1] < dx
        P.x[first, 1] = np.random.default_rng(1).uniform(0.0, 0.5 * dx, first.sum())
    J = 0.98  # compressed: the Kirchhoff stress J sigma, the area V J
    P.J[:] = J
    dt = 1e-3
    kernel.p2g(P, G, dt)
    kernel.grid_update(G, dt, 0.0, 0.0, 0.0)
    impulse = float(G.nodes[0][:, GHOST:, 0].sum())
    sxz = kernel.deviatoric_stress(P.q[0, 0], P.q[0, 1], P.q[0, 2])[1]
    share = wall_share(P.x[:, 1], dx)
    summed = -dt * float(np.sum(P.V * sxz * share)) / dx
    own = -dt * sxz / J * 2.0  # the Cauchy stress over the period, 2 l0
    assert impulse == pytest.approx(summed if traction == "sum" else own, rel=1e-12)
    quadrature = float(np.sum(P.V * share)) / (dx * 2.0)
    assert float(G.held[0][:, 1].sum()) * dx / 2.0 == pytest.approx(J * quadrature, rel=1e-12)
    expected = pytest.approx(1.63, abs=0.01) if crowd else pytest.approx(1.0, rel=1e-12)
    assert quadrature == expected


def test_a_deposit_says_where_its_points_crowd_the_wall_and_the_grid_holds_it():
    """along_x's wall_quadrature: 1 on the solver's lattice of points, the crowding's factor
    where the first cell holds more points than its area (and their weight lies near the
    wall), and Deposit.wall names where it passes CROWDED."""
    from natmetric.scenes.drying.deposit import CROWDED

    cell, area = 0.25, 0.125**2
    xs = np.arange(0.0, 8.0, 0.125) + 0.0625
    zs = np.arange(0.0, 1.0, 0.125) + 0.0625
    X, Z = np.meshgrid(xs, zs, indexing="ij")
    extra_x = np.arange(5.0, 7.0, 0.125) + 0.0625  # a row more, at z = cell/4, on 5 < x < 7
    px = np.concatenate([X.ravel(), extra_x])
    pz = np.concatenate([Z.ravel(), np.full(extra_x.size, 0.0625)])
    b = (np.ones(px.size), np.ones(px.size), np.zeros(px.size))
    edges = np.arange(-1.0, 9.0 + cell, cell)
    f = along_x(px, pz, b, edges, cell, area)
    centres = 0.5 * (edges[1:] + edges[:-1])
    q = f["wall_quadrature"]
    assert q[(centres > 1) & (centres < 4)] == pytest.approx(1.0)
    # the extra row at z = cell/4 weighs 4 r (1.5 - r)^2 = 1.6875 of the lattice's 2 rows' 2
    assert q[(centres > 5.5) & (centres < 6.5)] == pytest.approx(1.0 + 1.6875 / 2)
    dep = SimpleNamespace(wall_quadrature=q, thickness=np.where(f["area"] > 0, 1.0, np.nan),
                          x=centres, h0=1.0)  # fmt: skip
    wall = Deposit.wall(dep)
    # bins of one cell, each joined with its neighbours: the crowding seen a bin wider
    assert wall["crowded_patches"] == 1 and wall["quadrature_max"] > CROWDED
    assert 4.8 < wall["crowded_from"] < 5.0 and 7.0 < wall["crowded_to"] < 7.2
    assert wall["crowded_fraction"] == pytest.approx(2.25 / 8.0, abs=0.04)


def test_the_drain_after_a_cut_is_the_kinematic_waves_centred_fan():
    """drain: the far window's thickness where dq/dh = (x - gate)/(t - t_cut) (the fan of
    the cut at the gate), the far field's thickness where the fan has not arrived, and
    down to H_f as 1/t; not at the paste's mean speed q/h < dq/dh, which would hold it
    thicker for longer."""
    from natmetric.scenes.drying.deposit import drain
    from natmetric.studies.lubrication import ShallowLayer

    layer = ShallowLayer(0.12, 0.12 / math.tan(0.3), 0.3)
    h_f = shear_yield_stress(0.3) / 0.12

    def fan(xi: float, t: float) -> float:
        far = {"gate": 10.0, "window": [10.0 + xi, 10.0 + xi], "thickness": 5.0,
               "yield_thickness": h_f}  # fmt: skip
        run = SimpleNamespace(times=np.array([0.0, 100.0, t]), reached=3)
        out = drain(SimpleNamespace(run=run, far_field=far), layer, 100.0)
        assert out["drain_far_error"] == pytest.approx(out["drain_far_thickness"] / h_f - 1)
        return out["drain_far_thickness"]

    h = fan(30.0, 1000.0)
    dh = 1e-4 * h
    speed = (layer.flux(h + dh, 0.12)[0] - layer.flux(h - dh, 0.12)[0]) / (2 * dh)
    assert speed == pytest.approx(30.0 / 900.0, rel=1e-3)
    assert layer.flux(h, 0.12)[0] / h < 0.5 * speed  # the front's speed is not the wave's
    assert 1.02 * h_f < h < 1.06 * h_f
    assert fan(1e4, 1000.0) == pytest.approx(5.0)  # beyond the fan: the far field as fed
    late = fan(30.0, 2900.0)  # near H_f, c grows as h - H_f: the excess falls as 1/t
    assert (late - h_f) == pytest.approx((h - h_f) * 900.0 / 2800.0, rel=0.15)


def test_the_fed_profile_is_the_weakly_compressed_steady_layer():
    """fed_profile: the steady layer of paste compressed by its weight, J = 1 - rho g_z
    (H - Z)/kappa, shearing at r(J sigma) (its state carries the Kirchhoff stress): the
    incompressible ShallowLayer.profile as kappa grows, its top lower and slower by
    O(rho g_z H/kappa) otherwise."""
    from natmetric.scenes.drying.deposit import fed_profile
    from natmetric.studies.lubrication import ShallowLayer

    layer = ShallowLayer(0.12, 0.12 / math.tan(0.3), 0.3)
    z = np.linspace(0.0, 5.0, 11)
    stiff = fed_profile(layer, 5.0, 1e12)
    assert stiff(z) == pytest.approx(layer.profile(5.0, z), rel=1e-6, abs=1e-12)
    soft = fed_profile(layer, 5.0, 200.0)
    squeeze = layer.g_z * 5.0 / 200.0  # |J - 1| at the wall
    top = float(layer.profile(5.0, np.array([5.0]))[0])
    # slower by more than the squeeze: the rate falls faster than the stress near yield
    assert top * (1 - 5 * squeeze) < soft(np.array([5.0]))[0] < top * (1 - 2 * squeeze)
    # the top of the compressed layer lies at int J dZ = H (1 - squeeze / 2): a plug above
    assert soft(np.array([5.0 * (1 - 0.5 * squeeze)]))[0] == pytest.approx(soft(np.array([5.0]))[0])


def test_the_command_takes_the_walls_mean_traction_and_says_so(capsys):
    """--wall-traction reaches the solver (the run's summary names it); early on, a few
    cells ahead of any crowding, the block runs out alike with either traction."""
    import json

    from natmetric.cli import main

    fronts = {}
    for traction in ("sum", "mean"):
        code = main(["deposit", "--cells", "4", "--t-end", "40", "--samples", "4",
                     "--wall-traction", traction, "--json"])  # fmt: skip
        data = json.loads(capsys.readouterr().out)
        assert code == 3 and data["regime"] == "moving"  # not frozen by t = 40
        assert data["run"]["wall_traction"] == traction
        fronts[traction] = data["lubrication"]["front"]
    assert fronts["mean"] == pytest.approx(fronts["sum"], abs=0.25)  # within a bin

"""natmetric.studies.plane: the free surface of a deposit, the yield stress in shear, walls,
and the natural metric kept at every sample."""

import numpy as np
import pytest

from natmetric.studies.plane import (
    free_surface,
    not_definite,
    pieces,
    shear_yield_stress,
    shear_yield_under_tension,
    torn_apart,
)


def _slab(n: int = 8):
    """A slab of n label columns 0.1..2.9 and two rows at z = 0.25, 0.75: its top edge is
    1.0 (the top row plus half its distance to the row below)."""
    x = np.tile(np.linspace(0.1, 2.9, n)[:, None], (1, 2))
    z = np.tile(np.array([0.25, 0.75])[None, :], (n, 1))
    return x, z


def test_the_free_surface_is_the_top_edge_bridged_and_zero_beyond_the_ends():
    x, z = _slab()
    bins = np.arange(0.0, 4.0, 0.25)
    h = free_surface(x, z, bins, 0.25)
    assert h[:12] == pytest.approx(1.0) and (h[13:] == 0).all()


def test_a_face_folded_under_the_deposit_does_not_pull_the_surface_down():
    x, z = _slab()
    # the right side, its top corner too, folded under the middle of the deposit, in a
    # bin [1.0, 1.25) that no other top-row point reaches (they are 0.4 apart)
    x[-1, :] = [1.1, 1.15]
    z[-1, :] = [0.02, 0.06]
    bins = np.arange(0.0, 4.0, 0.25)
    h = free_surface(x, z, bins, 0.25)
    inside = (bins + 0.125 > 0.1) & (bins + 0.125 < 2.5)
    assert h[inside] == pytest.approx(1.0)  # bridged over the folded face, not its 0.08


def test_a_free_left_face_sheared_down_the_slope_gives_the_surface_over_it():
    x, z = _slab()
    x += 1.0  # columns 1.1, 1.5, ...
    # the left side leans downslope: its wall point stays at 1.1, its top at 1.5
    x[0, :] = [1.1, 1.5]
    bins = np.arange(0.0, 5.0, 0.25)
    without, with_left = free_surface(x, z, bins, 0.25), free_surface(x, z, bins, 0.25, left=True)
    assert (without[:6] == 0).all()  # the top row alone starts at 1.5
    # the face: its wall point's edge at 0.9 (0.25 high), its top corner at 1.5 (1.0)
    assert with_left[3] == pytest.approx(0.25)
    assert 0.25 < with_left[4] < with_left[5] < 1.0
    assert (with_left >= without).all()  # the sides only raise the surface


def test_a_top_label_folded_under_the_paste_does_not_pull_the_surface_down():
    x, z = _slab()
    bins = np.arange(0.0, 4.0, 0.25)
    whole = free_surface(x, z, bins, 0.25)
    x[4, 1], z[4, 1] = 1.3, 0.05  # a top-row label overrun, at the wall beneath the paste
    x[4, 0] = 1.3  # the row below it there too
    h = free_surface(x, z, bins, 0.25)
    assert h[5] >= 0.25  # the bin keeps the top of its paste, not the folded label's 0.05
    assert h == pytest.approx(np.where(np.arange(len(bins)) == 5, h, whole))


def test_where_a_cut_took_labels_away_the_left_face_is_each_rows_first_label_left():
    x, z = _slab()
    x += 1.0
    x[0, :] = [1.1, 1.5]
    face = free_surface(x, z, np.arange(0.0, 5.0, 0.25), 0.25, left=True)
    # the same paste behind two label columns the cut took away: the same surface
    cut_x, cut_z = np.vstack([np.full((2, 2), np.nan), x]), np.vstack([np.full((2, 2), np.nan), z])
    assert free_surface(cut_x, cut_z, np.arange(0.0, 5.0, 0.25), 0.25, left=True) == \
        pytest.approx(face)  # fmt: skip
    # a row's labels taken further than another's: its own first label is the face
    cut_x[2, 0] = cut_z[2, 0] = np.nan  # the wall row now starts at the next column, 1.5
    h = free_surface(cut_x, cut_z, np.arange(0.0, 5.0, 0.25), 0.25, left=True)
    assert (h[:5] == 0).all() and (face[3:5] > 0).all()  # nothing left upstream of 1.25
    # the wall row's first label, now at 1.5, puts its face point at 1.3 (half its spacing
    # ahead), 0.25 high; the top row's corner lost its point below: no edge there
    assert h[5] == pytest.approx(0.25) and h[8:] == pytest.approx(face[8:])


def test_paste_in_one_piece_is_not_torn_and_a_gap_of_three_cells_tears_it():
    x, z = _slab(29)  # columns 0.1 apart, rows 0.5 apart: every cell of 0.5 holds points
    assert pieces(x, z, 0.5).max() == 0
    times = np.array([0.0, 1.0])
    xs, zs = np.stack([x, x]), np.stack([z, z])
    assert torn_apart(xs, zs, times, 0.5) == ""
    stretched = xs[1].copy()
    stretched[x > 1.5] += 0.9  # a gap of two cells: the points still share grid nodes
    assert pieces(stretched, zs[1], 0.5).max() == 0
    spaced = np.tile(np.arange(20)[:, None] * 0.6, (1, 2))  # 1.2 cells apart: whole
    assert pieces(spaced, z[:20], 0.5).max() == 0
    xs[1][x > 1.5] += 2.0  # the right part moved off by four cells
    piece = pieces(xs[1], zs[1], 0.5)
    assert piece.max() == 1 and (piece[x > 1.5] == 1).all()  # the smaller piece is 1
    said = torn_apart(xs, zs, times, 0.5)
    assert "t = 1 tau0" in said and "2 pieces" in said and "48.28%" in said


def test_a_run_whose_paste_tears_is_flagged_torn_not_ok():
    from natmetric.declaration.registry import declared
    from natmetric.studies.plane import run_plane

    # the 45 degree block at twice its yield thickness, on 4 cells: its head parts from
    # the stretched layer behind it at t = 550 (on 8 cells at t = 380)
    sc = declared("incline")
    vals = sc.values({"h": 1.0, "length": 8.0, "gravity": 0.5657, "angle": 0.7854,
                      "yield": 0.2, "kappa": 100.0, "slip": 0.0625, "t_end": 600.0})
    r = run_plane(sc, vals, 600.0, cells=4, reach=(20.0, 0.6), samples=24, committed=True)
    assert r.status == "torn" and "came apart" in r.unresolved


def test_the_yield_stress_in_shear_is_slightly_below_sigma_y():
    assert shear_yield_stress(0.2) == pytest.approx(0.2 * np.sqrt(4.04) / 2.04)
    assert shear_yield_stress(0.0) == 0.0


def test_a_wall_with_a_negative_slip_length_is_refused():
    from natmetric.declaration.registry import declared
    from natmetric.errors import NatmetricInputError
    from natmetric.studies.plane import wall_arrays

    sc = declared("slump")
    walls, kinds = wall_arrays(sc, [(0, 1, 1.0, -0.0625, 0.0), (1, 1, 1.0, 0.0, 0.0)])
    assert kinds == [1, 1] and walls[0, 1] == -0.0625  # U - slip d_U, W = 0
    with pytest.raises(NatmetricInputError, match=r"slip length -0\.1 < 0"):
        wall_arrays(sc, [(0, 1, 1.0, 0.1, 0.0)])  # U + 0.1 d_U


def test_the_walls_mean_traction_agrees_with_the_sum_on_a_uniform_layer_and_is_recorded():
    """On the periodic layer the first cell's points stay on their rows, the quadrature
    stays 1 to the paste's compression, and the wall's two tractions (WALL_TRACTIONS)
    give the same flow; an unknown one is refused by name."""
    from natmetric.declaration.registry import declared
    from natmetric.errors import NatmetricInputError
    from natmetric.studies.plane import run_plane, wall_values

    sc = declared("layer2d")
    vals = sc.values({"h": 0.8, "width": 0.4, "forcing": 0.2, "yield": 0.1, "t_star": 1e6,
                      "kappa": 100.0, "t_end": 20.0})  # fmt: skip
    runs = {t: run_plane(sc, vals, 20.0, cells=4, samples=2, committed=True,
                         wall_traction=t) for t in ("sum", "mean")}  # fmt: skip
    alpha = {t: float(wall_values(r.z, -np.log(r.fields["bzz"]))[-1]) for t, r in runs.items()}
    assert alpha["sum"] > 0.02 and alpha["mean"] == pytest.approx(alpha["sum"], rel=1e-4)
    assert runs["mean"].summary()["wall_traction"] == "mean"
    assert runs["sum"].summary()["wall_traction"] == "sum"
    with pytest.raises(NatmetricInputError, match="wall_traction must be one of sum, mean"):
        run_plane(sc, vals, 20.0, cells=4, samples=2, committed=True, wall_traction="max")


def test_the_walls_mean_traction_is_refused_where_the_wall_does_not_hold_u(monkeypatch):
    from natmetric.declaration.registry import declared
    from natmetric.errors import NatmetricInputError
    from natmetric.studies import plane

    walls, kinds = np.array([[0.0, 1.0, 0.0], [1.0, 0.0, 0.0]]), [2, 1]  # U free: U' = 0; W = 0
    monkeypatch.setattr(plane, "wall_arrays", lambda scene, conditions: (walls, kinds))
    sc = declared("layer2d")
    vals = sc.values({"h": 0.8, "width": 0.4, "t_end": 1.0})
    with pytest.raises(NatmetricInputError, match="'mean' needs a wall that holds U"):
        plane.run_plane(sc, vals, 1.0, cells=4, samples=2, committed=True,
                        wall_traction="mean")  # fmt: skip
    assert plane.run_plane(sc, vals, 1.0, cells=4, samples=2, committed=True).status == "ok"


def test_a_sample_where_b_is_not_positive_definite_is_named_with_its_time_and_labels():
    shape = (3, 2, 4)  # [time, xi, zeta]; the last sample not reached (NaN)
    fields = {"bxx": np.ones(shape), "bzz": np.ones(shape), "bxz": np.zeros(shape)}
    for f in fields.values():
        f[2] = np.nan
    times, xi, zeta = np.array([0.0, 1.0, 2.0]), np.array([0.5, 1.5]), np.arange(4) + 0.5
    assert not_definite(fields, times, xi, zeta) == ""
    fields["bxz"][1, 1, 2] = 1.5  # det b = 1 - 2.25 < 0: not a natural metric
    msg = not_definite(fields, times, xi, zeta)
    assert "t = 1 tau0" in msg and "(1.5, 2.5)" in msg


@pytest.mark.parametrize("y", [0.05, 0.2, 0.35])
def test_tension_lowers_the_shear_stress_at_yield_from_steady_shears_own(y):
    import math

    tau = shear_yield_stress(y)
    steady = 2 * tau * tau / math.sqrt(1 - tau * tau)  # b_xx - b_zz of steady shear at tau_Y
    assert shear_yield_under_tension(y, steady) == pytest.approx(tau, rel=1e-12)
    assert shear_yield_under_tension(y, 0.0) == pytest.approx(y / 2 * math.sqrt(4 + y * y))
    assert shear_yield_under_tension(y, y * math.sqrt(4 + y * y)) == pytest.approx(0, abs=1e-7)
    assert shear_yield_under_tension(y, 2 * steady) < tau  # a stretched layer yields sooner


def test_a_2d_scene_declared_with_a_natural_metric_family_runs_as_its_left_tensor():
    """The family is validated, the kernel integrates b: the same run, bit for bit."""
    import sympy as sp

    import natmetric as nm

    xi, zeta = sp.symbols("xi zeta", real=True)
    X, Z = (sp.Function(n)(xi, zeta, nm.time) for n in ("X", "Z"))
    a, b = sp.symbols("alpha beta", real=True)
    family = nm.NaturalMetricFamily(
        matrix=sp.Matrix([[sp.exp(-a), b], [b, (1 + b**2) * sp.exp(a)]]), params=(a, b))

    def heap(state, name):
        return nm.Scene(
            name=name, labels=(xi, zeta), map=(xi + X, zeta + Z), depends_on=(xi, zeta),
            velocities={X: "U", Z: "W"}, body_force=(0, -sp.Symbol("g", real=True)),
            plasticity=nm.Bingham(yield_="yield"), depth="h", width="w", state=state,
            boundary=(nm.FieldValue("U", 0.0, at="bottom"), nm.FieldValue("W", 0.0, at="bottom"),
                      nm.Symmetry(at="left"), nm.FreeSurface(at="top"),
                      nm.FreeSurface(at="right")),
            params={"h": nm.Param(0.7, "l0", "> 0"), "w": nm.Param(0.7, "l0", "> 0"),
                    "g": nm.Param(0.5714, "S/l0", "> 0"), "yield": nm.Param(0.1, "S", "[0, 1)"),
                    "kappa": nm.Param(400.0, "S", "> 0"),
                    "t_end": nm.Param(1.0, "tau0", "> 0")})  # fmt: skip

    with_family = nm.run(heap(family, "heap_family"), cells=4)
    plain = nm.run(heap(nm.LeftTensor(), "heap_plain"), cells=4)
    assert with_family.status == plain.status == "ok"
    assert np.array_equal(with_family.x, plain.x, equal_nan=True)
    assert np.array_equal(with_family.fields["bxz"], plain.fields["bxz"], equal_nan=True)

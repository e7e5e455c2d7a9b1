"""natmetric.studies.plots and the figure helpers: figures take ax=, return the Figure
and leave matplotlib's backend and pyplot alone."""

import matplotlib
import pytest
from matplotlib.figure import Figure

import natmetric as nm
from natmetric.errors import NatmetricInputError
from natmetric.scenes.slope.figures import fig_a2, slope_panels


@pytest.fixture(scope="module")
def run():
    return nm.run_slope(nm.SlopeCase(h=2, forcing=0.6, yield_=0.3, t_star=20, t_end=40),
                        history_every=2.0)  # fmt: skip


def test_figures_are_new_figures_outside_pyplot_and_the_backend_stays(run):
    before = matplotlib.get_backend()
    ds = run.to_dataset()
    for fig in (nm.plots.profiles(ds), nm.plots.spacetime(ds), nm.plots.timeseries(ds),
                slope_panels(run)):  # fmt: skip
        assert isinstance(fig, Figure) and fig.axes
    assert matplotlib.get_backend() == before
    import matplotlib.pyplot as plt

    assert plt.get_fignums() == []  # none was registered with pyplot


def test_figures_draw_in_the_callers_axes(run):
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, 2)
    ds = run.to_dataset()
    assert nm.plots.spacetime(ds, "alpha", ax=axes[0]) is fig
    assert nm.plots.profiles(ds, "U", ax=axes[1]) is fig
    assert axes[0].get_xlabel().startswith("time") and "l0" in axes[0].get_ylabel()
    panels, four = plt.subplots(1, 4)
    assert slope_panels(run, ax=four) is panels
    with pytest.raises(NatmetricInputError, match="4 Axes"):
        slope_panels(run, ax=axes)
    plt.close("all")


def test_a_space_time_diagram_needs_snapshots(run):
    single = nm.run_slope(nm.SlopeCase(h=2, forcing=0.6, yield_=0.3, t_star=20, t_end=40))
    with pytest.raises(NatmetricInputError, match="history_every"):
        nm.plots.spacetime(single.to_dataset())
    with pytest.raises(NatmetricInputError, match="no variable"):
        nm.plots.profiles(run.to_dataset(), "beta")


def test_paper_figures_take_rows_and_return_a_figure():
    rows = [{"forcing": 0.36, "yield": 0.3, "t_star": 100.0, "alpha_max_residual": 0.01}]
    assert isinstance(fig_a2(rows), Figure)

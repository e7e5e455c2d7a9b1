"""natmetric.scenes.rheo.data: natmetric's CSV and an instrument's tab- or semicolon-separated
export with its units row."""

import numpy as np
import pytest

from natmetric.errors import NatmetricInputError
from natmetric.scenes.rheo.data import read_any, read_export

#: the layout of a TRIOS text export: key/value header lines, [step] blocks each with a
#: step name, a names row, a units row and the data, instrument columns natmetric ignores
TRIOS = """Filename\tpaste.tri
Instrument name\tDHR-2
operator\tA. User
rundate\t01/02/2024
[File Parameters]
Name\tpaste
[step]
Peak hold - 1
Time\tStep time\tStress\tShear rate\tViscosity
s\ts\tPa\t1/s\tPa.s
0.1\t0.1\t30.1\t1.0\t30.1
0.2\t0.2\t30.4\t1.0\t30.4
[step]
Flow sweep - 2
Step time\tShear rate\tStress\tViscosity\tTemperature
s\t1/s\tPa\tPa.s\t°C
1\t0.1\t31.0\t310\t25.0
2\t1.0\t35.2\t35.2\t25.0
3\t10.0\t46.0\t4.6\t25.0
[step]
Amplitude sweep - 3
Oscillation strain\tStorage modulus\tLoss modulus\tAngular frequency\tTan(delta)
%\tPa\tkPa\trad/s\t
1.0\t100.0\t0.001\t10.0\t0.01
10.0\t98.0\t0.004\t10.0\t0.04
100.0\t20.0\t0.030\t10.0\t1.5
"""


def test_a_trios_export_gives_its_flow_sweep_and_amplitude_sweep_in_si_units(tmp_path):
    path = tmp_path / "paste.txt"
    path.write_text(TRIOS, encoding="utf-8")
    sets = read_export(path)
    assert [d.kind for d in sets] == ["flow-curve", "oscillation"]  # the peak hold left out
    flow, sweep = sets
    assert flow.source == f"{path}#Flow sweep - 2"
    assert list(flow.columns) == ["shear_rate", "stress"]
    assert flow.columns["stress"].tolist() == [31.0, 35.2, 46.0]
    assert sweep.columns["strain_amplitude"] == pytest.approx([0.01, 0.1, 1.0])
    assert sweep.columns["G''"] == pytest.approx([1.0, 4.0, 30.0])
    assert sweep.axis == "strain_amplitude"
    assert [d.kind for d in read_any(path)] == ["flow-curve", "oscillation"]


def test_the_labelled_trios_layout_and_the_flow_ramp_step_are_read(tmp_path):
    """The "Export to LIMS" layout RheoJAX reads: a count of points, the names row led by
    "Variables", the units and data rows by "Data point", and a step named "Flow ramp".
    It was refused ("2 values for 3 columns", or "no step natmetric fits")."""
    text = ("Filename\tpaste.tri\n\n[step]\nFlow ramp - 1\nNumber of points\t3\n"
            "Variables\tStress\tShear rate\nData point\tPa\t1/s\n"
            "Data point\t30.1\t1\nData point\t31.0\t10\nData point\t40.2\t100\n")
    path = tmp_path / "lims.txt"
    path.write_text(text, encoding="utf-8")
    (flow,) = read_export(path)
    assert flow.kind == "flow-curve" and flow.source.endswith("#Flow ramp - 1")
    assert flow.columns["shear_rate"].tolist() == [1.0, 10.0, 100.0]
    assert flow.columns["stress"].tolist() == [30.1, 31.0, 40.2]


def test_a_semicolon_table_with_decimal_commas_and_bracketed_units_is_read(tmp_path):
    path = tmp_path / "flow.csv"
    path.write_text("Meas. Pts.;Shear Rate;Shear Stress;Viscosity\n;[1/s];[Pa];[Pa·s]\n"
                    "1;0,1;31,0;310\n2;1;35,2;35,2\n", encoding="cp1252")  # fmt: skip
    (d,) = read_any(path)
    assert d.kind == "flow-curve" and d.columns["shear_rate"].tolist() == [0.1, 1.0]
    assert np.allclose(d.columns["stress"], [31.0, 35.2])


@pytest.mark.parametrize(
    ("text", "match"),
    [
        ("Shear rate\tStress\n1/min\tPa\n1\t2\n", "unknown unit '1/min'"),
        ("Time\tTorque\ns\tN m\n1\t2\n", "give shear_rate and stress"),
        ("[step]\nPeak hold - 1\nShear rate\tStress\n1/s\tPa\n1\t2\n", "no step natmetric fits"),
        ("Shear rate\tStress\n1/s\tPa\n1\tx\n", "line 3: not a number"),
    ],
)
def test_an_export_natmetric_cannot_read_is_refused_with_the_reason(tmp_path, text, match):
    path = tmp_path / "bad.txt"
    path.write_text(text)
    with pytest.raises(NatmetricInputError, match=match):
        read_export(path)

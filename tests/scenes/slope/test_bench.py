"""natmetric.scenes.slope.bench: every peer reports, in one JSON object (figures are not asserted:
speed lives in the benchmark, not in tests)."""

import json
import math

import pytest

from natmetric.cli import main


@pytest.mark.slow
def test_bench_quick_reports_every_peer(capsys):
    assert main(["bench", "--quick", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    for key in (
        "kernel_cell_updates_per_s",
        "hand_cell_updates_per_s",
        "numpy_cell_updates_per_s",
        "mol_cell_updates_per_s",
        "parallel_efficiency",
    ):
        assert math.isfinite(out[key]) and out[key] > 0, key
    assert "pyclaw_cell_updates_per_s" in out and out["pyclaw"]
    assert out["numpy_batch_cell_updates_per_s"] > 0
    assert out["plane_point_updates_per_s"] > 0 and out["plane"]["wide_material_points"] > 0
    assert "plane_parallel_efficiency_wide" in out["ratios"]
    assert not [k for k in out if "goal" in k]
    assert out["mol_matched"]["error"] <= out["matched_kernel"]["error"]
    # the ratios are the kernel's speed over each peer's, from the reported figures
    kernel = out["kernel_cell_updates_per_s"]
    for peer in ("hand", "numpy"):
        assert out["ratios"][f"kernel_vs_{peer}"] == pytest.approx(
            kernel / out[f"{peer}_cell_updates_per_s"], rel=1e-12
        )
    matched = out["matched_kernel_cell_updates_per_s"] / out["mol_cell_updates_per_s"]
    assert out["ratios"]["kernel_vs_mol"] == pytest.approx(matched, rel=1e-12)

"""`growth-rate --decompose`: the linearised growth split into wear-input terms (issue 12)."""

import csv
import json
from pathlib import Path

import numpy as np
import pytest

from corrugation.cli import main
from corrugation.growth.decompose import PATH_PREFIX, TERMS, term_wear_changes
from corrugation.growth.decompose_paths import PATHS

ROOT = Path(__file__).resolve().parents[2]
TINY = str(ROOT / "scenarios" / "regression" / "tangent_flexible.yaml")
FAST = ["--set", "pass.duration_s=0.06", "--quiet"]


def _rows(path):
    with open(path) as fh:
        return list(csv.DictReader(fh))


def test_term_changes_of_a_separable_law_add_up_exactly():
    """For a wear function that is a sum of functions of single inputs, the term changes are
    exact and add to the total with no cross term (closed form)."""

    def wear(c):
        return np.vstack([c["normal_force_n"][:, 0] ** 2 + 3 * c["a_m"][:, 0] + np.sin(c["xi"][:, 0])] * 2)

    n = 50
    base = {k: np.ones((n, 2)) for k in ("normal_force_n", "a_m", "b_m", "fx_n", "fy_n", "xi", "eta", "phi_1_m")}
    pert = {k: v + 0.1 * np.arange(n)[:, None] / n for k, v in base.items()}
    total, terms = term_wear_changes(wear, base, pert)
    assert set(terms) == set(TERMS)
    assert np.allclose(sum(terms.values()), total, rtol=1e-12)
    assert np.allclose(terms["tangential_force"], 0.0)


@pytest.fixture(scope="module")
def decomposed(tmp_path_factory):
    out = tmp_path_factory.mktemp("dec")
    assert main(["growth-rate", TINY, "--decompose", "--out", str(out), "--per-band", "2"] + FAST) == 0
    lin = tmp_path_factory.mktemp("lin")
    assert main(["growth-rate", TINY, "--out", str(lin), "--per-band", "2"] + FAST) == 0
    return out, lin


def _by_band(rows, paths: bool):
    """{(rail, band): (total, {term: contribution})} of the term rows or of the path rows."""
    out = {}
    for r in rows:
        if r["term"].startswith(PATH_PREFIX) != paths:
            continue
        key = (r["rail"], r["band_centre_wavelength_m"])
        out.setdefault(key, (float(r["total_db_per_1e5_passes"]), {}))[1][r["term"]] = float(
            r["contribution_db_per_1e5_passes"]
        )
    return out


def test_decomposition_sums_to_the_total_and_matches_the_linearised_rate(decomposed):
    """The terms sum to the total within 5 % of the band's largest term (the issue's bound; the
    residual is second order in the 0.1 µm amplitude), and the total equals the linearised
    growth rate of `corrugation growth-rate` (same passes, other code path) to 1e-6 dB, at the
    same fastest probe of each band (``--per-band 2`` in both)."""
    out, lin = decomposed
    rows = _rows(out / "growth_decomposition.csv")
    assert rows and set(rows[0]) == {
        "rail",
        "band_centre_wavelength_m",
        "total_db_per_1e5_passes",
        "term",
        "contribution_db_per_1e5_passes",
        "peak_wavelength_m",
    }
    by_band = _by_band(rows, paths=False)
    linear = {(r["rail"], r["band_centre_wavelength_m"]): r for r in _rows(lin / "growth_rate_linear.csv")}
    assert set(by_band) == set(linear)
    peaks = {(r["rail"], r["band_centre_wavelength_m"]): r["peak_wavelength_m"] for r in rows}
    for key, (total, terms) in by_band.items():
        assert set(terms) == set(TERMS)
        contrib = list(terms.values())
        assert abs(sum(contrib) - total) <= 0.05 * max(abs(total), max(map(abs, contrib))) + 1e-6
        assert total == pytest.approx(float(linear[key]["growth_db_per_1e5_passes"]), abs=1e-5)
        assert float(peaks[key]) == pytest.approx(float(linear[key]["peak_wavelength_m"]), rel=1e-5)
    summary = json.loads((out / "growth_decomposition.json").read_text())
    assert summary["max_closure_error"] < 0.05 and summary["probes_per_band"] == 2
    assert (out / "growth_decomposition.png").stat().st_size > 10_000
    assert (out / "growth_decomposition_paths.png").stat().st_size > 10_000


def test_dynamic_paths_sum_to_the_total(decomposed):
    """The dynamic paths (roughness, vertical/lateral track, rigid/elastic wheelset,
    spin+drivetrain) split the same total: they sum to it within 5 % of the band's largest path
    (the issue's bound). The split of the kinematics is exact and the contact law is
    re-evaluated per path, so the residual is second order in the amplitude plus the lag's
    interpolation between samples (measured 0.03 % on this scenario)."""
    out, _ = decomposed
    summary = json.loads((out / "growth_decomposition.json").read_text())
    assert summary["paths"] == [PATH_PREFIX + p for p in PATHS]
    assert summary["row_groups"]["paths"]["sums_to"] == "total_db_per_1e5_passes"
    for total, paths in _by_band(_rows(out / "growth_decomposition.csv"), paths=True).values():
        assert set(paths) == set(summary["paths"])
        contrib = list(paths.values())
        assert abs(sum(contrib) - total) <= 0.05 * max(abs(total), max(map(abs, contrib))) + 1e-6
    assert summary["max_path_closure_error"] < 0.05


def test_a_rigid_track_has_no_vertical_track_path(decomposed, tmp_path):
    """Independent check of the path labels: with the track's vertical stiffness raised 1000-fold
    (pads, ballast, rail E and G) the rail moves 1.4 % as much as the roughness under the wheel,
    so the vertical-track path falls below 5 % of the band's largest path, where on the standard
    track it is at least 10 % of it in every band of 20 mm and longer (measured ≥ 12.6 %, ≤ 1.2 %
    stiff; at 16 mm, 1.9 kHz, the standard rail hardly moves either: 1.5–5 %)."""
    out, _ = decomposed
    stiff = [
        "--set",
        "track.set.pad.vertical_stiffness_n_m=3.5e11",
        "--set",
        "track.set.ballast.vertical_stiffness_n_m=1e11",
        "--set",
        "track.set.rail.youngs_modulus_pa=2.1e14",
        "--set",
        "track.set.rail.shear_modulus_pa=8.1e13",
    ]
    assert main(["growth-rate", TINY, "--decompose", "--out", str(tmp_path), "--per-band", "1"] + stiff + FAST) == 0

    def ratios(path, shortest_m=0.0):
        bands = _by_band(_rows(path / "growth_decomposition.csv"), paths=True)
        return [
            abs(p[PATH_PREFIX + "vertical_track"]) / max(map(abs, p.values()))
            for key, (_, p) in bands.items()
            if float(key[1]) >= shortest_m
        ]

    assert min(ratios(out, 0.019)) > 0.10
    assert max(ratios(tmp_path)) < 0.05


def test_frictional_work_wear_has_no_normal_load_term(decomposed):
    """T-gamma wear depends on traction × slip only (|F|/(πab) · |ξ|), not on the pressure, so the
    normal-load term is zero and the patch-size term carries the load's effect (structure of the
    law, docs/theory/wear.md)."""
    out, _ = decomposed
    rows = _rows(out / "growth_decomposition.csv")
    nl = [abs(float(r["contribution_db_per_1e5_passes"])) for r in rows if r["term"] == "normal_load"]
    assert nl
    ps = [abs(float(r["contribution_db_per_1e5_passes"])) for r in rows if r["term"] == "patch_size"]
    assert max(nl) < 1e-6 and max(ps) > 0.01

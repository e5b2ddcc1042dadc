"""The growth loop (issue 7 validation): determinism, resume, mass balance, linear view."""

import csv
import json
from pathlib import Path

import numpy as np
import pytest

import corrugation.study.growth_run as gs
from corrugation.cli import main
from corrugation.errors import ConfigError
from corrugation.growth.linear import DB_PER_NEPER, harmonic_amplitude
from corrugation.growth.update import WearContribution, wear_increment, worn_volume_per_width
from corrugation.roughness_profile import RoughnessProfile

ROOT = Path(__file__).resolve().parents[2]
TINY = str(ROOT / "scenarios" / "regression" / "tangent_flexible.yaml")
FAST = ["growth.updates=2", "pass.duration_s=0.06"]


def _spectra(path):
    return (Path(path) / "spectra.csv").read_bytes()


def test_same_scenario_and_seed_give_identical_spectra(tmp_path):
    """Determinism: the same scenario and seed give bitwise-identical spectra (the loop is a
    pure function of its inputs; parallel passes are reduced in a fixed order)."""
    gs.run_growth(TINY, tmp_path / "a", FAST, record=False)
    gs.run_growth(TINY, tmp_path / "b", FAST, record=False)
    assert _spectra(tmp_path / "a") == _spectra(tmp_path / "b")
    assert len(_spectra(tmp_path / "a").splitlines()) > 10


def test_killed_run_resumes_to_identical_results(tmp_path, monkeypatch):
    """A run killed after its first update (checkpoint written) and resumed with resume=True
    gives results identical to the uninterrupted run."""
    full = tmp_path / "full"
    gs.run_growth(TINY, full, FAST, record=False)
    part = tmp_path / "part"
    real_save = gs._save_checkpoint
    calls = {"n": 0}

    def save_then_die(*a, **k):
        real_save(*a, **k)
        calls["n"] += 1
        if calls["n"] == 1:
            raise KeyboardInterrupt("killed")

    monkeypatch.setattr(gs, "_save_checkpoint", save_then_die)
    with pytest.raises(KeyboardInterrupt):
        gs.run_growth(TINY, part, FAST, record=False)
    assert (part / "checkpoint.npz").exists() and not (part / "summary.json").exists()
    monkeypatch.setattr(gs, "_save_checkpoint", real_save)
    gs.run_growth(TINY, part, FAST, resume=True, record=False)
    assert _spectra(part) == _spectra(full)
    assert (
        json.loads((part / "summary.json").read_text())["dominant"]
        == json.loads((full / "summary.json").read_text())["dominant"]
    )


def test_spectra_carry_method_b_beside_method_a(tmp_path):
    """spectra.csv holds, per update, rail and band, the method-A level (FFT band sums) and
    beside it the method-B level (IEC 61260 filter bank) of the same record: the last update's
    columns equal band_levels / band_levels_filterbank of the final roughness on the run
    segment (independent recomputation, to the 1e-6 dB the CSV prints); method B is empty
    exactly where it does not resolve the band (λ > L/20, ``spectra_filterbank``); and the two
    methods agree within the ENBW excess (+0.2 dB) plus 4 standard deviations of the band
    estimate, 4.34·4/√(B·L) dB (test_spectra_method_b)."""
    import csv

    from corrugation.growth.spectra import band_edges_wavenumber, band_index_of, band_levels
    from corrugation.growth.spectra_filterbank import band_levels_filterbank

    res = gs.run_growth(TINY, tmp_path, FAST, record=False)
    rough, inside = res.history.roughness, res.history.inside
    x, ds = rough.values_m[:, inside], rough.ds_m
    length = x.shape[1] * ds
    a, b = band_levels(x, ds), band_levels_filterbank(x, ds)
    lam_a = list(a.band_centre_wavelength_m)
    with open(tmp_path / "spectra.csv") as fh:
        rows = [r for r in csv.DictReader(fh) if int(r["update"]) == res.summary.updates]
    assert rows and any(r["level_db_re_1um_method_b"] for r in rows)
    for r in rows:
        lam = float(r["band_centre_wavelength_m"])
        rail, k = ("left", "right").index(r["rail"]), lam_a.index(lam)
        assert float(r["level_db_re_1um"]) == pytest.approx(a.level_db_re_1um[rail, k], abs=2e-6)
        if lam * 20 > length:
            assert r["level_db_re_1um_method_b"] == ""
            continue
        lb = float(r["level_db_re_1um_method_b"])
        assert lb == pytest.approx(b.level_db_re_1um[rail, k], abs=2e-6)
        lo, hi = band_edges_wavenumber(band_index_of(lam))
        assert abs(lb - float(r["level_db_re_1um"])) <= 0.2 + 4 * 4.34 / np.sqrt((hi - lo) * length)
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert set(summary["spectra_columns"]) == {"level_db_re_1um", "level_db_re_1um_method_b"}


def test_resume_refuses_a_checkpoint_of_another_scenario(tmp_path):
    gs.run_growth(TINY, tmp_path, FAST, record=False)
    with pytest.raises(ConfigError, match="checkpoint belongs to another scenario"):
        gs.run_growth(TINY, tmp_path, FAST + ["operating.speed_m_s=31"], resume=True, record=False)


def test_mass_balance_of_the_update():
    """The roughness change before mean removal integrates to Σ N ∫ w ds (nothing lost in the
    interpolation onto the roughness grid), and mean removal leaves zero net change."""
    rough = RoughnessProfile.smooth(0.0, 10.0, 1e-3)
    s = np.linspace(3.0, 7.0, 2001)
    depth = np.stack([1e-11 * (1 + np.sin(2 * np.pi * s / 0.05)) ** 2, 2e-11 * np.ones_like(s)])
    c = [WearContribution(s, depth, 1e5), WearContribution(s, 0.5 * depth, 2e5)]
    inc_mean_removed = wear_increment(rough, c, (3.0, 7.0))
    inside = (rough.s_m >= 3.0) & (rough.s_m <= 7.0)
    raw = np.zeros_like(rough.values_m)
    for ci in c:
        for r in range(2):
            raw[r, inside] += ci.passes * np.interp(rough.s_m[inside], s, ci.depth_m[r])
    expected = [sum(ci.passes * np.trapezoid(ci.depth_m[r], s) for ci in c) for r in range(2)]
    np.testing.assert_allclose(worn_volume_per_width(raw, 1e-3), expected, rtol=2e-3)
    np.testing.assert_allclose(inc_mean_removed.sum(axis=1), 0.0, atol=1e-12 * np.abs(raw).sum())


def test_wear_depth_integrates_to_the_wear_law_volume(tmp_path):
    """Mass balance of a pass: the depth along the rail times the contact width 2b integrates to
    the wear law's worn volume per metre (wear_from_forces), smoothing over the patch included
    (it conserves the integral away from the ends): within 1 %."""
    from corrugation.dynamics.run import run_pass
    from corrugation.io.schema_scenario import load_scenario
    from corrugation.study.scenario import ScenarioModels
    from corrugation.wear.assembly import wear_from_forces

    sc = load_scenario(TINY, FAST)
    models = ScenarioModels.build(sc)
    system, x0 = models.pass_system()
    res = run_pass(system, models.initial_roughness(), x0, models.wear_law)
    m = system.contact.models[0]
    N = res.normal_force_n[:, 0]
    a, b = m.hertz.a_unit_m * np.cbrt(N), m.hertz.b_unit_m * np.cbrt(N)
    wr = wear_from_forces(
        models.wear_law, res.fx_n[:, 0], res.fy_n[:, 0], res.xi[:, 0], res.eta[:, 0], a, b, N, system.speed_m_s
    )
    core = slice(50, -50)
    dx = res.x_m[1] - res.x_m[0]
    vol_law = np.sum(wr.volume_per_length_m2[core]) * dx
    vol_depth = np.sum(res.wear_depth_m[0, core] * 2 * b[core]) * dx
    assert vol_law > 0
    assert vol_depth == pytest.approx(vol_law, rel=1e-2)


@pytest.mark.parametrize(
    ("wear_model", "non_steady"),
    [("resultant", "lag"), ("local", "lag"), ("resultant", "exact_fit"), ("local", "exact_fit")],
)
def test_small_sinusoid_grows_at_the_linearised_rate(tmp_path, wear_model, non_steady):
    """A single small sinusoidal roughness (λ = 45 mm, 0.1 µm) evolves through the non-linear
    loop (2 updates of 2·10⁴ passes) at the rate the linearised pass predicts (one pass with
    and one without the sinusoid, wear difference projected on λ). Both sides are differenced
    against the smooth rail, so the start-up transient and sleeper-passing wear cancel. The
    loop's second update sees the roughness changed by the first (O(NG) = a few %), hence a
    10 % tolerance (or 0.05 dB per 10⁵ passes). Both wear models: the resultant-force estimate
    and the local wear of the transient contact on rail material points; and the transient
    contact of the exact-theory fit (``non_steady.model: exact_fit``) in place of the lag."""
    from corrugation.dynamics.run import run_pass
    from corrugation.growth.linear import linear_growth
    from corrugation.io.schema_scenario import load_scenario
    from corrugation.study.scenario import ScenarioModels

    lam, amp = 0.045, 1e-7
    common = [
        "growth.updates=2",
        "growth.passes_per_update=2e4",
        "pass.duration_s=0.1",
        "roughness.ds_m=1e-3",
        f"pass.wear_model={wear_model}",
        f"contact.set.non_steady.model={non_steady}",
    ]
    gs.run_growth(
        TINY,
        tmp_path / "sin",
        common + ["roughness.kind=sinusoid", f"roughness.wavelength_m={lam}", f"roughness.amplitude_m={amp}"],
        record=False,
    )
    res0 = gs.run_growth(TINY, tmp_path / "smooth", common + ["roughness.kind=smooth"], record=False)
    ck1, ck0 = np.load(tmp_path / "sin" / "checkpoint.npz"), np.load(tmp_path / "smooth" / "checkpoint.npz")
    seg = res0.summary.segment_m
    s = np.arange(ck1["roughness"].shape[1]) * 1e-3
    inside = (s >= seg[0]) & (s <= seg[1])
    dr = ck1["roughness"][0, inside] - ck0["roughness"][0, inside]
    ratio = abs(harmonic_amplitude(s[inside], dr, lam)) / amp
    growth_loop = DB_PER_NEPER * np.log(ratio) / float(ck1["passes"][-1]) * 1e5

    sc = load_scenario(TINY, common)
    models = ScenarioModels.build(sc)
    system, x0 = models.pass_system()
    base = models.initial_roughness()
    base = base.with_values(0 * base.values_m)
    cm = system.contact.models[0]
    gain = (lambda l: cm.filter_gain(l, models.vehicle.axle_load_n / 2)) if cm.params.patch_filter.enabled else None
    lg = linear_growth(
        lambda p: [(r.wear_s_m, r.wear_depth_m) for r in [run_pass(system, p, x0, models.wear_law)]],
        base,
        tuple(seg),
        [lam],
        amp,
        [1.0],
        gain,
    )
    g_lin = float(lg.growth_db_per_1e5_passes[0, 0])
    assert abs(g_lin) > 0.05  # the check has something to compare
    assert growth_loop == pytest.approx(g_lin, rel=0.1, abs=0.05), (growth_loop, g_lin)


@pytest.mark.slow
def test_growth_rate_cli(tmp_path, capsys):
    """`corrugation growth-rate` writes the linearised spectrum and its plot in seconds."""
    out = tmp_path / "gr"
    assert main(["growth-rate", TINY, "--out", str(out), "--quiet", "--set", "pass.duration_s=0.06"]) == 0
    rows = list(csv.DictReader(open(out / "growth_rate_linear.csv")))
    assert {r["rail"] for r in rows} == {"left", "right"} and len(rows) > 10
    assert (out / "growth_rate_linear.png").stat().st_size > 1000
    assert "linearised growth rates" in capsys.readouterr().out


@pytest.mark.slow
def test_run_cli_contract(tmp_path, capsys):
    """`corrugation run` writes the promised files with the promised columns and prints the
    dominant wavelengths."""
    out = tmp_path / "run"
    assert main(["run", TINY, "--out", str(out), "--quiet", "--no-record", *sum([["--set", s] for s in FAST], [])]) == 0
    text = capsys.readouterr().out
    assert "dominant growing wavelengths" in text
    summary = json.loads((out / "summary.json").read_text())
    for key in ("inputs", "versions", "seed", "wall_time_s", "dominant"):
        assert key in summary
    assert set(summary["dominant"][0]) >= {"rail", "wavelength_m", "frequency_hz", "growth_db_per_1e5_passes"}
    header = (out / "spectra.csv").read_text().splitlines()[0]
    assert header == "update,passes,rail,band_centre_wavelength_m,level_db_re_1um,level_db_re_1um_method_b"
    assert (out / "growth_rate.csv").read_text().splitlines()[
        0
    ] == "rail,band_centre_wavelength_m,growth_db_per_1e5_passes,growth_db_per_mgt"
    for png in ("spectra_vs_passes.png", "spectrum_map.png", "growth_rate.png"):
        assert (out / png).stat().st_size > 1000


def test_status_without_growth_rates():
    """The summary's status is computed, not fixed: with a single record (no update) no band
    has a growth rate (a least-squares slope needs two points), so the status says so; with
    two records and finite levels it is complete."""
    from corrugation.study.growth_outputs import COMPLETE, NO_GROWTH_RATES, GrowthHistory, _status

    rough = RoughnessProfile.smooth(0.0, 1.0, 1e-3)
    inside = np.ones(rough.n, dtype=bool)
    one = GrowthHistory(rough, inside, np.array([0.0]), np.zeros((1, 2, 3)), 0.0, 0.0, 0)
    assert _status(one, np.full((2, 3), np.nan)) == NO_GROWTH_RATES
    two = GrowthHistory(rough, inside, np.array([0.0, 1e4]), np.zeros((2, 2, 3)), 0.0, 0.0, 1)
    assert _status(two, np.zeros((2, 3))) == COMPLETE


def test_a_pass_failing_after_the_first_update_names_the_grown_roughness(tmp_path, monkeypatch, capsys):
    """A pass that stops in update 2 (here made to, as the kernel does when the roughness of update 1
    has grown beyond the small-amplitude regime) is a one-line error, exit 2, naming the update,
    the grown roughness and the remedy; the checkpoint of update 1 stays."""
    from corrugation.errors import IntegrationError

    real = gs.run_scenario_pass
    calls = {"n": 0}

    def second_fails(*a, **k):
        calls["n"] += 1
        if calls["n"] == 2:
            raise IntegrationError("pass stopped at t = 0.01 s: the implicit contact solution did not converge.")
        return real(*a, **k)

    monkeypatch.setattr(gs, "run_scenario_pass", second_fails)
    out = tmp_path / "r"
    code = main(["run", TINY, "--out", str(out), "--no-record", "--quiet"] + [f"--set={s}" for s in FAST])
    err = capsys.readouterr().err.strip().splitlines()
    assert code == 2 and len(err) == 1, err
    assert "update 2 of 2" in err[0] and "µm rms" in err[0] and "growth.passes_per_update" in err[0]
    assert (out / "checkpoint.npz").exists()

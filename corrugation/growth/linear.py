"""Linearised growth-rate spectrum: how a small harmonic roughness of wavelength λ changes
per pass (the frequency-domain view of the same time-domain model, after Hempelmann).

For each λ: one pass with r(s) = A sin(2π(s − s₀)/λ) on both rails minus a pass on the smooth
rail (finite difference in the roughness amplitude, which also removes the sleeper-passing
wear), the wear difference projected on e^{iks} over the run segment gives the transfer
G(λ) = W/R per passage. With r_{k+1} = r_k − N w, a component grows by
20·log10|1 − N G| ≈ −(20/ln 10)·N·Re G dB after N passages.
"""

from __future__ import annotations

import os
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass

import numpy as np

from ..roughness_profile import RoughnessProfile
from .update import filter_profile

DB_PER_NEPER = 20.0 / np.log(10.0)


@dataclass(frozen=True)
class LinearGrowth:
    wavelength_m: np.ndarray  # (n_b,)
    transfer: np.ndarray  # (2, n_b) complex G per passage (rails left, right)
    growth_db_per_1e5_passes: np.ndarray  # (2, n_b)
    amplitude_m: float
    peak_wavelength_m: np.ndarray | None = None  # (2, n_b) probe of the band's fastest growth

    def rows(self):
        out = []
        for r, rail in enumerate(("left", "right")):
            for b, lam in enumerate(self.wavelength_m):
                row = {
                    "rail": rail,
                    "band_centre_wavelength_m": f"{lam:g}",
                    "growth_db_per_1e5_passes": f"{self.growth_db_per_1e5_passes[r, b]:.6f}",
                    "transfer_re": f"{self.transfer[r, b].real:.6e}",
                    "transfer_im": f"{self.transfer[r, b].imag:.6e}",
                }
                peak = lam if self.peak_wavelength_m is None else self.peak_wavelength_m[r, b]
                row["peak_wavelength_m"] = f"{peak:.6g}"
                out.append(row)
        return out


def harmonic_amplitude(s: np.ndarray, y: np.ndarray, wavelength_m: float) -> complex:
    """Least-squares complex amplitude c of y ≈ Re(c e^{iks}) + const over s."""
    k = 2 * np.pi / wavelength_m
    M = np.column_stack([np.cos(k * s), np.sin(k * s), np.ones_like(s)])
    a, b, _ = np.linalg.lstsq(M, y, rcond=None)[0]
    return complex(a, -b)


def linear_growth(
    run_wear,
    base: RoughnessProfile,
    segment,
    wavelengths_m,
    amplitude_m: float,
    passes_weights,
    pass_gain=None,
    wear_gain=None,
    workers: int | None = None,
) -> LinearGrowth:
    """``run_wear(roughness) -> list of (s_m, depth_m (2, n))`` per traffic entry (one pass each);
    ``passes_weights`` the passages of each entry per update (their mean transfer is reported);
    ``workers`` threads run the probes (default: one per core; ``run_wear`` must be thread-safe)."""
    s = base.s_m
    inside = (s >= segment[0]) & (s <= segment[1])
    w_ratio = np.asarray(passes_weights, dtype=float) / np.sum(passes_weights)

    def wear_on_grid(profile):
        vals = profile.values_m
        if pass_gain is not None:
            vals = vals.copy()
            vals[:, inside] = filter_profile(vals[:, inside], profile.ds_m, pass_gain)
        wears = run_wear(profile.with_values(vals))
        total = np.zeros((2, inside.sum()))
        for wgt, (ws, wd) in zip(w_ratio, wears):
            for rail in range(2):
                total[rail] += wgt * np.interp(s[inside], ws, wd[rail])
        if wear_gain is not None:
            total = filter_profile(total, profile.ds_m, wear_gain)
        return total

    w0 = wear_on_grid(base)
    G = np.zeros((2, len(wavelengths_m)), dtype=complex)

    def probe(lam):
        r = amplitude_m * np.sin(2 * np.pi * (s - segment[0]) / lam)
        prof = base.with_values(base.values_m + r[None, :])
        return r, wear_on_grid(prof) - w0

    # the probes are independent passes: threads (the stepping kernel releases the GIL)
    n = max(1, min(int(workers or os.cpu_count() or 1), len(wavelengths_m)))
    if n == 1:
        probed = list(map(probe, wavelengths_m))
    else:
        with ThreadPoolExecutor(max_workers=n) as pool:
            probed = list(pool.map(probe, wavelengths_m))
    for b, (lam, (r, dw)) in enumerate(zip(wavelengths_m, probed)):
        R = harmonic_amplitude(s[inside], r[inside], lam)
        for rail in range(2):
            G[rail, b] = harmonic_amplitude(s[inside], dw[rail], lam) / R
    return LinearGrowth(np.asarray(wavelengths_m, float), G, -DB_PER_NEPER * 1e5 * G.real, amplitude_m)


def band_probes(band_centres_m, per_band: int) -> tuple[np.ndarray, np.ndarray]:
    """Probe wavelengths [m] inside each one-third octave band and the band index of each.

    ``per_band`` = 1 probes the centre; more probes are spread evenly in log-wavelength over the
    band (edges at centre·10^(±1/20)), at the centres of equal sub-bands, so that a narrow
    resonance between two band centres is not missed."""
    if int(per_band) < 1:
        raise ValueError(f"per_band = {per_band}: expected at least one probe per band")
    k = int(per_band)
    offsets = ((np.arange(k) + 0.5) / k - 0.5) * 0.1  # decades, inside ±1/20
    lam = np.asarray(band_centres_m, dtype=float)[:, None] * 10.0 ** offsets[None, :]
    return lam.ravel(), np.repeat(np.arange(len(band_centres_m)), k)


def reduce_per_band(lg: LinearGrowth, band_centres_m, band_index) -> LinearGrowth:
    """Each band's fastest-growing probe (per rail): its rate, transfer and wavelength.

    The fastest component is what a band's level follows in the growth loop once it has grown."""
    centres = np.asarray(band_centres_m, dtype=float)
    nb = len(centres)
    g = np.full((2, nb), -np.inf)
    tr = np.zeros((2, nb), dtype=complex)
    peak = np.zeros((2, nb))
    for p, b in enumerate(band_index):
        for r in range(2):
            if lg.growth_db_per_1e5_passes[r, p] > g[r, b]:
                g[r, b] = lg.growth_db_per_1e5_passes[r, p]
                tr[r, b] = lg.transfer[r, p]
                peak[r, b] = lg.wavelength_m[p]
    return LinearGrowth(centres, tr, g, lg.amplitude_m, peak)

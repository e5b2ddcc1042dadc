"""One-third octave band levels by band-pass filtering ("method B" beside the FFT method A).

EN 15610 allows the band spectrum to be obtained either from a narrow-band spectrum summed
into bands (``spectra.band_levels``, method A) or by passing the spatially sampled profile
through a bank of one-third octave band filters and taking the mean square of each output
(method B, as a sound-level analyser does in time). The filters here are the IEC 61260-1
class of base-10 one-third octave filters: digital Butterworth band-pass filters of order 3
(6 poles) whose −3 dB edges are the band edges centre·10^(±1/20) in wavenumber
(``spectra.band_edges_wavenumber``), designed by the bilinear transform with pre-warped
edges so the edges are exact at any sample spacing.

Level of band j: L_j = 10 log10(mean(y_j²) / (1 µm)²), y_j the filter output after its
start-up transient: the first ``settle_cycles`` centre wavelengths are discarded (the
slowest pole pair of an order-3 Butterworth band-pass of relative bandwidth 0.23 decays by
e^(−0.36) per cycle, so 10 cycles leave < 3 % of the start transient's amplitude).

A band is resolved when its nominal wavelength lies in [4·ds, L/(settle_cycles + min_cycles)]
— method B needs longer records than method A (L/4) because of the transient it discards.

Method A and B differ for narrow spectral peaks near band edges (a Butterworth filter has
finite skirts, A has a brick wall) and, for broadband roughness, by the filter's equivalent
noise bandwidth: for order n, ENBW/B = (π/2n)/sin(π/2n) = 1.047 at n = 3 (+0.20 dB).
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np
from scipy.signal import butter, sosfilt

from corrugation.errors import CorrugationError

from .spectra import R0_M, SpectrumResult, band_edges_wavenumber, band_indices, nominal_wavelength_m

__all__ = ["band_levels_filterbank", "band_filter_sos"]

FILTER_ORDER = 3  # IEC 61260-1: order-3 Butterworth one-third octave band filters


def band_filter_sos(band_index: int, ds_m: float, order: int = FILTER_ORDER) -> np.ndarray:
    """Second-order sections of the band-pass of band ``band_index`` at spacing ``ds_m`` [m]
    (designed once per band and spacing: a growth study takes the spectrum of every update with
    the same filters; a copy, since ``sosfilt`` wants a writable array)."""
    return _sos(int(band_index), float(ds_m), int(order)).copy()


@lru_cache(maxsize=512)
def _sos(band_index: int, ds_m: float, order: int) -> np.ndarray:
    lo, hi = band_edges_wavenumber(band_index)
    nyquist = 0.5 / ds_m
    if float(hi) >= nyquist:
        raise CorrugationError(f"band {nominal_wavelength_m(band_index):g} m lies above the Nyquist wavenumber")
    sos = butter(order, [float(lo), float(hi)], btype="bandpass", fs=1.0 / ds_m, output="sos")
    sos.flags.writeable = False
    return sos


def band_levels_filterbank(
    values_m, ds_m: float, bands=None, settle_cycles: float = 10.0, min_cycles: float = 10.0, detrend: bool = True
) -> SpectrumResult:
    """One-third octave band levels [dB re 1 µm] by filtering (method B).

    values_m (..., n) roughness [m] every ``ds_m`` [m]; ``bands`` centre wavelengths [m]
    (default 1 mm … 0.5 m); ``settle_cycles`` wavelengths discarded at the start of each
    band's output, at least ``min_cycles`` wavelengths averaged after it. The record is
    linearly detrended first (as method A's default). Unresolved bands are NaN.
    """
    x = np.asarray(values_m, dtype=float)
    if not (np.isfinite(ds_m) and ds_m > 0):
        raise CorrugationError(f"ds_m must be a positive spacing in metres, got {ds_m!r}")
    if x.ndim == 0 or x.shape[-1] < 8:
        raise CorrugationError("a roughness record needs at least 8 samples along its last axis")
    if not np.all(np.isfinite(x)):
        raise CorrugationError("roughness record contains NaN or infinite values")
    if detrend:
        from scipy.signal import detrend as _detrend

        x = _detrend(x, axis=-1, type="linear")
    idx = band_indices(bands)
    n = x.shape[-1]
    length = n * ds_m
    level = np.full(x.shape[:-1] + (len(idx),), np.nan)
    for b, j in enumerate(idx):
        lam = nominal_wavelength_m(j)
        if lam < 4 * ds_m * (1 - 1e-9) or lam * (settle_cycles + min_cycles) > length * (1 + 1e-9):
            continue
        y = sosfilt(band_filter_sos(j, ds_m), x, axis=-1)
        start = int(np.ceil(settle_cycles * 10.0 ** (j / 10) / ds_m))
        ms = np.mean(y[..., start:] ** 2, axis=-1)
        with np.errstate(divide="ignore"):
            level[..., b] = 10 * np.log10(ms / R0_M**2)
    return SpectrumResult(
        band_index=idx,
        band_centre_wavelength_m=np.array([nominal_wavelength_m(j) for j in idx]),
        band_exact_wavelength_m=10.0 ** (idx / 10.0),
        level_db_re_1um=level,
        ds_m=float(ds_m),
        segment_length_m=float(length / (settle_cycles + min_cycles) * 4),
        n_segments=1,
        window="iec61260-butterworth3",
        overlap=0.0,
    )

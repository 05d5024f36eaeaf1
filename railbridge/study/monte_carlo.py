"""Monte Carlo over random tracks: a sweep of one random track's seed, and the statistics of
every maximum over the samples.

A Monte Carlo study is a sweep (:func:`railbridge.study.sweep`) whose only grid parameter is a
random track's seed (``irregularities.random[1].seed``): every scenario the same but for its
sample of the track, each finished one kept in the study store (an interrupted study resumes).

The statistics are over the finished samples, per result column, of the results' **magnitudes**
|x|. A maximum column holds the signed extreme, negative for a sagging moment; the characteristic
value is on the unfavourable side, away from zero. They are the mean, the standard deviation
(n - 1), the standard error of the mean, and two characteristic values side by side:

- ``characteristic_normal``: mean + 1.645 sigma, the 95 % fractile of a normal distribution with
  the sample's mean and deviation;
- ``fractile_95``: the empirical 95 % fractile (numpy's linear interpolation between order
  statistics), with its distribution-free 90 % confidence interval from the order statistics.
  The number of samples below the true fractile is binomial (n and 0.95), so the interval's
  upper end needs at least 59 samples (0.95^n <= 0.05); it is None below that.

The convergence of the mean and of the normal characteristic value over the number of samples is
``monte_carlo.png``; the statistics ``monte_carlo.json``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from statistics import NormalDist
from typing import Any

import numpy as np

from ..errors import ParameterError
from ..io import write_json
from .spec import StudySpec, as_spec
from .sweep import SweepTable, sweep

__all__ = ["FRACTILE", "MonteCarlo", "monte_carlo", "sample_statistics"]

FRACTILE = 0.95
"""The characteristic values' fractile [-]."""

CONFIDENCE = 0.90
"""The confidence of the empirical fractile's interval [-]."""

STATISTICS_FILE = "monte_carlo.json"
FIGURE_FILE = "monte_carlo.png"


def _binomial_tails(n: int, p: float) -> tuple[np.ndarray, np.ndarray]:
    """For B ~ Binomial(n, p) and k = 0 ... n: P(B <= k) and P(B >= k), from the probabilities
    in logarithms (no big integers: any number of samples), each tail summed from its own end."""
    k = np.arange(n + 1)
    log_pmf = (
        math.lgamma(n + 1)
        - np.array([math.lgamma(i + 1) + math.lgamma(n - i + 1) for i in k])
        + k * math.log(p)
        + (n - k) * math.log1p(-p)
    )
    pmf = np.exp(log_pmf)
    return np.cumsum(pmf), np.cumsum(pmf[::-1])[::-1]


def sample_statistics(values: np.ndarray) -> dict[str, float | int | None]:
    """The statistics of one result's magnitudes over the samples (see the module docstring).

    Parameters
    ----------
    values : numpy.ndarray
        (n_samples,) the result in each sample.

    Returns
    -------
    dict
        ``samples``, ``mean``, ``standard_deviation``, ``standard_error``,
        ``characteristic_normal``, ``fractile_95`` and its confidence interval
        ``fractile_95_lower`` and ``fractile_95_upper`` (None where too few samples), in the
        unit of ``values``; non-finite values are left out.

    Raises
    ------
    ParameterError
        For fewer than 2 finite values.
    """
    x = np.sort(np.abs(np.asarray(values, dtype=float)))
    x = x[np.isfinite(x)]
    n = int(x.size)
    if n < 2:
        raise ParameterError(f"the statistics need at least 2 finished samples, got {n}")
    mean, std = float(np.mean(x)), float(np.std(x, ddof=1))
    z = NormalDist().inv_cdf(FRACTILE)
    # order statistics x_(r) <= fractile <= x_(s) (1-based) with P >= CONFIDENCE, as even as can be
    tail = (1.0 - CONFIDENCE) / 2.0
    below, above = _binomial_tails(n, FRACTILE)
    # x_(r) (1-based) is below the fractile unless B <= r - 1; above it unless B >= s
    lower = np.flatnonzero(below[:n] <= tail)
    upper = np.flatnonzero(above[1:] <= tail)
    lower_rank = int(lower[-1]) + 1 if lower.size else None
    upper_rank = int(upper[0]) + 1 if upper.size else None
    return {
        "samples": n,
        "mean": mean,
        "standard_deviation": std,
        "standard_error": std / math.sqrt(n),
        "characteristic_normal": mean + z * std,
        "fractile_95": float(np.quantile(x, FRACTILE)),
        "fractile_95_lower": None if lower_rank is None else float(x[lower_rank - 1]),
        "fractile_95_upper": None if upper_rank is None else float(x[upper_rank - 1]),
    }


@dataclass(frozen=True)
class MonteCarlo:
    """A Monte Carlo study's table and statistics.

    Parameters
    ----------
    table : SweepTable
        One row per sample.
    seed_path : str
        The parameter swept.
    statistics : dict of str to dict
        Per numeric result column, :func:`sample_statistics`.
    """

    table: SweepTable
    seed_path: str
    statistics: dict[str, dict[str, float | int | None]]

    def as_data(self) -> dict[str, Any]:
        return {
            "seed_path": self.seed_path,
            "fractile": FRACTILE,
            "confidence": CONFIDENCE,
            "characteristic_normal": f"mean + {NormalDist().inv_cdf(FRACTILE):.4f} sigma",
            "statistics": self.statistics,
        }


def _seed_path(spec: StudySpec) -> str:
    paths = list(spec.grid) if spec.grid else []
    if (
        len(paths) != 1
        or not paths[0].startswith("irregularities.random")
        or not paths[0].endswith(".seed")
    ):
        raise ParameterError(
            f"study {spec.meta.name!r}: a Monte Carlo study's [grid] sweeps one random track's "
            f"seed only (irregularities.random[1].seed), got {paths!r}"
        )
    return paths[0]


def monte_carlo(
    spec_or_path: StudySpec | str | Path, *, output: str | Path, **options: Any
) -> MonteCarlo:
    """Run a Monte Carlo study (see the module docstring) and write its results.

    Parameters
    ----------
    spec_or_path : StudySpec or str or Path
        A study whose only grid parameter is a random track's seed.
    output : str or Path
        The folder: the sweep's table, ``monte_carlo.json`` and ``monte_carlo.png``.
    **options
        Passed to :func:`railbridge.study.sweep` (processes, scheduler, progress, ...).

    Returns
    -------
    MonteCarlo

    Raises
    ------
    ParameterError
        For a study whose grid is not one seed, before any work.
    """
    spec = as_spec(spec_or_path)
    path = _seed_path(spec)  # refused before any work
    output = Path(output)
    table = sweep(spec, output=output, **options)
    done = [row for row in table.rows if row["status"] == "done"]
    statistics = {}
    for name in table.columns:
        values = [row.get(name) for row in done]
        if values and all(isinstance(v, int | float) and not isinstance(v, bool) for v in values):
            statistics[name] = sample_statistics(np.array(values, dtype=float))
    result = MonteCarlo(table, path, statistics)
    write_json(output / STATISTICS_FILE, result.as_data())
    from ..output.study_figures import plot_monte_carlo

    plot_monte_carlo(
        table, output / FIGURE_FILE, title=f"{spec.meta.name}: Monte Carlo over {path}"
    )
    return result

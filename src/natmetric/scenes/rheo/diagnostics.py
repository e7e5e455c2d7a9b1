"""Whether a fit describes its data: the noise level, systematic residuals, ranking.

Every residual is relative, (model - data)/scale with the scale each point's own size
floored at a hundredth of its column's largest (:func:`residuals`), for natmetric's
model and for the standard ones alike, so that their misfits compare.

* The noise level of a data set is given (``noise=``, relative), or estimated from
  replicates (points measured twice at the same rate, amplitude and frequency: the
  pooled scatter of log|value|), or else from a smooth fit: per measured column, a
  polynomial in log(x) fitted to log|value| of the degree that minimises generalised
  cross-validation, its residual variance over its degrees of freedom.  The smooth
  fit follows any smooth curve, so the estimate is an upper bound where a curve has a
  kink (G' at yield).
* Systematic residuals: per measured column, ordered along the swept variable, the
  Wald-Wolfowitz runs test (exact, one-sided: too few sign changes) and the lag-1
  autocorrelation (one-sided: neighbours alike).  A column is systematic when either
  p-value is below ALPHA/2.  Residuals below 1e-6 are ties (a model that is exact
  there, G'' = 0 below yield) and are left out.
* Outliers: per measured column, Rosner's generalised ESD test (Grubbs' test repeated,
  at most a tenth of the points) at the level ALPHA: a rogue point inflates the noise
  estimate and pulls the fit.
* Excess: the residuals' mean square against the noise level's, a chi-square test
  (noise given) or an F test (noise estimated), p below ALPHA.
* Information criteria: -2 ln L = N ln(2 pi RSS/N) + N for Gaussian residuals of one
  variance, AIC = -2 ln L + 2 (k + 1), BIC = -2 ln L + (k + 1) ln N, with k the model's
  parameters (the variance is the +1).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from natmetric.scenes.rheo.data import Data

#: the significance level of every test
ALPHA = 0.01
#: residuals smaller than this (relative) are ties: left out of the structure tests
TIE = 1e-6
#: the column's largest over which a point's own size sets its residual's scale
FLOOR = 0.01
#: outliers: Rosner's generalised ESD test (Technometrics 25, 165, 1983; Grubbs' test
#: repeated) at the level ALPHA, for up to a tenth of a column's points, in a column of at
#: least OUTLIER_POINTS points
OUTLIER_POINTS = 8


def scale_of(values: np.ndarray) -> np.ndarray:
    """Each point's residual scale: its own size, floored at FLOOR of the column's largest."""
    return np.maximum(np.abs(values), FLOOR * np.abs(values).max())


def residuals(model: dict[str, np.ndarray], data: Data) -> np.ndarray:
    """A data set's residuals (model - data)/scale, column after column of ``model``."""
    parts = []
    for name, values in model.items():
        measured = data.columns[name]
        parts.append((np.asarray(values, dtype=float) - measured) / scale_of(measured))
    return np.concatenate(parts)


def measured(data: Data) -> tuple[str, ...]:
    """The columns a model predicts, in the order of :func:`residuals`."""
    return ("stress",) if data.kind == "flow-curve" else ("G'", "G''")


def runs_test(r: np.ndarray) -> tuple[int, float, float]:
    """(runs, expected runs, p): the exact one-sided Wald-Wolfowitz probability of as few
    runs of one sign as observed, given the numbers of positive and negative values."""
    signs = np.sign(r[np.abs(r) > TIE])
    n1, n2 = int((signs > 0).sum()), int((signs < 0).sum())
    n = n1 + n2
    if n < 2:
        return n, float(n), 1.0
    runs = 1 + int((signs[1:] != signs[:-1]).sum())
    if n1 == 0 or n2 == 0:  # every residual of one sign: as likely as n fair coins agreeing
        return runs, 1.0, min(1.0, 2.0 * 0.5**n)
    expected = 2.0 * n1 * n2 / n + 1.0
    total = math.comb(n, n1)
    p = 0.0
    for k in range(2, runs + 1):
        m = k // 2
        if k % 2 == 0:
            ways = 2 * math.comb(n1 - 1, m - 1) * math.comb(n2 - 1, m - 1)
        else:
            ways = (math.comb(n1 - 1, m) * math.comb(n2 - 1, m - 1)
                    + math.comb(n1 - 1, m - 1) * math.comb(n2 - 1, m))  # fmt: skip
        p += ways / total
    return runs, expected, min(1.0, p)


def lag1(r: np.ndarray) -> tuple[float, float]:
    """(lag-1 autocorrelation, one-sided p of one as large): under independence it is
    about normal with mean -1/n and variance 1/n."""
    r = r[np.abs(r) > TIE]
    n = r.size
    if n < 3:
        return 0.0, 1.0
    d = r - r.mean()
    den = float(d @ d)
    if den == 0:
        return 0.0, 1.0
    rho = float(d[1:] @ d[:-1]) / den
    from scipy.special import ndtr

    return rho, float(ndtr(-(rho + 1.0 / n) * math.sqrt(n)))


@dataclass(frozen=True)
class Noise:
    """A data set's relative noise level: ``level`` (None if it cannot be told), its
    degrees of freedom (None when given, so exact) and where it comes from."""

    level: float | None
    dof: float | None
    source: str


def _positive(data: Data, name: str):
    """(x, log value) of the points above the floor, along the swept variable."""
    y = data.columns[name]
    keep = np.abs(y) > FLOOR * np.abs(y).max()
    return np.log(data.columns[data.axis][keep]), np.log(np.abs(y[keep])), keep


def _replicates(data: Data) -> tuple[float, int]:
    """(sum of squares, dof) of the scatter of log|value| between repeated points."""
    keys = ("shear_rate",) if data.kind == "flow-curve" else ("strain_amplitude",
                                                                "angular_frequency")  # fmt: skip
    at = np.round(np.column_stack([np.log(data.columns[k]) for k in keys]), 9)
    ss, dof = 0.0, 0
    for name in measured(data):
        _, v, keep = _positive(data, name)
        groups: dict[tuple, list[float]] = {}
        for key, value in zip(map(tuple, at[keep]), v, strict=True):
            groups.setdefault(key, []).append(value)
        for vals in groups.values():
            if len(vals) > 1:
                ss += float(np.sum((np.array(vals) - np.mean(vals)) ** 2))
                dof += len(vals) - 1
    return ss, dof


def _smooth(data: Data) -> tuple[float, int]:
    """(sum of squares, dof) about the GCV polynomial of each measured column."""
    ss, dof = 0.0, 0
    for name in measured(data):
        u, v, _ = _positive(data, name)
        m = u.size
        if m < 5 or np.ptp(u) == 0:
            continue
        u = 2 * (u - u.min()) / np.ptp(u) - 1
        best = None
        for deg in range(0, min(6, m - 3) + 1):
            resid = v - np.polyval(np.polyfit(u, v, deg), u)
            rss = float(resid @ resid)
            gcv = m * rss / (m - deg - 1) ** 2
            if best is None or gcv < best[0]:
                best = (gcv, rss, m - deg - 1)
        ss, dof = ss + best[1], dof + best[2]
    return ss, dof


def noise_of(data: Data, given: float | None = None) -> Noise:
    """The data set's noise level (see the module docstring)."""
    if given is not None:
        return Noise(float(given), None, "given")
    ss, dof = _replicates(data)
    if dof >= 2:
        return Noise(math.sqrt(ss / dof), float(dof), "replicates")
    ss, dof = _smooth(data)
    if dof >= 2:
        return Noise(math.sqrt(ss / dof), float(dof), "smooth fit")
    return Noise(None, None, "too few points to tell")


@dataclass(frozen=True)
class SetCheck:
    """The residuals of one data set: their rms against the noise, and their structure
    per measured column (runs test and lag-1 autocorrelation, ordered along the sweep)."""

    kind: str
    points: int
    rms: float
    noise: Noise
    excess_p: float | None
    structure: dict  # column -> {"runs", "expected_runs", "runs_p", "lag1", "lag1_p"}
    systematic: bool
    excess: bool
    #: (column, data row from 1) of each outlier (see OUTLIER)
    outliers: tuple[tuple[str, int], ...] = ()

    def to_dict(self) -> dict:
        return {"kind": self.kind, "points": self.points, "rms": self.rms,
                "noise": self.noise.level, "noise_dof": self.noise.dof,
                "noise_source": self.noise.source,
                "rms_over_noise": (self.rms / self.noise.level if self.noise.level else None),
                "excess_p": self.excess_p, "structure": self.structure,
                "systematic": self.systematic, "excess": self.excess,
                "outliers": [{"column": c, "row": k} for c, k in self.outliers]}  # fmt: skip


def check_set(data: Data, r: np.ndarray, share: float, noise: Noise) -> SetCheck:
    """Check one data set's residuals ``r`` (as :func:`residuals` orders them);
    ``share`` is the parameters the set accounts for (k n_set / N)."""
    from scipy.special import chdtrc, fdtrc

    order = np.argsort(data.columns[data.axis], kind="stable")
    structure, systematic, outliers = {}, False, []
    for i, name in enumerate(measured(data)):
        outliers += [(name, k) for k in outlier_rows(r[i * data.size : (i + 1) * data.size])]
        col = r[i * data.size : (i + 1) * data.size][order]
        runs, expected, p_runs = runs_test(col)
        rho, p_lag = lag1(col)
        structure[name] = {"runs": runs, "expected_runs": expected, "runs_p": p_runs,
                           "lag1": rho, "lag1_p": p_lag}  # fmt: skip
        systematic |= min(p_runs, p_lag) < ALPHA / 2
    rss = float(r @ r)
    dof = max(1.0, r.size - share)
    excess_p = None
    if noise.level:
        ratio = rss / dof / noise.level**2
        excess_p = float(chdtrc(dof, ratio * dof) if noise.dof is None
                         else fdtrc(dof, noise.dof, ratio))  # fmt: skip
    excess = excess_p is not None and excess_p < ALPHA
    return SetCheck(kind=data.kind, points=data.size, rms=float(np.sqrt(np.mean(r**2))),
                    noise=noise, excess_p=excess_p, structure=structure,
                    systematic=bool(systematic), excess=bool(excess),
                    outliers=tuple(outliers))  # fmt: skip


def outlier_rows(r: np.ndarray, alpha: float = ALPHA) -> list[int]:
    """The data rows (from 1) of one column's residuals ``r`` that Rosner's generalised
    ESD test finds to be outliers at the level ``alpha`` (at most a tenth of the points;
    ties, exact points, left out); a column of fewer than OUTLIER_POINTS points has none."""
    from scipy.stats import t as student

    live = np.flatnonzero(np.abs(r) >= TIE)
    n = live.size
    if n < OUTLIER_POINTS:
        return []
    rest, found, count = list(live), [], 0
    for i in range(1, max(1, n // 10) + 1):
        x = r[rest]
        sd = float(np.std(x, ddof=1))
        if sd <= 0:
            break
        j = int(np.argmax(np.abs(x - x.mean())))
        p = 1 - alpha / (2 * (n - i + 1))
        q = float(student.ppf(p, n - i - 1))
        lam = (n - i) * q / math.sqrt((n - i - 1 + q * q) * (n - i + 1))
        found.append(rest.pop(j))
        if abs(x[j] - x.mean()) / sd > lam:
            count = i
    return sorted(int(k) + 1 for k in found[:count])


def information(rss: float, n: int, k: int) -> dict[str, float]:
    """-2 ln L, AIC and BIC of ``k`` parameters whose ``n`` residuals sum to ``rss`` (see
    the module docstring)."""
    m2ll = n * math.log(2 * math.pi * max(rss, 1e-300) / n) + n
    return {"m2lnL": m2ll, "aic": m2ll + 2 * (k + 1), "bic": m2ll + (k + 1) * math.log(n)}

"""Identification of the servo maps from CSV samples (thesis §8.2, Figs 8.4, 8.5).

Any CSV with the documented columns works: ``current_mA, torque_Nm`` for the torque map and
``load_torque_Nm, onset_current_mA`` for the Coulomb map (loads all zero for the pan
disposition, which gives a constant).
"""

from __future__ import annotations

import json
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np
import pandas as pd
from numpy.polynomial import Polynomial

from tiago_ftc.config.actuator import ActuatorConfig
from tiago_ftc.errors import ConfigError

__all__ = [
    "read_samples",
    "TorqueMapFit",
    "CoulombFit",
    "fit_torque_map",
    "fit_coulomb",
    "identified_config",
    "TORQUE_COLUMNS",
    "ONSET_COLUMNS",
]

TORQUE_COLUMNS = ("current_mA", "torque_Nm")
ONSET_COLUMNS = ("load_torque_Nm", "onset_current_mA")


def read_samples(path: str | Path, columns: tuple[str, str]) -> pd.DataFrame:
    """Read a samples CSV; every problem is a :class:`ConfigError` naming the file and cell."""
    path = Path(path)
    if not path.is_file():
        raise ConfigError("file not found (expected a CSV file)", file=str(path))
    try:
        df = pd.read_csv(path, dtype=str, skipinitialspace=True)
    except (pd.errors.ParserError, pd.errors.EmptyDataError, UnicodeDecodeError) as exc:
        raise ConfigError(f"not a readable CSV: {exc}", file=str(path)) from None
    missing = [c for c in columns if c not in df.columns]
    if missing:
        raise ConfigError(
            f"missing column(s) {', '.join(missing)}; expected {', '.join(columns)} "
            f"(found {', '.join(map(str, df.columns)) or 'none'})",
            file=str(path),
        )
    out = {}
    for c in columns:
        vals = pd.to_numeric(df[c], errors="coerce")
        bad = vals.isna() | ~np.isfinite(vals.fillna(0.0))
        if bad.any():
            row = int(np.flatnonzero(bad.values)[0])
            raise ConfigError(
                f"non-numeric value {df[c].iloc[row]!r} (expected a number)",
                file=str(path),
                key_path=f"row {row + 2}, column {c}",
            )
        out[c] = vals.astype(float).values
    return pd.DataFrame(out)


@dataclass(frozen=True)
class TorqueMapFit:
    """Fitted K_τ*(i) (numpy.polyval order, current in mA → torque in N·m)."""

    coefficients: list[float]
    degree: int
    rms_residual_Nm: float
    max_residual_Nm: float
    samples: int
    current_range_mA: tuple[float, float]
    invertible: bool
    min_slope_Nm_per_mA: float

    def evaluate(self, current_mA) -> np.ndarray:
        """K_τ*(i), N·m."""
        return np.polyval(self.coefficients, np.asarray(current_mA, float))

    def to_dict(self) -> dict:
        return asdict(self)


@dataclass(frozen=True)
class CoulombFit:
    """Fitted τ_C(load) (polyval order, load in N·m → N·m)."""

    coefficients: list[float]
    degree: int
    rms_residual_Nm: float
    samples: int
    load_range_Nm: tuple[float, float]
    stiction_Nm: float | None

    def to_dict(self) -> dict:
        return asdict(self)


def fit_torque_map(df: pd.DataFrame, degree: int = 5, source: str | None = None) -> TorqueMapFit:
    """Least-squares polynomial fit of torque against current, with an invertibility check.

    Raises
    ------
    ConfigError
        Fewer distinct points than the polynomial needs, or a fitted map whose slope is not
        positive over the sampled current range (not invertible).
    """
    i, tau = df["current_mA"].values, df["torque_Nm"].values
    if np.unique(i).size < degree + 1:
        raise ConfigError(
            f"{np.unique(i).size} distinct currents cannot fix a degree-{degree} polynomial "
            f"(need at least {degree + 1})",
            file=source,
        )
    # Polynomial.fit works in a scaled domain (currents are O(1e3), i⁵ is O(1e18)), then converts.
    p = Polynomial.fit(i, tau, degree).convert()
    coef = list(p.coef[::-1])
    coef = [0.0] * (degree + 1 - len(coef)) + coef
    res = tau - np.polyval(coef, i)
    grid = np.linspace(i.min(), i.max(), 4001)
    slope = np.polyval(np.polyder(coef), grid)
    fit = TorqueMapFit(
        coefficients=[float(c) for c in coef],
        degree=degree,
        rms_residual_Nm=float(np.sqrt(np.mean(res**2))),
        max_residual_Nm=float(np.abs(res).max()),
        samples=int(len(i)),
        current_range_mA=(float(i.min()), float(i.max())),
        invertible=bool(slope.min() > 0),
        min_slope_Nm_per_mA=float(slope.min()),
    )
    if not fit.invertible:
        where = float(grid[int(np.argmin(slope))])
        raise ConfigError(
            f"the fitted torque map is not invertible: its slope is {slope.min():.3g} N·m/mA "
            f"at {where:.0f} mA (it must increase over the whole range); check the samples or "
            "lower the degree",
            file=source,
        )
    return fit


def fit_coulomb(
    df: pd.DataFrame,
    torque_map: list[float],
    degree: int = 5,
    source: str | None = None,
    breakaway: pd.DataFrame | None = None,
) -> CoulombFit:
    """Coulomb friction against load from motion-onset set-points.

    At the onset ``K_τ*(i_onset) = load + τ_C(load)``, so ``τ_C = K_τ*(i_onset) − load``; the
    polynomial degree drops to the number of distinct loads minus one (a constant for the pan
    disposition, whose load is zero).
    """
    load, i = df["load_torque_Nm"].values, df["onset_current_mA"].values
    if len(load) < 2:
        raise ConfigError("need at least 2 onset samples", file=source)
    tc = np.polyval(torque_map, i) - load
    deg = int(min(degree, np.unique(load).size - 1))
    if deg == 0:
        coef = [float(np.mean(tc))]
    else:
        coef = [float(c) for c in Polynomial.fit(load, tc, deg).convert().coef[::-1]]
        coef = [0.0] * (deg + 1 - len(coef)) + coef
    res = tc - np.polyval(coef, load)
    st = None
    if breakaway is not None:
        st = float(
            np.mean(
                np.polyval(torque_map, breakaway["onset_current_mA"].values)
                - breakaway["load_torque_Nm"].values
            )
        )
    return CoulombFit(
        coefficients=coef,
        degree=deg,
        rms_residual_Nm=float(np.sqrt(np.mean(res**2))),
        samples=int(len(load)),
        load_range_Nm=(float(load.min()), float(load.max())),
        stiction_Nm=st,
    )


def identified_config(
    base: ActuatorConfig,
    torque: TorqueMapFit,
    coulomb: CoulombFit | None = None,
    joint: str = "tilt",
) -> ActuatorConfig:
    """``base`` with the fitted maps substituted (validated again)."""
    data = json.loads(base.model_dump_json())
    data["name"] = f"{base.name}-identified"
    data["torque_map"] = torque.coefficients
    if coulomb is not None:
        if joint == "pan":
            data["friction"]["coulomb_pan"] = float(max(coulomb.coefficients[-1], 0.0))
        else:
            data["friction"]["coulomb_tilt"] = coulomb.coefficients
            data["friction"]["coulomb_tilt_range"] = list(coulomb.load_range_Nm)
        if coulomb.stiction_Nm is not None:
            data["friction"]["static"] = coulomb.stiction_Nm
    return ActuatorConfig.model_validate(data)

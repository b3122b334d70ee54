"""The single-joint test bench of thesis §8.4: one servo, a pendulum mass, a PDC law.

The plant is the "true" actuator with stick–slip (Karnopp) friction at the output; the
controller knows only the identified model. The PDC is designed with the same weighted-Bryson
weights and D-stability strip as the head (one rule: the bench joint is linear once gravity is
compensated), and its velocity is measured with noise (the RUIO cannot exist for one joint).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pandas as pd

from tiago_ftc.actuator.compensation import current_for_torque, linear_current
from tiago_ftc.actuator.model import cemf_coefficient, torque_from_current
from tiago_ftc.config.actuator import ActuatorConfig, BenchConfig
from tiago_ftc.config.models import SynthesisConfig
from tiago_ftc.synthesis.pdc import PDCDesign, synthesize_pdc
from tiago_ftc.takagi_sugeno.augment import AugmentedModel
from tiago_ftc.takagi_sugeno.model import zoh

__all__ = [
    "BenchDesign",
    "bench_geometry",
    "bench_model",
    "design_bench_pdc",
    "simulate_bench",
    "bench_metrics",
]

G0 = 9.8
HEAD_GRAVITY_TORQUE = 0.661 * G0 * 0.098  # m2·g·L of the head, N·m (thesis Table 3.2)

#: The bench stands for the tilt joint: its Bryson weights are the tilt's (index 1).
BENCH_JOINT = 1


@dataclass(frozen=True)
class BenchDesign:
    """The bench PDC on ξ = [x_I, θ̇, θ, τ] (a :class:`PDCDesign` of one rule) and its inertia.

    Attributes
    ----------
    pdc : PDCDesign
        Gains, poles, verification, integral gain, as for the head.
    inertia : float
        Joint-side inertia the model was built with, kg·m².
    psi : float
        Apkarian filter gain the gains were designed for, 1/s.
    """

    pdc: PDCDesign
    inertia: float
    psi: float

    @property
    def K(self) -> np.ndarray:
        """(1, 4) gain on ξ = [x_I, θ̇, θ, τ]."""
        return self.pdc.K[0]

    @property
    def poles(self) -> np.ndarray:
        """Closed-loop poles of the one rule."""
        return self.pdc.poles[0]

    @property
    def min_margin(self) -> float:
        return self.pdc.verification.min_margin

    @property
    def verified(self) -> bool:
        return self.pdc.verification.verified


def bench_geometry(bench: BenchConfig, act: ActuatorConfig) -> tuple[float, float]:
    """(distance d, total inertia J): d gives m·g·d = m2·g·L of the head."""
    d = bench.distance if bench.distance is not None else HEAD_GRAVITY_TORQUE / (bench.mass * G0)
    return d, act.rotor_inertia + bench.mass * d * d


def bench_model(J: float, ts: float, psi: float, integral_gain: float = 1.0) -> AugmentedModel:
    """The one-rule augmented model of the bench joint (docs/synthesis.md with one joint).

    ``ξ = [x_I, θ̇, θ, τ]``: integral state, the ZOH double integrator ``J θ̈ = τ`` (gravity is
    compensated, so the joint is linear and one rule is exact), and the Apkarian filter.

    Parameters
    ----------
    J : float
        Joint-side inertia, kg·m².
    ts : float
        Sample time, s.
    psi : float
        Apkarian filter gain, 1/s.
    integral_gain : float
        κ of ``x_I⁺ = x_I + κ (θ − θ_des)``.
    """
    Ad, Bd = zoh(np.array([[0.0, 0.0], [1.0, 0.0]]), np.array([[1.0 / J], [0.0]]), ts)
    A = np.zeros((1, 4, 4))
    A[0, 0, 0], A[0, 0, 2] = 1.0, integral_gain
    A[0, 1:3, 1:3] = Ad
    A[0, 1:3, 3:4] = Bd
    A[0, 3, 3] = 1.0 - psi * ts
    B = np.array([[0.0], [0.0], [0.0], [psi * ts]])
    return AugmentedModel(
        A=A,
        B=B,
        state_names=["xI", "dtheta", "theta", "tau"],
        integral=True,
        integral_gain=integral_gain,
        joints=(BENCH_JOINT,),
    )


def design_bench_pdc(
    *, inertia: float, ts: float, synthesis: SynthesisConfig, variant: str = "weighted-bryson"
) -> BenchDesign:
    """The bench PDC through :func:`~tiago_ftc.synthesis.pdc.synthesize_pdc` (docs/actuator.md).

    Same tuning, weights (the tilt joint's), strip, solver, ψ and integral convention as the
    head's ``variant``; verified like every design.

    Raises
    ------
    InfeasibleError, NumericalError
    """
    psi = synthesis.psi if synthesis.psi is not None else 1.0 / ts
    gain = ts if synthesis.integral == "time" else 1.0
    aug = bench_model(inertia, ts, psi, gain)
    v = synthesis.variants[variant].model_copy(update={"integral": True})
    pdc = synthesize_pdc(
        f"bench:{variant}",
        aug,
        v,
        synthesis.weights,
        synthesis.region.target,
        synthesis.solver,
        ["bench"],
    )
    return BenchDesign(pdc=pdc, inertia=inertia, psi=psi)


def _stribeck(act: ActuatorConfig, v: float, load: float, joint: str) -> float:
    f = act.friction
    tc = float(f.coulomb(load, joint))
    return tc + (f.static - tc) * math.exp(-((v / f.stribeck_velocity) ** 2))


def simulate_bench(
    true: ActuatorConfig,
    model: ActuatorConfig,
    bench: BenchConfig,
    design: BenchDesign,
    joint: str,
    compensation: bool,
) -> pd.DataFrame:
    """Run the bench; returns one row per 10 ms sample (SI units, current in mA).

    Plant integration: semi-implicit Euler at ``ts/substeps`` with Karnopp stick–slip friction
    (the joint sticks while |θ̇| is below 1e-4 rad/s and the driving torque is below stiction).
    """
    d, J = bench_geometry(bench, true)
    mgd = bench.mass * G0 * d
    n = int(round(bench.duration / bench.ts))
    t = np.arange(n) * bench.ts
    ref = bench.reference
    A = np.deg2rad(ref.amplitude_deg)
    phase = ref.omega * t + ref.chirp * t**2
    th_des, dth_des = A * np.sin(phase), A * np.cos(phase) * (ref.omega + 2 * ref.chirp * t)
    rng = np.random.default_rng(bench.seed)
    nv = rng.normal(0.0, bench.velocity_noise, n)
    npos = rng.normal(0.0, bench.position_noise, n)
    K = design.K.ravel()
    psi_ts = design.psi * bench.ts  # the filter the gains were designed with
    kappa = design.pdc.integral_gain  # and the integral convention
    kc = cemf_coefficient(true)
    grav = joint == "tilt"
    h = bench.ts / bench.substeps
    v_stick = 1e-4
    th, v, xI, tauf = 0.0, 0.0, 0.0, 0.0
    rows = np.zeros((n, 10))
    for k in range(n):
        th_m, v_m = th + npos[k], v + nv[k]
        u_f = -(K[0] * xI + K[1] * (v_m - dth_des[k]) + K[2] * (th_m - th_des[k]) + K[3] * tauf)
        G_m = (
            -mgd * math.sin(th_m) if grav else 0.0
        )  # gravity torque to hold the pendulum (inverted)
        tau_des = tauf + G_m
        load = abs(G_m)
        if compensation:
            # Friction is fed forward with the reference velocity's sign: the measured one is noisy.
            i = float(current_for_torque(model, tau_des, dth_des[k], load, joint))
        else:
            i = float(linear_current(model, tau_des))
        tau_m = float(torque_from_current(true, i))
        fric_out = 0.0
        for _ in range(bench.substeps):
            G = -mgd * math.sin(th) if grav else 0.0
            drive = tau_m - kc * v - G
            L = abs(G)
            if abs(v) < v_stick and abs(drive) <= true.friction.static:
                v, a, fr = 0.0, 0.0, drive
            else:
                s = math.copysign(1.0, v if abs(v) >= v_stick else drive)
                fr = s * _stribeck(true, v, L, joint) + true.friction.viscous * v
                a = (drive - fr) / J
                v_new = v + h * a
                if abs(v) >= v_stick and v * v_new < 0 and abs(drive) <= true.friction.static:
                    v_new = 0.0  # friction cannot reverse the motion: stick at the crossing
                v = v_new
            th += h * v
            fric_out = fr
        rows[k] = (t[k], th, th_des[k], v, v_m, tau_des, i, tau_m, fric_out, u_f)
        xI += kappa * (th_m - th_des[k])
        tauf = (1.0 - psi_ts) * tauf + psi_ts * u_f
    return pd.DataFrame(
        rows,
        columns=[
            "t",
            "theta",
            "theta_des",
            "dtheta",
            "dtheta_meas",
            "tau_des",
            "current_mA",
            "tau_motor",
            "friction",
            "u_f",
        ],
    )


def bench_metrics(df: pd.DataFrame, bench: BenchConfig) -> dict:
    """Tracking errors (deg): over the whole run and after ``settle_time``."""
    e = np.rad2deg(df.theta - df.theta_des).values
    after = df.t.values >= bench.settle_time
    return {
        "mse_deg2": float(np.mean(e**2)),
        "rms_after_settle_deg": float(np.sqrt(np.mean(e[after] ** 2))),
        "max_abs_after_settle_deg": float(np.max(np.abs(e[after]))),
        "within_band": bool(np.max(np.abs(e[after])) <= bench.band_deg),
        "band_deg": bench.band_deg,
        "settle_time_s": bench.settle_time,
        "max_current_mA": float(np.max(np.abs(df.current_mA))),
    }

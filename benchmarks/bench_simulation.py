"""Benchmark: µs per closed-loop step and runs per second for each controller (60 s runs),
beside a plain SciPy ``solve_ivp`` loop of the same plant in the same process.

Run with ``make bench``. Targets: a 60 s ``complete-pio`` run ≤ 50 ms of
simulation wall time (≤ 8 µs per step) after compilation and ≥ 30× faster than solve_ivp.

Then the same controller on the MuJoCo plant (``plant: {engine: mujoco}``; MuJoCo's RK4 at
1 ms, the controller's step as generated C): the loop's wall time of a 60 s run without a
load, with the point force (stepped in Python every 1 ms while it acts) and with payload
bodies, beside MuJoCo's own 60,000 RK4 steps without a controller. Target: the run without a
load ≤ 1 s.
"""

from __future__ import annotations

import tempfile
import time
from pathlib import Path

import numpy as np
from rich.console import Console
from rich.markup import escape
from rich.table import Table
from scipy.integrate import solve_ivp

from tiago_ftc.config.loader import default_config_path, load_config
from tiago_ftc.config.models import RobotConfig, SynthesisConfig
from tiago_ftc.config.names import load_controller, load_scenario
from tiago_ftc.model.dynamics import HeadDynamics
from tiago_ftc.pipeline.compile_cache import loop_compilers, native
from tiago_ftc.pipeline.synthesis_store import ensure_synthesis
from tiago_ftc.sim.closed_loop import build_closed_loop
from tiago_ftc.sim.layout import LoopLayout
from tiago_ftc.sim.run import loop_spec, scenario_inputs
from tiago_ftc.sim.scenario import initial_position

REPEATS = 5


def _closed_form_plant(dyn: HeadDynamics):
    """NumPy closed forms of docs/model.md, parameters read off the derived model.

    Returns ``(rhs, gravity)``: ``rhs(x, tau, mag)`` for a vertical force of ``mag`` N at COG2
    (φ = 0, which loads the tilt joint only) and ``gravity(theta2) -> G2``.
    """
    M0 = dyn.mass_matrix([0.0, 0.0])
    k = dyn.mass_matrix([0.0, np.pi / 2])[0, 0] - M0[0, 0]
    M11_0, M22 = M0[0, 0], M0[1, 1]
    mgl = -dyn.gravity([0.0, np.pi / 2])[1]
    L = float(dyn.chain.com[-1][0])

    def gravity(q2: float) -> float:
        return -mgl * np.sin(q2)

    def rhs(x, tau, mag):
        _, q2, v1, v2 = x
        s2 = np.sin(q2)
        M11 = M11_0 + k * s2 * s2
        C21 = -0.5 * np.sin(2 * q2) * k
        a1 = (tau[0] + 2 * C21 * v1 * v2) / M11
        a2 = (tau[1] + mag * L * s2 - C21 * v1 * v1 - gravity(q2)) / M22
        return np.array([v1, v2, a1, a2])

    return rhs, gravity


def scipy_loop(dyn: HeadDynamics, scenario, n_steps: int, ts: float) -> float:
    """Seconds per step of a Python loop calling solve_ivp once per sample with a PD law."""
    lay = LoopLayout((), 2, 4, scenario.substeps)
    t, inp = scenario_inputs(scenario, lay, ts, 0)
    th, dth, force = lay.inputs["theta_des"], lay.inputs["dtheta_des"], lay.inputs["force"]
    rhs, gravity = _closed_form_plant(dyn)
    Kp, Kd = np.array([0.125, 0.625]), np.array([0.128, 0.136])
    s = np.zeros(4)
    t0 = time.perf_counter()
    for k in range(n_steps):
        q, qd = s[:2], s[2:]
        tau = Kp * (inp[k, th] - q) + Kd * (inp[k, dth] - qd) + np.array([0.0, gravity(q[1])])
        mag = inp[k, force][0]
        s = solve_ivp(
            lambda _t, x, tau=tau, mag=mag: rhs(x, tau, mag), (0.0, ts), s, rtol=1e-8, atol=1e-10
        ).y[:, -1]
    return (time.perf_counter() - t0) / n_steps


def main() -> None:
    robot = load_config(default_config_path("robot", "tiago_head"), RobotConfig)
    syn = load_config(default_config_path("synthesis", "thesis"), SynthesisConfig)
    scen = load_scenario("mass-on-top")
    with tempfile.TemporaryDirectory() as tmp:
        designs = ensure_synthesis(
            robot=robot, synthesis=syn, variants=list(syn.variants), out=Path(tmp)
        ).result
    rows = []
    cases = [
        (n, b, scen)
        for n in ("complete", "complete-pio", "no-integral", "pid")
        for b in ("compiled", "vm")
    ]
    # the whole hardware chain (docs/simulation.md: sensors, latency, MX-64 servo) beside the ideal loop
    cases += [
        (n, "compiled", load_scenario("mass-on-top-hw")) for n in ("complete", "complete-pio")
    ]
    for name, backend, sc in cases:
        ctrl = load_controller(name)
        label = name if sc is scen else f"{name} (hardware chain)"
        tb = time.perf_counter()
        loop = build_closed_loop(
            loop_spec(robot, syn, sc, ctrl, designs), **loop_compilers(backend)
        )
        t, inp = scenario_inputs(sc, loop.layout, syn.ts, 0)
        n = len(t)
        loop.prepare(n)
        build = time.perf_counter() - tb
        x0 = loop.x0(initial_position(sc, robot), (0.0, 0.0))
        times = []
        for _ in range(REPEATS):
            t0 = time.perf_counter()
            loop.run(x0, inp)
            times.append(time.perf_counter() - t0)
        best = min(times)
        rows.append((label, backend, build, best, best / n * 1e6, 1.0 / best))
    dyn = HeadDynamics.default()
    n_ivp = 500
    per_step_ivp = scipy_loop(dyn, scen, n_ivp, syn.ts)
    tab = Table(title=f"closed loop, 60 s mass-on-top ({n} steps), best of {REPEATS}")
    for c in (
        "controller",
        "backend",
        "build+compile [s]",
        "run [ms]",
        "µs/step",
        "runs/s",
        "× solve_ivp",
    ):
        tab.add_column(escape(c))  # "[s]" is a unit, not rich markup
    for name, backend, build, best, us, rps in rows:
        tab.add_row(
            name,
            backend,
            f"{build:.2f}",
            f"{best * 1e3:.1f}",
            f"{us:.2f}",
            f"{rps:.1f}",
            f"{per_step_ivp * 1e6 / us:.0f}",
        )
    tab.add_row(
        "PD + solve_ivp loop",
        "python",
        "—",
        f"{per_step_ivp * n * 1e3:.0f} (extrapolated)",
        f"{per_step_ivp * 1e6:.1f}",
        f"{1 / (per_step_ivp * n):.2f}",
        "1",
    )
    Console(width=220).print(tab)
    mujoco_table(robot, syn, designs)


def mujoco_table(robot, syn, designs) -> None:
    """The 60 s complete-pio runs on the MuJoCo plant (module docstring), best of REPEATS."""
    try:
        import mujoco
    except ImportError:
        Console().print("MuJoCo plant: skipped (the mujoco extra is not installed)")
        return
    from tiago_ftc.sim.mujoco_plant import build_head, run_on_mujoco

    ctrl = load_controller("complete-pio")
    tab = Table(title=f"complete-pio on the MuJoCo plant, 60 s runs, best of {REPEATS}")
    for c in ("scenario", "what MuJoCo steps", "loop [s]", "µs/sample", "MSE θ1 / θ2 [deg²]"):
        tab.add_column(escape(c))
    head = build_head(robot, load_scenario("no-fault"))
    times = []
    for _ in range(REPEATS):
        mujoco.mj_resetData(head.model, head.data)
        t0 = time.perf_counter()
        mujoco.mj_step(head.model, head.data, nstep=60_000)
        times.append(time.perf_counter() - t0)
    tab.add_row("—", "60,000 RK4 steps, no controller", f"{min(times):.3f}", "—", "—")
    for name, what in (
        ("no-fault", "the head, no load"),
        ("mass-on-top", "point force: a constant one in C, its edges per ms in Python"),
        ("leaning-person", "a time-varying point force, per ms in Python"),
        ("mass-on-top-body", "a welded box (a free body and its welds)"),
    ):
        sc = load_scenario(name)
        sc = sc.model_copy(update={"plant": sc.plant.model_copy(update={"engine": "mujoco"})})
        spec = loop_spec(robot, syn, sc, ctrl, designs)
        walls, res = [], None
        for _ in range(REPEATS):
            res = run_on_mujoco(spec, sc, duration=60.0, compile=native)
            walls.append(res.wall_time_s)
        mse = res.mse_deg2()
        n = len(res.data)
        tab.add_row(
            name, what, f"{min(walls):.3f}", f"{min(walls) / n * 1e6:.0f}",
            f"{mse[0]:.3g} / {mse[1]:.3g}",
        )  # fmt: skip
    Console(width=220).print(tab)


if __name__ == "__main__":
    main()

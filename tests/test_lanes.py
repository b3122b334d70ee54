"""The batch driver's vector step (tiago_ftc.sim.lanes): every lane is the scalar step, bit for bit.

Two references: the same driver built with one lane (the scalar step, run by run), and the
single-run horizon ``tiago_ftc_run``. Lane widths 2 and 8 without a target attribute run on
any x86-64 or ARM CPU (GCC lowers the vectors to what the CPU has); the plan of this machine
(:func:`~tiago_ftc.pipeline.compile_cache.lane_plan`, AVX2 where present) is tested as well.
"""

from __future__ import annotations

import casadi as ca
import numpy as np
import pytest

from tests.test_sim import _variant
from tiago_ftc.config.names import load_controller
from tiago_ftc.pipeline.compile_cache import build_library, lane_plan
from tiago_ftc.sim.closed_loop import DivergenceRule
from tiago_ftc.sim.codegen import PREMISES_NAME, CompiledLoop, generate_source, generate_sources
from tiago_ftc.sim.lanes import lanes_source
from tiago_ftc.sim.recipe import BatchInputs

PLANS = [(2, None), (8, None), lane_plan()]


@pytest.fixture(scope="module")
def designs(robot_cfg, synth_cfg, tmp_path_factory):
    """The designs of ``complete-pio`` (its variants only)."""
    from tiago_ftc.config.controller import required_variants
    from tiago_ftc.pipeline.synthesis_store import ensure_synthesis

    variants = required_variants(synth_cfg, [load_controller("complete-pio")])
    out = tmp_path_factory.mktemp("synth")
    return ensure_synthesis(
        robot=robot_cfg, synthesis=synth_cfg, variants=variants, out=out, pole_map=False
    ).result


def _library(
    step: ca.Function, premises: ca.Function, lanes: int, target, split: bool = True
) -> CompiledLoop:
    """The library as sweeps build it (the vector step in a file of its own), or in one file."""
    src = generate_sources(step, premises, lanes, target) if split and lanes > 1 else None
    if split and lanes > 1:
        assert src is not None  # the two-file build is the one exercised
    lib = build_library(step.name(), src or generate_source(step, premises, lanes, target))
    return CompiledLoop(
        lib, step.size1_in(0), step.size1_in(1), step.size1_out(1), premises.size1_out(0)
    )


#: No divergence rules (a non-finite log still ends a run).
NO_RULES = (np.zeros(0, dtype=np.int64), np.zeros((0, 2)))


def _encoded(rules, names: list[str]):
    """Divergence rules as the compiled driver takes them (signal index, scale, threshold)."""
    idx = np.array([names.index(r.signal) for r in rules], dtype=np.int64)
    return idx, np.array([(r.scale, r.threshold) for r in rules], dtype=float).reshape(-1, 2)


def _toy():
    """A step of every kind of statement: arithmetic, constants (−0 and a negative one),
    sin/cos of one value (paired), sines and cosines of different values, fmin/fmax, floor,
    sqrt, fabs, tanh, atan2, pow, comparisons and if_else."""
    s = ca.SX.sym("s", 3)
    u = ca.SX.sym("u", 2)
    a = s[0] + 0.01 * u[0]
    b = ca.sin(a) * ca.cos(a) + ca.fmin(ca.fmax(s[1], -2.0), 2.0)
    c = ca.sin(s[2]) + ca.floor(10 * s[1]) / 10 - (-0.0) * s[0]
    c = ca.cos(c) + ca.sqrt(ca.fabs(c) + 1) + ca.tanh(u[1]) + ca.atan2(s[1], 1 + s[0] ** 2)
    d = ca.if_else(s[0] > 0.3, s[1] ** 3, ca.power(ca.fabs(s[2]) + 0.5, 1.7))
    # contracting, so that the runs stay finite (a non-finite log would end them)
    nxt = ca.vertcat(
        0.99 * s[0] + 0.05 * ca.tanh(b),
        0.98 * s[1] + 0.05 * ca.tanh(c),
        0.97 * s[2] + 0.05 * ca.tanh(d),
    )
    log = ca.vertcat(b, c, d, ca.sin(s[2]) * ca.cos(s[2]) / (1 + s[0] ** 2))
    step = ca.Function("toy_step", [s, u], [nxt, log], ["s", "u"], ["s_next", "log"], {"cse": True})
    prem = ca.Function(PREMISES_NAME, [s], [ca.vertcat(ca.cos(s[2]), s[1])], ["s"], ["z"])
    return step, prem


@pytest.mark.parametrize(("lanes", "target"), PLANS)
def test_translated_toy_step_equals_the_scalar_step_in_every_lane(lanes, target):
    step, prem = _toy()
    assert lanes_source(step, "tiago_ftc_lanes", lanes, target) is not None
    lane_lib = _library(step, prem, lanes, target)
    one_file = _library(step, prem, lanes, target, split=False)
    scalar_lib = _library(step, prem, 1, None)
    rng = np.random.default_rng(7)
    R, N = 2 * lanes + 3, 400  # whole groups, and a last group with idle lanes
    X0 = rng.uniform(-1, 1, (R, 3))
    U = rng.normal(size=(R, N, 2))
    inputs = BatchInputs.from_array(np.arange(N) * 0.01, U)
    cols = np.arange(6)  # the log and the true premises (the vector step computes them)
    got = lane_lib.run_batch(X0, inputs, cols, NO_RULES)
    ref = scalar_lib.run_batch(X0, inputs, cols, NO_RULES)
    alone = one_file.run_batch(X0, inputs, cols, NO_RULES)
    for x, y, z in zip(got, ref, alone, strict=True):
        assert np.array_equal(x, y, equal_nan=True) and np.array_equal(z, y, equal_nan=True)
    assert (got[1] == N).all()
    for r in range(R):
        _, log = scalar_lib.run(X0[r], U[r])
        assert np.array_equal(got[0][r][:4], log.T)
    assert np.isfinite(got[0]).all() and got[0].std() > 0.1  # a real trajectory
    assert np.isfinite(got[1]).all() and (got[1] > 0).all()


def test_sin_and_cos_pair_only_while_their_argument_is_unchanged():
    """A sine and a cosine of one variable become one sincos loop, unless the variable is
    written between them (CasADi reuses its work variables): then each stays its own."""
    x = ca.SX.sym("x")
    step = ca.Function("f", [x], [x])  # one input, one output: the shape of the text below
    head = (
        "static int casadi_f0(const casadi_real** arg, casadi_real** res, casadi_int* iw, "
        "casadi_real* w, int mem) {\n"
    )

    def translate(*statements):
        body = "\n".join(f"  {st}" for st in statements)
        src = f"{head}  casadi_real a0, a1, a2;\n  a0=arg[0]? arg[0][0] : 0;\n{body}\n"
        src += "  if (res[0]!=0) res[0][0]=a2;\n  return 0;\n}\n"
        return lanes_source(step, "g", 2, generated=src)

    paired = translate("a1=sin(a0);", "a2=(a0*a1);", "a2=cos(a0);")
    assert "a1[l] = sin(x); t" in paired and "a2=t" in paired
    apart = translate("a1=sin(a0);", "a0=(a0+a1);", "a2=cos(a0);")
    assert "a1[l]=sin(a0[l]);" in apart and "a2[l]=cos(a0[l]);" in apart
    assert "sin(x)" not in apart
    self_arg = translate("a0=sin(a0);", "a2=cos(a0);")  # the sine overwrote its argument
    assert "a0[l]=sin(a0[l]);" in self_arg and "a2[l]=cos(a0[l]);" in self_arg


def test_a_step_that_is_not_straight_line_code_is_not_translated():
    x = ca.MX.sym("x", 2)
    u = ca.MX.sym("u", 1)
    inner = ca.Function("inner", [x], [ca.sin(x)])
    step = ca.Function("mx_step", [x, u], [inner(x) + u, x])
    assert lanes_source(step, "tiago_ftc_lanes", 8) is None
    sx_step, _ = _toy()
    assert lanes_source(sx_step, "tiago_ftc_lanes", 3) is None  # not a vector width


@pytest.mark.parametrize(("lanes", "target"), PLANS)
def test_lanes_batch_of_the_closed_loop_equals_the_scalar_batch(
    robot_cfg, synth_cfg, designs, lanes, target
):
    """The sweep's ``complete-pio`` loop, fourteen runs whose load comes on at different
    times, twelve diverging (two at their first sample, one with a NaN log) (so lanes go idle mid-group and the
    driver switches from the vector step to run-by-run stepping): kept signals and the valid
    lengths equal the one-lane driver's, bit for bit."""
    from tiago_ftc.sim.batch import batch_inputs, divergence_rules
    from tiago_ftc.sim.closed_loop import build_closed_loop
    from tiago_ftc.sim.run import loop_spec

    t_on = [0.2, 0.4, 0.6, 0.8, 1.0, 1.2, 1.4, 2.5, 0.3, 0.5, 0.7, 0.9, 1.1, 3.0]  # s
    runs = [
        _variant(
            "mass-on-top", duration=2.0, **{"fault.magnitude.t_on": t, "fault.magnitude.rise": 0.1}
        )
        for t in t_on
    ]
    spec = loop_spec(robot_cfg, synth_cfg, runs[0], load_controller("complete-pio"), designs)
    vm = build_closed_loop(spec)  # for its step and premises, and the layout
    step = vm.step
    layout = vm.layout
    s = ca.SX.sym("s", layout.n_state)
    prem_fn = ca.Function(
        PREMISES_NAME,
        [s],
        [
            vm.blocks.scheduler.premises(
                ca.vertcat(s[vm.layout.state["qd"]], s[vm.layout.state["q"]])
            )
        ],
        ["s"],
        ["z"],
    )
    lane_lib = _library(step, prem_fn, lanes, target)
    scalar_lib = _library(step, prem_fn, 1, None)
    inputs = batch_inputs(vm, runs, robot=robot_cfg, seeds=list(range(len(runs))))
    X0 = np.stack([vm.x0([0.0, 0.0], [0.0, 0.0])] * len(runs))
    qd = vm.layout.state["qd"].start
    X0[3, qd] = 35.0  # θ̇1 far beyond its limit: diverges at its first sample
    X0[5, qd + 1] = np.nan  # a non-finite log from the first sample
    # a load above 2.5 N (of its 4.9) ends a run: each run stops soon after its load comes
    # on, two never (their load comes after the 2 s)
    div = divergence_rules(robot_cfg) + (DivergenceRule("force", 1.0, 2.5),)
    names = vm.signal_names()
    cols = np.arange(len(names))  # the log and the true premises
    got = lane_lib.run_batch(X0, inputs, cols, _encoded(div, names))
    ref = scalar_lib.run_batch(X0, inputs, cols, _encoded(div, names))
    for x, y in zip(got, ref, strict=True):
        assert np.array_equal(x, y, equal_nan=True)
    n_valid = got[1]
    N = inputs.t.size
    assert n_valid[3] == n_valid[5] == 1
    assert (n_valid < N).sum() == 12 and len(set(n_valid.tolist())) == 12
    assert np.isnan(got[0][5][:, 0]).any()  # its log is not finite
    assert n_valid[7] == n_valid[13] == N


def test_lanes_batch_through_the_hardware_chain_equals_the_scalar_batch(
    robot_cfg, synth_cfg, designs
):
    """The whole hardware chain (encoder quantisation — a floor —, the velocity register,
    a sample of latency, the servo's current quantisation, torque map, back-EMF and smoothed
    friction, 14 sub-steps) in this machine's lanes: the same bits as the one-lane driver."""
    from tiago_ftc.sim.batch import batch_inputs, divergence_rules
    from tiago_ftc.sim.closed_loop import build_closed_loop
    from tiago_ftc.sim.run import loop_spec

    lanes, target = lane_plan()
    runs = [
        _variant("mass-on-top-hw", duration=0.6, **{"fault.magnitude.t_on": t})
        for t in (0.05, 0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4, 0.45, 0.5, 0.55)
    ]
    spec = loop_spec(robot_cfg, synth_cfg, runs[0], load_controller("complete-pio"), designs)
    vm = build_closed_loop(spec)
    assert lanes_source(vm.step, "tiago_ftc_lanes", lanes, target) is not None
    s = ca.SX.sym("s", vm.layout.n_state)
    prem_fn = ca.Function(
        PREMISES_NAME,
        [s],
        [vm.blocks.scheduler.premises(s[0:4])],  # the plant's [q̇; q]
    )
    lane_lib = _library(vm.step, prem_fn, lanes, target)
    scalar_lib = _library(vm.step, prem_fn, 1, None)
    inputs = batch_inputs(vm, runs, robot=robot_cfg, seeds=list(range(len(runs))))
    X0 = np.stack([vm.x0(np.deg2rad([5.0, -3.0]), [0.0, 0.0])] * len(runs))
    names = vm.signal_names()
    cols = np.arange(len(names))
    got = lane_lib.run_batch(X0, inputs, cols, _encoded(divergence_rules(robot_cfg), names))
    ref = scalar_lib.run_batch(X0, inputs, cols, _encoded(divergence_rules(robot_cfg), names))
    for x, y in zip(got, ref, strict=True):
        assert np.array_equal(x, y, equal_nan=True)
    assert (got[1] == inputs.t.size).all()
    current = got[0][:, names.index("current2_mA")]
    assert np.unique(current).size > 10  # the servo's current moved through its quanta


def test_a_compiler_that_cannot_build_the_lanes_falls_back_to_one_lane(
    robot_cfg, synth_cfg, designs, monkeypatch, tmp_path
):
    """Where the vector step does not compile (a compiler without GCC's vector extensions),
    a sweep's loop is built with the one-lane driver: still batched, the same numbers."""
    from tiago_ftc.pipeline import compile_cache
    from tiago_ftc.sim import codegen
    from tiago_ftc.sim import lanes as lanes_mod
    from tiago_ftc.sim.batch import batch_inputs, divergence_rules
    from tiago_ftc.sim.closed_loop import build_closed_loop
    from tiago_ftc.sim.run import loop_spec

    monkeypatch.setenv("TIAGO_FTC_CACHE", str(tmp_path))
    scen = _variant("mass-on-top", duration=0.5)
    spec = loop_spec(robot_cfg, synth_cfg, scen, load_controller("complete"), designs)
    good = build_closed_loop(spec, compiler=compile_cache.compile_loop)
    for mod in (codegen, lanes_mod):  # the one-file and the two-file builds
        monkeypatch.setattr(mod, "lanes_source", lambda *a, **k: "this is not C;\n")
    lanes = build_closed_loop(
        spec, compiler=lambda st, pr: compile_cache.compile_loop(st, pr, batched=True)
    )
    assert lanes.compiled.batched
    assert sorted(p.suffix for p in tmp_path.iterdir()) == [".so"]  # no lanes library
    inputs = batch_inputs(good, [scen] * 3, robot=robot_cfg, seeds=[1, 2, 3])
    X0 = np.stack([good.x0([0.0, 0.0], [0.0, 0.0])] * 3)
    cols = ["theta1", "theta2"]
    a = good.run_batch(X0, inputs, cols, divergence_rules(robot_cfg))
    b = lanes.run_batch(X0, inputs, cols, divergence_rules(robot_cfg))
    for x, y in zip(a, b, strict=True):
        assert np.array_equal(x, y, equal_nan=True)


@pytest.mark.skipif(lane_plan()[1] != "avx2", reason="AVX2's round instruction: this CPU lacks it")
def test_floor_and_squares_are_vector_operations_with_the_scalar_bits():
    """With AVX2, ``floor`` is the round-toward-−∞ instruction and ``casadi_sq`` a product,
    four lanes an instruction (the plant's arithmetic sine needs three floors a value): the
    same bits as the scalar step on halves, ±0, huge, tiny and non-finite values."""
    s = ca.SX.sym("s", 1)
    u = ca.SX.sym("u", 1)
    x = u[0] + 0.0 * s[0]
    y = ca.floor(x)
    step = ca.Function(
        "floor_step",
        [s, u],
        [0.5 * s, ca.vertcat(y, x * x, ca.floor(-x) * y)],
        ["s", "u"],
        ["s_next", "log"],
    )
    src = lanes_source(step, "tiago_ftc_lanes", 8, "avx2")
    assert "=floor(" not in src and "casadi_sq" not in src
    assert "__builtin_ia32_roundpd256" in src
    prem = ca.Function(PREMISES_NAME, [s], [s], ["s"], ["z"])
    lane_lib = _library(step, prem, 8, "avx2")
    scalar_lib = _library(step, prem, 1, None)
    special = [
        -0.0,
        0.0,
        0.5,
        -0.5,
        1.5,
        -1.5,
        2.0**52 + 1,
        -(2.0**52) - 1,
        2.0**53,
        1e300,
        -1e300,
        1e-300,
        -1e-300,
        5e-324,
        -5e-324,
        0.49999999999999994,
        -2.5,
        7.0,
    ]
    nonfinite = [np.inf, -np.inf, np.nan]
    vals = np.array(special + nonfinite + special[:3])  # 24 runs: three whole groups
    R, N = vals.size, 3
    inputs = BatchInputs.from_array(np.arange(N) * 0.01, np.repeat(vals[:, None, None], N, 1))
    X0 = np.ones((R, 1))
    got = lane_lib.run_batch(X0, inputs, np.arange(4), NO_RULES)  # the log and the premise
    ref = scalar_lib.run_batch(X0, inputs, np.arange(4), NO_RULES)
    for x, y in zip(got, ref, strict=True):
        x, y = np.asarray(x, float), np.asarray(y, float)
        assert np.array_equal(x, y, equal_nan=True)
        finite = np.isfinite(y)
        assert np.array_equal(x[finite].view(np.uint64), y[finite].view(np.uint64))  # ±0 too
    floors = got[0][: len(special), 0, 0]
    assert np.array_equal(floors, np.floor(np.array(special)))

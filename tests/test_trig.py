"""The simulated plant's sine and cosine as arithmetic (tiago_ftc.model.trig).

References: the C library (``math.sin``/``math.cos``, within 1 ulp, correctly rounded in
practice), the exact values at multiples of π/2, CasADi's own derivative of ``sin``/``cos``,
and the generated C (the same bits as CasADi's VM). The plant built on it is checked
against the model (libm trigonometry) on the thesis head and on the URDF head.
"""

from __future__ import annotations

import math

import casadi as ca
import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from tests.test_sim import assert_plant_is_model
from tiago_ftc.model.trig import sincos


@pytest.fixture(scope="module")
def pair():
    x = ca.SX.sym("x")
    s, c = sincos(x)
    return ca.Function("sincos", [x], [s, c])


def _ulps(got: np.ndarray, ref: np.ndarray) -> np.ndarray:
    return np.abs(got - ref) / np.spacing(np.abs(ref))


@pytest.mark.parametrize(("bound", "max_ulp"), [(1.0, 1), (10.0, 1), (1e3, 1), (1e5, 2)])
def test_within_an_ulp_or_two_of_the_c_library(pair, bound, max_ulp):
    xs = np.random.default_rng(int(bound)).uniform(-bound, bound, 20_000)
    s, c = (np.asarray(v).ravel() for v in pair.map(xs.size)(xs))
    rs = np.array([math.sin(v) for v in xs])
    rc = np.array([math.cos(v) for v in xs])
    assert _ulps(s, rs).max() <= max_ulp
    assert _ulps(c, rc).max() <= max_ulp
    # most values are the C library's own
    assert (s == rs).mean() > 0.75 and (c == rc).mean() > 0.75


@settings(max_examples=300, deadline=None)
@given(st.floats(min_value=-50.0, max_value=50.0, allow_nan=False))
def test_any_angle_of_a_run(pair, x):
    s, c = (float(v) for v in pair(x))
    assert abs(s - math.sin(x)) <= math.ulp(max(abs(math.sin(x)), 1e-300))
    assert abs(c - math.cos(x)) <= math.ulp(max(abs(math.cos(x)), 1e-300))
    assert s * s + c * c == pytest.approx(1.0, abs=4e-16)


def test_quadrants_and_special_values(pair):
    for k in range(-8, 9):  # k·π/2: the sign of each quadrant, the reduction's tiny remainder
        x = k * math.pi / 2
        s, c = (float(v) for v in pair(x))
        assert s == pytest.approx(math.sin(x), abs=1e-15)
        assert c == pytest.approx(math.cos(x), abs=1e-15)
    for x in (0.0, 1e-300, 5e-324, -1e-20):  # sin x = x below an ulp of x³/6
        s, c = (float(v) for v in pair(x))
        assert s == x and c == 1.0
    for x in (math.inf, -math.inf, math.nan):
        s, c = (float(v) for v in pair(x))
        assert math.isnan(s) and math.isnan(c)


def test_derivatives_are_the_pairs_own(pair):
    """floor has derivative 0, so d/dx is the kernels' derivative of r with dr/dx = 1."""
    x = ca.SX.sym("x")
    s, c = sincos(x)
    d = ca.Function("d", [x], [ca.jacobian(s, x), ca.jacobian(c, x)])
    for v in np.random.default_rng(3).uniform(-20, 20, 200):
        ds, dc = (float(w) for w in d(v))
        assert ds == pytest.approx(math.cos(v), abs=1e-15)  # a few ulp
        assert dc == pytest.approx(-math.sin(v), abs=1e-15)


def test_generated_c_gives_the_vms_bits(pair, tmp_path):
    from tiago_ftc.pipeline.compile_cache import build_library

    cg = ca.CodeGenerator("sincos_test.c")
    cg.add(pair)
    lib = build_library("sincos_test", cg.dump())
    native = ca.external("sincos", str(lib))
    xs = np.concatenate(
        [np.random.default_rng(5).uniform(-1e4, 1e4, 5000), [0.0, -0.0, math.pi, -math.pi / 4]]
    )
    vm = [np.asarray(v).ravel() for v in pair.map(xs.size)(xs)]
    c = [np.asarray(v).ravel() for v in native.map(xs.size)(xs)]
    for a, b in zip(vm, c, strict=True):
        assert np.array_equal(a.view(np.uint64), b.view(np.uint64))


@pytest.mark.parametrize("robot", ["tiago_head", "tiago_head_urdf"])
def test_the_plant_on_arithmetic_trigonometry_is_the_model(robot):
    """derive_plant (arithmetic sin/cos, the fault Jacobian by the chain rule) against the
    model (CasADi's sin/cos, its Jacobian by CasADi): DH rows and URDF joint axes."""
    from tiago_ftc.config.loader import CONFIG_ROOT, load_config
    from tiago_ftc.config.models import RobotConfig
    from tiago_ftc.model.dynamics import HeadDynamics

    dyn = HeadDynamics.from_config(
        load_config(CONFIG_ROOT / "robot" / f"{robot}.yaml", RobotConfig)
    )
    assert_plant_is_model(dyn.chain, dyn, [0, 0, 0], q_range=2.0, f_atol=1e-14, tol=1e-12, runs=50)


def test_sse41_where_the_cpu_has_it_and_a_cache_key_of_its_own(monkeypatch, pair):
    """``-msse4.1`` (floor as one instruction) only on an x86-64 CPU with SSE4.1; a library
    built without it has another cache key, and both give the VM's bits."""
    import platform

    from tiago_ftc.pipeline import compile_cache as cc

    cg = ca.CodeGenerator("sincos_isa.c")
    cg.add(pair)
    code = cg.dump()
    has = platform.machine().lower() in ("x86_64", "amd64") and "sse4_1" in cc._cpu_flags()
    assert cc.isa_cflags() == (["-msse4.1"] if has else [])
    here = cc._target("sincos_isa", code)[2]
    monkeypatch.setattr(cc, "_cpu_flags", lambda: frozenset())
    assert cc.isa_cflags() == []
    baseline = cc._target("sincos_isa", code)[2]
    assert (here != baseline) == has
    xs = np.random.default_rng(2).uniform(-100, 100, 3000)
    vm = [np.asarray(v).ravel() for v in pair.map(xs.size)(xs)]
    lib = ca.external("sincos", str(cc.build_library("sincos_isa", code)))
    for a, b in zip(vm, (np.asarray(v).ravel() for v in lib.map(xs.size)(xs)), strict=True):
        assert np.array_equal(a.view(np.uint64), b.view(np.uint64))

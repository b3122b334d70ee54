"""The safety supervisor's rules on their own (``actuator.safety.Supervisor``), sample by
sample, against a brute-force reading of docs/hardware.md's rules."""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from tiago_ftc.actuator.safety import Supervisor
from tiago_ftc.config.bus import BusConfig
from tiago_ftc.config.loader import default_config_path, load_config


@pytest.fixture(scope="module")
def bus() -> BusConfig:
    return load_config(default_config_path("bus", "mx64_pantilt"), BusConfig)


@settings(max_examples=40, deadline=None)
@given(st.lists(st.tuples(st.integers(1, 3), st.integers(0, 3)), min_size=1, max_size=150))
def test_the_corrupt_reply_rate_is_that_of_the_last_window(bus, samples):
    """The stop comes at the first sample whose window (the last ``corrupt_window`` samples,
    at least 10 of them) has more corrupt replies per read than ``corrupt_rate``."""
    s = bus.safety
    sup = Supervisor(bus)
    want = None
    for k, (reads, corrupt) in enumerate(samples):
        corrupt = min(corrupt, reads)
        win = [(r, min(c, r)) for r, c in samples[max(0, k + 1 - s.corrupt_window) : k + 1]]
        n_reads, n_bad = sum(r for r, _ in win), sum(c for _, c in win)
        if (
            want is None
            and len(win) >= min(10, s.corrupt_window)
            and n_bad / n_reads > s.corrupt_rate
        ):
            want = k
        got = sup.check(k, ok=True, reads=reads, corrupt=corrupt, q=np.zeros(2), qd=np.zeros(2))
        if got is not None:
            assert got.rule == "corrupt-replies" and k == want
            assert got.value == pytest.approx(n_bad / n_reads)
            return
    assert want is None


def test_each_limit_names_its_joint_and_value(bus):
    """Position beyond a soft limit (deg), velocity, current: each stops with its joint, its
    value and its limit; inside every limit nothing stops."""
    s, (pan, tilt) = bus.safety, bus.joints
    inside = {"q": np.zeros(2), "qd": np.zeros(2), "current_mA": np.zeros(2)}
    assert Supervisor(bus).check(0, ok=True, reads=1, corrupt=0, **inside) is None
    q = np.array([0.0, np.deg2rad(tilt.soft_limits_deg[1] + 1.0)])
    stop = Supervisor(bus).check(3, ok=True, reads=1, corrupt=0, **(inside | {"q": q}))
    assert (stop.rule, stop.joint, stop.sample) == ("position", tilt.name, 3)
    assert stop.value == pytest.approx(tilt.soft_limits_deg[1] + 1.0)
    assert stop.limit == pytest.approx(tilt.soft_limits_deg[1])
    qd = np.array([-(s.velocity_limit + 0.5), 0.0])
    stop = Supervisor(bus).check(0, ok=True, reads=1, corrupt=0, **(inside | {"qd": qd}))
    assert (stop.rule, stop.joint, stop.value) == ("velocity", pan.name, -(s.velocity_limit + 0.5))
    i = np.array([0.0, 1.01 * s.current_margin * tilt.current_limit_mA])
    stop = Supervisor(bus).check(0, ok=True, reads=1, corrupt=0, **(inside | {"current_mA": i}))
    assert (stop.rule, stop.joint) == ("current", tilt.name)
    assert stop.limit == pytest.approx(s.current_margin * tilt.current_limit_mA)


@pytest.fixture
def port(bus):
    """The host's port on a pty with nobody answering, on a clock the test sets (ms)."""
    import os
    import pty

    from tiago_ftc.pipeline.hardware import _port

    master, slave = pty.openpty()
    p = _port(os.ttyname(slave), bus)
    clock = [1000.0]
    p.getCurrentTime = lambda: clock[0]
    yield p, clock
    p.closePort()
    os.close(master)
    os.close(slave)


def test_a_stall_of_the_host_is_not_silence_of_the_bus(bus, port):
    """The reply timeout counts only time the host was polling: a gap between polls longer than
    STALL_MS (the process did not run) is credited, up to STALL_CAP_MS per packet; a bus that
    stays silent still times out after the reply timeout of polling awake."""
    from tiago_ftc.pipeline.hardware import STALL_CAP_MS, STALL_MS

    p, clock = port
    p.setPacketTimeout(0)
    timeout = p.packet_timeout
    assert timeout == pytest.approx(bus.reply_timeout_ms)

    def poll_until_timeout(step: float) -> float:
        start = clock[0]
        while not p.isPacketTimeout():
            clock[0] += step
        return clock[0] - start

    # awake polling every 0.2 ms: the plain timeout
    assert poll_until_timeout(0.2) == pytest.approx(timeout, abs=0.21)
    # one 40 ms stall in the middle of the wait: the timeout moves by the stall
    p.setPacketTimeout(0)
    clock[0] += 1.0
    assert not p.isPacketTimeout()
    clock[0] += 40.0
    assert not p.isPacketTimeout()
    assert poll_until_timeout(0.2) + 41.0 == pytest.approx(timeout + 40.0, abs=0.21)
    # a host that keeps stalling: at most STALL_CAP_MS is credited, then it times out
    p.setPacketTimeout(0)
    waited = poll_until_timeout(STALL_MS * 1.5)
    assert waited <= timeout + STALL_CAP_MS + STALL_MS * 1.5
    assert waited >= timeout + STALL_CAP_MS - STALL_MS * 1.5

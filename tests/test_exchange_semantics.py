"""Pin the evaluation order and every one-step delay of the master, with mock slaves."""

from __future__ import annotations

import mock_slaves
import pytest
from mock_slaves import Clock, Gain, Integrator, UnitDelay

from orchestrator.engine.graph import AlgebraicLoopError, Connection
from orchestrator.engine.master import Master
from orchestrator.engine.slave import Variable


def conn(text: str, **kw) -> Connection:
    src, dst = (s.strip() for s in text.split("->"))
    a, av = src.split(".")
    b, bv = dst.split(".")
    return Connection(a, av, b, bv, **kw)


def simulate(slaves, connections, steps, params=None, **kw):
    """Run and return one dict of every slot's value per tick."""
    everything = [
        f"{n}.{v}" for n, s in slaves.items() for v, var in s.variables().items() if var.causality != "parameter"
    ]
    master = Master(slaves, connections, h=1.0, record=everything, **kw)
    rows = []
    master.after_tick.append(lambda k, t, values: rows.append({n: values[i] for n, i in master.index.items()}))
    master.initialize(params or {})
    master.run(steps)
    return master, rows


def test_chain_of_feedthrough_slaves_has_no_delay_and_is_ordered_by_dependency():
    # Declared in reverse; the order must follow the data.
    slaves = {"g2": Gain("g2"), "g1": Gain("g1"), "clk": Clock("clk")}
    master, rows = simulate(
        slaves, [conn("g1.y -> g2.u"), conn("clk.y -> g1.u")], 4, {"g1": {"k": 2.0}, "g2": {"k": 3.0}}
    )
    assert master.order == ["g1", "g2", "clk"]  # clk has no feedthrough: read first whatever its place
    assert [r["g2.y"] for r in rows] == [0.0, 6.0, 12.0, 18.0, 24.0]


def test_non_feedthrough_output_is_read_before_its_inputs_are_set():
    # A unit delay shows its input from the previous tick; a feedthrough gain behind it adds nothing.
    slaves = {"d": UnitDelay("d"), "clk": Clock("clk"), "g": Gain("g")}
    _, rows = simulate(slaves, [conn("clk.y -> d.u"), conn("d.y -> g.u")], 4, {"d": {"x0": -1.0}})
    assert [r["d.y"] for r in rows] == [-1.0, 0.0, 1.0, 2.0, 3.0]
    assert [r["g.y"] for r in rows] == [r["d.y"] for r in rows]


def test_feedback_loop_delay_lies_in_the_dynamic_slave_only():
    # Loop d -> g -> d: y_{k+1} = k * y_k. The only delay is the unit delay's own state.
    slaves = {"g": Gain("g"), "d": UnitDelay("d")}
    master, rows = simulate(slaves, [conn("d.y -> g.u"), conn("g.y -> d.u")], 5, {"g": {"k": 0.5}, "d": {"x0": 8.0}})
    assert master.order == ["g", "d"]
    assert [r["d.y"] for r in rows] == [8.0, 4.0, 2.0, 1.0, 0.5, 0.25]


def test_call_order_within_a_tick():
    mock_slaves.CALLS.clear()
    slaves = {"g": Gain("g"), "d": UnitDelay("d")}
    simulate(slaves, [conn("d.y -> g.u"), conn("g.y -> d.u")], 1)
    # tick 0: read d (no feedthrough) first, then g in dependency order, then step all in that
    # order; tick 1 (the final point): evaluate only.
    assert mock_slaves.CALLS == [
        ("d", "output", 0.0),
        ("g", "output", 0.0),
        ("g", "update", 0.0),
        ("d", "update", 0.0),
        ("d", "output", 1.0),
        ("g", "output", 1.0),
    ]


def test_decimated_slave_samples_inputs_and_holds_outputs():
    slaves = {"clk": Clock("clk"), "slow": UnitDelay("slow"), "int": Integrator("int")}
    _, rows = simulate(
        slaves,
        [conn("clk.y -> slow.u"), conn("clk.y -> int.u")],
        7,
        multiples={"slow": 3, "int": 3},
    )
    # slow is active at ticks 0, 3, 6: it samples clk there and shows each sample from its next activation on.
    assert [r["slow.y"] for r in rows] == [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 3.0, 3.0]
    assert [r["slow.u"] for r in rows] == [0.0, 0.0, 0.0, 3.0, 3.0, 3.0, 6.0, 6.0]
    # it is given the step 3 h: x(6) = 3 * 0 + 3 * 3.
    assert rows[6]["int.x"] == 9.0
    assert rows[6]["int.last_h"] == 3.0


def test_jacobi_delays_every_feedthrough_connection_by_one_step():
    slaves = {"clk": Clock("clk"), "g1": Gain("g1"), "g2": Gain("g2")}
    _master, rows = simulate(
        slaves, [conn("clk.y -> g1.u"), conn("g1.y -> g2.u")], 4, {"g1": {"k": 2.0}}, algorithm="jacobi"
    )
    # g1 reads clk (no feedthrough, so no delay) but shows the input set one tick earlier; g2 lags one more.
    assert [r["g1.y"] for r in rows] == [0.0, 0.0, 2.0, 4.0, 6.0]
    assert [r["g2.y"] for r in rows] == [0.0, 0.0, 0.0, 2.0, 4.0]


def test_algebraic_loop_is_refused_with_the_cycle_named():
    slaves = {"a": Gain("a"), "b": Gain("b"), "clk": Clock("clk")}
    with pytest.raises(AlgebraicLoopError, match=r"algebraic loop: a\.y -> b\.u, b\.y -> a\.u; .*delayed"):
        Master(slaves, [conn("clk.y -> a.u"), conn("a.y -> b.u"), conn("b.y -> a.u")], h=1.0)


def test_delayed_connection_breaks_the_loop_with_its_initial_value():
    slaves = {"a": Gain("a"), "b": Gain("b")}
    _, rows = simulate(
        slaves,
        [conn("a.y -> b.u"), conn("b.y -> a.u", delayed=True, initial=1.0)],
        4,
        {"a": {"k": 2.0}, "b": {"k": 1.0}},
    )
    # a.u(k) = b.y(k - 1): 1, 2, 4, 8, 16
    assert [r["a.u"] for r in rows] == [1.0, 2.0, 4.0, 8.0, 16.0]


def test_gain_and_offset_on_a_connection():
    slaves = {"clk": Clock("clk"), "g": Gain("g")}
    _, rows = simulate(slaves, [conn("clk.y -> g.u", gain=10.0, offset=0.5)], 2)
    assert [r["g.u"] for r in rows] == [0.5, 10.5, 20.5]


def test_time_is_computed_from_the_tick_not_accumulated():
    master = Master({"clk": Clock("clk")}, [], h=0.1, t0=0.3)
    assert master.time(10**7) == 0.3 + 10**7 * 0.1
    times = []
    master.after_tick.append(lambda k, t, v: times.append(t))
    master.initialize({})
    master.run(1000)
    assert times[-1] == 0.3 + 1000 * 0.1


def test_a_recorded_input_without_a_connection_shows_its_start_value():
    master = Master({"clk": Clock("clk"), "g": Gain("g")}, [], h=1.0, record=["g.u", "g.y"])
    master.initialize({})
    master.run(2)
    assert master.values[master.index["g.u"]] == 0.0  # Gain.u declares no start value

    class StartedDelay(UnitDelay):
        INPUTS = (Variable("u", "input", start=2.5),)

    m = Master({"d": StartedDelay("d")}, [], h=1.0, record=["d.u"])
    assert m.values[m.index["d.u"]] == 2.5


def test_close_releases_every_slave_even_if_one_fails():
    """The runner closes a run's own slaves (FMU instances freed before interpreter exit: a
    pythonfmu3 FMU left to the exit aborted the process about one run in six)."""
    closed = []

    class Closing(Gain):
        def close(self):
            closed.append(self.name)
            if self.name == "a":
                raise RuntimeError("a cannot close")

    slaves = {"a": Closing("a"), "b": Closing("b")}
    master, _ = simulate(slaves, [conn("a.y -> b.u")], 2)
    master.terminate()
    master.close()
    assert closed == ["a", "b"]

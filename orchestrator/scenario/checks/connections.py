"""Connections between slaves, references to their signals, and the evaluation order they imply."""

from __future__ import annotations

from typing import Any

from orchestrator.engine.graph import Connection, evaluation_order
from orchestrator.errors import AlgebraicLoopError
from orchestrator.scenario.checks.core import Checker, did_you_mean, found, parse_endpoint
from orchestrator.scenario.model import SlaveConfig
from orchestrator.scenario.schema import INVALID
from orchestrator.scenario.spec import CONNECTION_OPTIONS


def _endpoint(
    ck: Checker, text: str, path: tuple, slaves: dict[str, SlaveConfig], causality: str
) -> tuple[str, str] | None:
    slave, var = parse_endpoint(text)
    if slave not in slaves:
        ck.add(path, f"no slave or signal named {slave!r}{did_you_mean(slave, list(slaves))}")
        return None
    cfg = slaves[slave]
    if var is None:
        if cfg.type != "signal":
            ck.add(path, f"expected 'slave.variable', found {text!r}")
            return None
        var = "y"
    v = cfg.variables.get(var)
    if v is None or v.causality != causality:
        names = [n for n, x in cfg.variables.items() if x.causality == causality]
        ck.add(path, f"{slave} has no {causality} {var!r}{did_you_mean(var, names)} ({causality}s: {', '.join(names)})")
        return None
    return slave, var


def check_connections(ck: Checker, items: list[Any], slaves: dict[str, SlaveConfig]) -> list[Connection]:
    """The valid connections, each input connected at most once, types and units agreeing."""
    out: list[Connection] = []
    seen: dict[tuple[str, str], int] = {}
    for i, item in enumerate(items):
        path = ("connections", i)
        if item is INVALID:
            continue
        if isinstance(item, str):
            if item.count("->") != 1:
                ck.add(path, f"expected 'slave.output -> slave.input', found {item!r}")
                continue
            src_text, dst_text = item.split("->")
            opts: dict[str, Any] = {}  # Connection's own defaults
        else:
            src_text, dst_text = item["from"], item["to"]
            opts = {k: item[k] for k in CONNECTION_OPTIONS}
        src = _endpoint(ck, src_text, path, slaves, "output")
        dst = _endpoint(ck, dst_text, path, slaves, "input")
        if not (src and dst):
            continue
        sv, dv = slaves[src[0]].variables[src[1]], slaves[dst[0]].variables[dst[1]]
        if sv.type != dv.type:
            ck.add(path, f"type mismatch: {src[0]}.{src[1]} is {sv.type} but {dst[0]}.{dst[1]} is {dv.type}")
            continue
        if sv.unit and dv.unit and sv.unit != dv.unit:
            ck.add(path, f"unit mismatch: {src[0]}.{src[1]} is in {sv.unit} but {dst[0]}.{dst[1]} expects {dv.unit}")
            continue
        if dst in seen:
            ck.add(path, f"{dst[0]}.{dst[1]} is already connected by connections[{seen[dst]}]")
            continue
        seen[dst] = i
        out.append(Connection(src[0], src[1], dst[0], dst[1], **opts))
    return out


def check_order(ck: Checker, algorithm: str | None, slaves: dict[str, SlaveConfig], connections: list) -> None:
    """Gauss-Seidel needs an order: an algebraic loop is a problem naming the cycle."""
    if algorithm == "jacobi":
        return
    try:
        evaluation_order(list(slaves), {n: s.variables for n, s in slaves.items()}, connections)
    except AlgebraicLoopError as exc:
        ck.add(("connections",), str(exc))


def signal_ref(ck: Checker, text: Any, path: tuple, slaves: dict[str, SlaveConfig]) -> str | None:
    """``slave.variable`` of an input or output (a bare signal name means its ``y``), or None."""
    if not isinstance(text, str):
        ck.add(path, f"expected 'slave.variable', found {found(text)}")
        return None
    slave, var = parse_endpoint(text)
    if slave not in slaves:
        ck.add(path, f"no slave or signal named {slave!r}{did_you_mean(slave, list(slaves))}")
        return None
    var = var or ("y" if slaves[slave].type == "signal" else None)
    variables = slaves[slave].variables
    if var is None or var not in variables or variables[var].causality == "parameter":
        names = [n for n, v in variables.items() if v.causality != "parameter"]
        ck.add(path, f"{slave} has no input or output {var!r}{did_you_mean(str(var), names)}")
        return None
    return f"{slave}.{var}"

"""Connections between slaves, references to their signals, and the evaluation order they imply."""

from __future__ import annotations

from dataclasses import replace
from typing import Any

from orchestrator.engine.graph import Connection, plan_order
from orchestrator.engine.types import TypeRuleError
from orchestrator.errors import AlgebraicLoopError, shown
from orchestrator.scenario.checks.core import Checker, did_you_mean, found, parse_endpoint
from orchestrator.scenario.model import SlaveConfig
from orchestrator.scenario.schema import INVALID
from orchestrator.scenario.spec import CONNECTION_OPTIONS


def _endpoint(
    ck: Checker, text: str, path: tuple, slaves: dict[str, SlaveConfig], causality: str
) -> tuple[str, str] | None:
    slave, var = parse_endpoint(text)
    if slave not in slaves:
        if not ck.declared(slave):  # a declared one failed its own check, which is reported already
            ck.add(path, f"no slave or signal named {shown(slave)}{did_you_mean(slave, list(slaves))}")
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


def _describe(slave: str, var: str, v: Any) -> str:
    shape = f" {list(v.shape)}" if v.shape else ""
    return f"{slave}.{var} ({v.type}{shape})"


def elements(cfg: SlaveConfig, var: str) -> list[str]:
    """The scalar names behind ``var``: itself, or an array's elements in row-major order."""
    v = cfg.variables[var]
    if not v.shape:
        return [var]
    return [n for n, x in cfg.variables.items() if x.element_of is not None and x.element_of[0] == var]


def check_connections(ck: Checker, items: list[Any], slaves: dict[str, SlaveConfig]) -> list[Connection]:
    """The valid connections (a whole array becomes one per element), each input connected at most
    once, types joined as orchestrator.engine.types allows, units agreeing."""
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
            opts = {k: item[k] for k in CONNECTION_OPTIONS if item.get(k) is not None}
        src = _endpoint(ck, src_text, path, slaves, "output")
        dst = _endpoint(ck, dst_text, path, slaves, "input")
        if not (src and dst):
            continue
        sv, dv = slaves[src[0]].variables[src[1]], slaves[dst[0]].variables[dst[1]]
        if sv.shape != dv.shape:
            ck.add(path, f"shape mismatch: {_describe(*src, sv)} but {_describe(*dst, dv)}")
            continue
        probe = Connection(src[0], src[1], dst[0], dst[1], **opts)
        try:
            probe.converter(sv.type, dv.type)
        except TypeRuleError as exc:
            ck.add(path, f"type mismatch: {_describe(*src, sv)} into {_describe(*dst, dv)}: {exc}")
            continue
        if sv.unit and dv.unit and sv.unit != dv.unit:
            ck.add(path, f"unit mismatch: {src[0]}.{src[1]} is in {sv.unit} but {dst[0]}.{dst[1]} expects {dv.unit}")
            continue
        pairs = list(zip(elements(slaves[src[0]], src[1]), elements(slaves[dst[0]], dst[1])))
        taken = [seen[(dst[0], d)] for _, d in pairs if (dst[0], d) in seen]
        if taken:
            ck.add(path, f"{dst[0]}.{dst[1]} is already connected by connections[{taken[0]}]")
            continue
        for s, d in pairs:
            seen[(dst[0], d)] = i
            out.append(replace(probe, src_var=s, dst_var=d))
    return out


def check_order(ck: Checker, algorithm: str | None, slaves: dict[str, SlaveConfig], connections: list) -> None:
    """Gauss-Seidel needs an order: an algebraic loop is a problem naming the cycle."""
    if algorithm == "jacobi":
        return
    try:
        plan_order(list(slaves), {n: s.variables for n, s in slaves.items()}, connections)
    except AlgebraicLoopError as exc:
        ck.add(("connections",), str(exc))


def signal_ref(ck: Checker, text: Any, path: tuple, slaves: dict[str, SlaveConfig]) -> str | None:
    """``slave.variable`` of an input or output (a bare signal name means its ``y``), or None."""
    if not isinstance(text, str):
        ck.add(path, f"expected 'slave.variable', found {found(text)}")
        return None
    slave, var = parse_endpoint(text)
    if slave not in slaves:
        if not ck.declared(slave):  # a declared one failed its own check, which is reported already
            ck.add(path, f"no slave or signal named {shown(slave)}{did_you_mean(slave, list(slaves))}")
        return None
    var = var or ("y" if slaves[slave].type == "signal" else None)
    variables = slaves[slave].variables
    if var is None or var not in variables or variables[var].causality == "parameter":
        names = [n for n, v in variables.items() if v.causality != "parameter"]
        ck.add(path, f"{slave} has no input or output {var!r}{did_you_mean(str(var), names)}")
        return None
    return f"{slave}.{var}"

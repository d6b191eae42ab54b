"""What a run produces: the recorded signals, the metrics groups and the plots."""

from __future__ import annotations

from typing import Any

from orchestrator.scenario.checks.connections import elements, signal_ref
from orchestrator.scenario.checks.core import Checker, found
from orchestrator.scenario.model import SlaveConfig
from orchestrator.scenario.schema import INVALID


def check_record(ck: Checker, record: dict[str, Any], slaves: dict[str, SlaveConfig]) -> list[str]:
    """The recorded ``slave.variable`` names (``all``: every output)."""
    wanted = record.get("signals", "all")
    if wanted in ("all", None):
        # Every output of every type, arrays element by element; inputs are copies of the outputs
        # connected to them (list one to record it).
        return [
            f"{n}.{v}"
            for n, s in slaves.items()
            for v, var in s.variables.items()
            if var.causality == "output" and not var.shape
        ]
    out = []
    for i, text in enumerate(wanted):
        ref = signal_ref(ck, text, ("record", "signals", i), slaves)
        if ref is None:
            continue
        slave, var = ref.split(".", 1)
        for element in elements(slaves[slave], var):  # an array: each of its elements
            if f"{slave}.{element}" not in out:
                out.append(f"{slave}.{element}")
    return out


def _judged(ck: Checker, spec: dict[str, Any], path: tuple, slaves: dict[str, SlaveConfig], record: list[str]) -> dict:
    """``spec`` with its signal and target resolved; both are added to ``record``."""
    ref = signal_ref(ck, spec["signal"], (*path, "signal"), slaves)
    target = spec.get("target")
    if isinstance(target, str):
        target = signal_ref(ck, target, (*path, "target"), slaves)
        if target and target not in record:
            record.append(target)
    elif target is not None and (isinstance(target, bool) or not isinstance(target, int | float)):
        ck.add((*path, "target"), f"expected a number or 'slave.variable', found {found(target)}")
    if ref and ref not in record:
        record.append(ref)
    return {**spec, "signal": ref, "target": target}


def check_metrics(
    ck: Checker, metrics: dict[str, Any], slaves: dict[str, SlaveConfig], record: list[str], sampling: Any = None
) -> dict:
    """The metrics groups with their signals resolved; every signal they need is added to ``record``.
    ``sampling`` is the recording's period (s), which bounds a chattering high-pass cut-off."""
    out = dict(metrics)
    step = {}
    for name, spec in (metrics.get("step") or {}).items():
        if spec is not INVALID:
            step[name] = _judged(ck, spec, ("metrics", "step", name), slaves, record)
    out["step"] = step
    settled_by = metrics.get("settled_by")
    if settled_by is not None and settled_by not in step:
        ck.add(
            ("metrics", "settled_by"),
            f"expected the name of a step metric ({', '.join(step) or 'metrics.step is empty'}), "
            f"found {found(settled_by)}",
        )
    elif settled_by is None and step:
        out["settled_by"] = next(iter(step))
    if metrics.get("control"):
        out["control"] = _judged(ck, metrics["control"], ("metrics", "control"), slaves, record)
    chattering = {}
    for name, spec in (metrics.get("chattering") or {}).items():
        if spec is None:
            continue
        chattering[name] = _judged(ck, spec, ("metrics", "chattering", name), slaves, record)
        nyquist = 0.5 / sampling if isinstance(sampling, int | float) and sampling > 0 else None
        if nyquist is not None and not spec["highpass"] < nyquist:
            ck.add(
                ("metrics", "chattering", name, "highpass"),
                f"expected a cut-off below the recording's Nyquist frequency {nyquist:g} Hz "
                f"(1 / (2 x time.step x record.decimation)), found {spec['highpass']:g}",
            )
    if chattering:
        out["chattering"] = chattering
    obs = metrics.get("observer")
    if obs:
        if len(obs["estimate"]) != len(obs["truth"]):
            ck.add(("metrics", "observer"), "estimate and truth must list the same number of signals")
        for key in ("estimate", "truth"):
            for i, text in enumerate(obs[key]):
                ref = signal_ref(ck, text, ("metrics", "observer", key, i), slaves)
                if ref and ref not in record:
                    record.append(ref)
    return out


def check_plots(ck: Checker, plots: list[Any], slaves: dict[str, SlaveConfig], record: list[str]) -> list[dict]:
    """The valid plot specs; every signal they draw is added to ``record``."""
    for i, spec in enumerate(plots):
        if spec is INVALID:
            continue
        for j, item in enumerate(spec["signals"]):
            panel = [item] if isinstance(item, str) else item
            for m, text in enumerate(panel):
                where = ("plots", i, "signals", j) if isinstance(item, str) else ("plots", i, "signals", j, m)
                ref = signal_ref(ck, text, where, slaves)
                if ref and ref not in record:
                    record.append(ref)
    return [p for p in plots if p is not INVALID]

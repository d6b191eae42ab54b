"""Scenario checks of a ``type: dcp`` slave: its description, its link and its emulator's options."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace
from typing import Any

from orchestrator.scenario.checks.core import Checker
from orchestrator.scenario.model import SlaveConfig
from orchestrator.slaves.dcp import description as dd


def check_dcp_slave(
    ck: Checker,
    name: str,
    spec: dict[str, Any],
    model: Any,
    fmu_slave: Callable[..., SlaveConfig | None],
    check_link: Callable[..., bool],
) -> SlaveConfig | None:
    """The configuration of a DCP slave; problems recorded at ``slaves.NAME.dcp``.

    The interface comes from ``fmu`` when one is given (an emulator serves that FMU, or a rig offers
    its interface), otherwise from the description (``dcp.description``, a .dcpx or a zip holding one).
    ``fmu_slave`` checks an FMU slave, ``check_link`` an address, a bind address and emulator options.
    """
    path = ("slaves", name)
    if not isinstance(spec.get("dcp"), dict):
        spec["dcp"] = {}
    section = spec["dcp"]  # resolved in place: it becomes the slave's options["dcp"]
    if section.get("address") or section.get("emulator") is not None:
        check_link(ck, path, section, key="dcp")
    if section.get("emulator") is not None and not spec.get("fmu"):
        ck.add((*path, "dcp", "emulator"), "the emulator serves an FMU: give the slave's fmu (a file or builtin:NAME)")
        return None
    desc = None
    if section.get("description"):
        file = (ck.base / section["description"]).resolve()
        try:
            desc = dd.read(file)
        except dd.DescriptionError as exc:
            ck.add((*path, "dcp", "description"), str(exc))
            return None
        section["description"] = str(file)
    elif section.get("emulator") is None:
        ck.add((*path, "dcp"), "a slave of type dcp needs dcp.description (the slave's .dcpx) or fmu with dcp.emulator")
        return None
    if desc is not None and section.get("mode", "SRT") not in desc.op_modes:
        ck.add(
            (*path, "dcp", "mode"),
            f"{desc.file} offers op modes {', '.join(desc.op_modes) or 'none'}, not {section.get('mode', 'SRT')}",
        )
    if spec.get("fmu"):
        cfg = fmu_slave(ck, name, spec, model)
        if cfg is None:
            return None
        if desc is not None:
            missing = [
                n for n, v in cfg.variables.items() if v.causality in ("input", "output") and n not in desc.variables
            ]
            if missing:
                ck.add((*path, "dcp", "description"), f"{desc.file} lacks the FMU's variables {', '.join(missing)}")
    else:
        assert desc is not None
        cfg = SlaveConfig(
            name=name, type="dcp", variables=desc.interface(), values={}, step_multiple=spec["step_multiple"]
        )
        for section_name in ("parameters", "initial"):
            for var in spec.get(section_name) or {}:
                ck.add(
                    (*path, section_name, var),
                    "values are not sent to a DCP slave by this master; set them on the slave",
                )
    # DCP sends outputs only after a step (STC_send_outputs, or the slave's own clock): none of them
    # reflects an input set at the same communication point, whatever the FMU behind it declares.
    cfg.variables = {n: replace(v, feedthrough=False) for n, v in cfg.variables.items()}
    return cfg


def check_dcp_step(ck: Checker, slaves: dict[str, SlaveConfig], h: Any) -> None:
    """Give each DCP slave its communication step and check that the slave's time resolution fits it."""
    if not isinstance(h, int | float):
        return
    for name, cfg in slaves.items():
        dcp = cfg.options.get("dcp")
        if cfg.type != "dcp" or not isinstance(dcp, dict):
            continue
        step = h * cfg.step_multiple
        dcp["step"] = step
        if not dcp.get("description"):
            continue  # an emulator's slave takes any step
        try:
            desc = dd.read(dcp["description"])
        except dd.DescriptionError:
            continue  # reported where the slave was checked
        if desc.steps_for(step) is None:
            offered = ", ".join(f"{n}/{d} s" for n, d in desc.resolutions) or "ranges only"
            ck.add(
                ("slaves", name, "dcp", "description"),
                f"no time resolution of {desc.file} ({offered}) fits the step of {step:g} s",
            )

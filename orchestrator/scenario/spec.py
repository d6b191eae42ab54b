"""The schema of a scenario file: every key, its type, its default and its bounds.

Used by :mod:`orchestrator.scenario.files`, which adds the checks that need more than one key (names
that exist, units that agree, loops, the slaves' own parameter rules).
"""

from __future__ import annotations

import math
import re
from typing import Any

from orchestrator import plugins
from orchestrator.scenario.schema import (
    INVALID,
    Bool,
    Ctx,
    Either,
    Enum,
    Field,
    ListOf,
    MapOf,
    Num,
    Obj,
    Spec,
    Str,
    found,
)
from orchestrator.scenario.yaml_lines import Origin

FAULT_KINDS = ("bias", "gain", "stuck", "noise", "dropout")
_NAME = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*$")


def name_problem(key: Any) -> str | None:
    if isinstance(key, str) and _NAME.match(key):
        return None
    return f"expected a name of letters, digits and '_' (not starting with a digit), found {found(key)}"


class ModelSection(Spec):
    """The ``model:`` section: its schema is the one the plugin that registered it gives."""

    expected = "a model section"

    def check(self, value: Any, path: str, origin: Origin, ctx: Ctx) -> Any:
        try:
            section = plugins.registry().model
        except plugins.PluginError as exc:
            ctx.add(origin, path, str(exc))
            return INVALID
        if section is None:
            ctx.add(origin, path, "no installed slfm plugin provides a model section; remove it")
            return INVALID
        return section.spec.check(value, path, origin, ctx)


CONNECTION_OBJ = Obj(
    {
        "from": Field(Str(), required=True, doc="source 'slave.output'"),
        "to": Field(Str(), required=True, doc="destination 'slave.input'"),
        "gain": Field(Num(), default=1.0),
        "offset": Field(Num(), default=0.0),
        "delayed": Field(Bool(), default=False),
        "initial": Field(Num(), default=0.0),
    }
)

SCHEMA = Obj(
    {
        "extends": Field(Str(), doc="a scenario file this one builds on (merged before this file's keys)"),
        "name": Field(Str()),
        "description": Field(Str(), default=""),
        "time": Field(
            Obj(
                {
                    "start": Field(Num(), default=0.0),
                    "stop": Field(Num(), required=True, doc="end time in s"),
                    "step": Field(Num(gt=0.0), required=True, doc="communication step in s"),
                }
            ),
            required=True,
        ),
        "algorithm": Field(Enum(("gauss-seidel", "jacobi")), default="gauss-seidel"),
        "realtime": Field(
            Obj(
                {
                    "enabled": Field(Bool(), doc="pace to the wall clock (default: on when a slave is hil)"),
                    "speed": Field(Num(gt=0.0), default=1.0),
                    "busy_wait_us": Field(Num(ge=0.0), default=200.0),
                    "overrun": Field(Enum(("skip", "strict")), default="skip"),
                    "max_overruns": Field(Num(integer=True, ge=0), default=10),
                    "fifo": Field(Bool(), default=True),
                    "cpu": Field(Num(integer=True, ge=0)),
                }
            )
        ),
        "model": Field(ModelSection(), doc="the plant model, as the plugin that provides it defines it"),
        "slaves": Field(
            MapOf(
                Obj(
                    {
                        "type": Field(Enum(("fmu", "python", "hil")), required=True),
                        "fmu": Field(Str()),
                        "class": Field(Str()),
                        "parameters": Field(MapOf(Spec()), default={}),
                        "initial": Field(MapOf(Num()), default={}),
                        "parameters_from": Field(Str(), doc="an SSP parameter set (.ssv) for an FMU slave"),
                        "step_multiple": Field(Num(integer=True, ge=1), default=1),
                        "logging": Field(Bool(), default=False),
                        "sandbox": Field(Bool(), default=False, doc="run the FMU in a child process"),
                        "sandbox_timeout": Field(Num(gt=0.0), default=30.0, doc="seconds before a sandbox is hung"),
                        "hil": Field(
                            Obj(
                                {
                                    "address": Field(Str(), doc="HOST:PORT of the rig"),
                                    "bind": Field(Str(), default="127.0.0.1:0"),
                                    "configure_timeout": Field(Num(gt=0.0), default=2.0),
                                    "watchdog": Field(
                                        Obj(
                                            {
                                                "misses": Field(Num(integer=True, ge=1), default=20),
                                                "timeout": Field(Num(gt=0.0), default=0.1),
                                            }
                                        )
                                    ),
                                    "emulator": Field(MapOf(Spec()), doc="options of slfm hil-emulator"),
                                }
                            )
                        ),
                    }
                ),
                key_check=name_problem,
            ),
            required=True,
        ),
        "signals": Field(MapOf(MapOf(Spec()), key_check=name_problem), default={}),
        "connections": Field(
            ListOf(
                Either(
                    lambda v: Str() if isinstance(v, str) else CONNECTION_OBJ if isinstance(v, dict) else None,
                    "'a.out -> b.in' or a mapping with from and to",
                )
            ),
            default=[],
        ),
        "events": Field(
            ListOf(
                Obj(
                    {
                        "time": Field(Num(), required=True),
                        "set": Field(MapOf(Num())),
                        "fault": Field(
                            Obj(
                                {
                                    "target": Field(Str(), required=True, doc="'slave.output'"),
                                    "kind": Field(Enum(FAULT_KINDS), required=True),
                                    "value": Field(Num(), default=0.0),
                                    "duration": Field(Num(gt=0.0), default=math.inf),
                                    "seed": Field(Num(integer=True, ge=0), default=0),
                                }
                            )
                        ),
                        "note": Field(Str(), default=""),
                    }
                )
            ),
            default=[],
        ),
        "record": Field(
            Obj(
                {
                    "signals": Field(
                        Either(
                            lambda v: Enum(("all",)) if isinstance(v, str) else ListOf(Str()),
                            "'all' or a list of 'slave.variable'",
                        ),
                        default="all",
                    ),
                    "decimation": Field(Num(integer=True, ge=1), default=1),
                    "flush_rows": Field(Num(integer=True, ge=1), doc="default 500, or 50 ms of rows when paced"),
                }
            )
        ),
        "metrics": Field(
            Obj(
                {
                    "tip": Field(Obj({"signal": Field(Str(), required=True), "target": Field(Spec())})),
                    "joint": Field(Obj({"signal": Field(Str(), required=True), "target": Field(Spec())})),
                    "control": Field(Obj({"signal": Field(Str(), required=True), "limit": Field(Num(ge=0.0))})),
                    "observer": Field(
                        Obj(
                            {
                                "estimate": Field(ListOf(Str(), min_len=1), required=True),
                                "truth": Field(ListOf(Str(), min_len=1), required=True),
                                "band": Field(Num(gt=0.0), default=0.02),
                            }
                        )
                    ),
                    "band": Field(Num(gt=0.0, lt=1.0), default=0.02),
                    "abs_band": Field(Num(gt=0.0), default=1e-2),
                    "steady_window": Field(Num(gt=0.0), default=1.0),
                }
            )
        ),
        "plots": Field(
            ListOf(
                Obj(
                    {
                        "name": Field(Str(), required=True),
                        "title": Field(Str(), default=""),
                        "signals": Field(
                            ListOf(
                                Either(
                                    lambda v: Str() if isinstance(v, str) else ListOf(Str(), min_len=1),
                                    "'slave.variable' or a list of them (drawn in one panel)",
                                ),
                                min_len=1,
                            ),
                            required=True,
                        ),
                        "ylabel": Field(Str(), default=""),
                        "compare": Field(Bool(), default=True),
                    }
                )
            ),
            default=[],
        ),
        "variants": Field(MapOf(MapOf(Spec()), key_check=name_problem), default={}),
        "output": Field(Str()),
        "sweep": Field(
            Obj(
                {
                    "mode": Field(Enum(("grid", "random")), default="grid"),
                    "samples": Field(Num(integer=True, ge=1), default=100, doc="random mode: number of samples"),
                    "seed": Field(Num(integer=True, ge=0), default=0),
                    "variants": Field(ListOf(Str(), min_len=1)),
                    "parameters": Field(
                        MapOf(
                            Obj(
                                {
                                    "values": Field(ListOf(Spec(), min_len=1)),
                                    "logspace": Field(ListOf(Num(), min_len=3), doc="[start exponent, stop, count]"),
                                    "linspace": Field(ListOf(Num(), min_len=3), doc="[start, stop, count]"),
                                    "uniform": Field(ListOf(Num(), min_len=2), doc="[low, high]"),
                                    "normal": Field(ListOf(Num(), min_len=2), doc="[mean, standard deviation]"),
                                    "percent": Field(Num(ge=0.0), doc="+- percent of the nominal value"),
                                    "also": Field(ListOf(Str()), default=[], doc="keys that get the same value"),
                                }
                            )
                        ),
                        required=True,
                    ),
                    "plots": Field(
                        Obj(
                            {
                                "metrics": Field(ListOf(Str())),
                                "fixed_time": Field(
                                    Obj(
                                        {
                                            "x": Field(Str(), required=True, doc="the swept key on the x axis"),
                                            "y": Field(Str(), default="tip.abs_band_time"),
                                            "group": Field(ListOf(Str()), default=[]),
                                            "bound": Field(
                                                Obj(
                                                    {
                                                        "columns": Field(ListOf(Str(), min_len=1), required=True),
                                                        "label": Field(Str(), default=""),
                                                    }
                                                ),
                                                doc="sweep.csv columns summed per run into a bound drawn as a line",
                                            ),
                                        }
                                    )
                                ),
                            }
                        )
                    ),
                }
            )
        ),
    }
)

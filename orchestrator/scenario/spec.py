"""The schema of a scenario file: every key, its type, its default, its bounds and what it means.

One section per concept; sections that a component consumes (real-time pacing, the HIL link,
connections, faults, step-response settings) are derived from that component's settings class
(orchestrator.settings), so each default is written once. ``slfm schema`` turns this into JSON Schema
for editors and docs/scenario-reference.md is generated from it (tests/test_schema.py keeps both
true). orchestrator.scenario.checks adds the checks that need more than one key.
"""

from __future__ import annotations

import re
from typing import Any

from orchestrator import plugins
from orchestrator.engine.events import Fault
from orchestrator.engine.graph import Connection
from orchestrator.engine.pacing import Realtime
from orchestrator.results.metrics import StepSettings
from orchestrator.scenario.limits import Limits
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

NAME_PATTERN = r"^[A-Za-z_][A-Za-z0-9_]*$"
_NAME = re.compile(NAME_PATTERN)


def name_problem(key: Any) -> str | None:
    """None for a valid slave, signal or variant name, else what is wrong with it."""
    if isinstance(key, str) and _NAME.match(key):
        return None
    return f"expected a name of letters, digits and '_' (not starting with a digit), found {found(key)}"


FILE_NAME_PATTERN = r"^[A-Za-z0-9_][A-Za-z0-9_.+-]{0,99}$"
_FILE_NAME = re.compile(FILE_NAME_PATTERN)


def safe_file_name(text: str) -> str:
    """``text`` made a file name that :class:`FileName` accepts (a file's stem with spaces, say)."""
    out = re.sub(r"[^A-Za-z0-9_.+-]", "_", text)[:100]
    return out if _FILE_NAME.match(out) else f"_{out}"[:100]


class FileName(Str):
    """A name that becomes part of a file or folder name: no path, nothing hidden, at most 100 characters."""

    expected = "a name of letters, digits, '_', '.', '+' and '-' (at most 100, not starting with '.' or '-')"

    def check(self, value: Any, path: str, origin: Origin, ctx: Ctx) -> Any:
        if isinstance(value, str) and _FILE_NAME.match(value):
            return value
        return self.fail(value, path, origin, ctx)

    def json_schema(self) -> dict[str, Any]:
        return {"type": "string", "pattern": FILE_NAME_PATTERN}


def _named(value: Spec) -> MapOf:
    return MapOf(value, key_check=name_problem, key_pattern=NAME_PATTERN)


class ModelSection(Spec):
    """The ``model:`` section: its schema is the one the plugin that registered it gives."""

    expected = "a model section"

    def _section(self) -> Any:
        return plugins.registry().model

    def check(self, value: Any, path: str, origin: Origin, ctx: Ctx) -> Any:
        try:
            section = self._section()
        except plugins.PluginError as exc:
            ctx.add(origin, path, str(exc))
            return INVALID
        if section is None:
            ctx.add(origin, path, "no installed slfm plugin provides a model section; remove it")
            return INVALID
        return section.spec.check(value, path, origin, ctx)

    def json_schema(self) -> dict[str, Any]:
        section = self._section()
        return section.spec.json_schema() if section is not None else {"type": "null"}

    @property
    def fields(self) -> dict[str, Field]:
        """The plugin's fields (for the generated reference)."""
        section = self._section()
        return section.spec.fields if section is not None else {}


TIME = Obj(
    {
        "start": Field(Num(), default=0.0, doc="start time in s"),
        "stop": Field(Num(), required=True, doc="end time in s"),
        "step": Field(Num(gt=0.0), required=True, doc="communication step in s; (stop - start) / step must be whole"),
    },
    doc="the time axis: t_k = start + k step",
)


class SlaveSpec(Obj):
    """A slave's mapping: the common keys plus those of its type (orchestrator.scenario.slave_types).

    ``fields`` lists the engine's own types' keys together (for the reference and JSON Schema); a
    slave is checked against the common keys and its own type's only, and a key of another type is
    refused by name.
    """

    def __init__(self, doc: str = "") -> None:
        from orchestrator.scenario import slave_types

        options: dict[str, Field] = {}
        for kind in slave_types.engine_types().values():
            options.update(kind.options)
        type_field = Field(Enum(tuple(slave_types.engine_types())), required=True, doc=slave_types.COMMON["type"].doc)
        common = {k: f for k, f in slave_types.COMMON.items() if k != "type"}
        super().__init__({"type": type_field, **options, **common}, doc)

    def check(self, value: Any, path: str, origin: Origin, ctx: Ctx) -> Any:
        from orchestrator.scenario import slave_types

        if not isinstance(value, dict):
            return self.fail(value, path, origin, ctx)
        where = getattr(value, "where", lambda k: origin)
        kind = value.get("type")
        if not isinstance(kind, str) or not kind:
            if "type" not in value:
                ctx.add(getattr(value, "origin", origin), f"{path}.type", "is required (what runs it)")
            else:
                ctx.add(where("type"), f"{path}.type", f"expected a slave type, found {found(kind)}")
            return INVALID
        try:
            own = slave_types.slave_type(kind)
        except plugins.PluginError as exc:
            ctx.add(where("type"), f"{path}.type", str(exc))
            return INVALID

        def elsewhere(key: str, _value: Any) -> str | None:
            owners = slave_types.owners(key)
            if owners:
                return f"has no effect on a slave of type {kind}; only on type {' or '.join(owners)}"
            return None

        spec = Obj({**slave_types.COMMON, **own.options}, self.doc, unknown=elsewhere)
        return spec.check(value, path, origin, ctx)


SLAVE = SlaveSpec(doc="one co-simulation slave")

CONNECTION_OPTIONS = ("gain", "offset", "delayed", "initial", "convert", "threshold")
CONNECTION_OBJ = Obj(
    {
        "from": Field(Str(), required=True, doc="source 'slave.output' (a bare signal name: its output y)"),
        "to": Field(Str(), required=True, doc="destination 'slave.input'"),
        **{k: v for k, v in Obj.of(Connection).fields.items() if k in CONNECTION_OPTIONS},
    },
    doc="a connection with options",
)
CONNECTION = Either(
    lambda v: Str() if isinstance(v, str) else CONNECTION_OBJ if isinstance(v, dict) else None,
    "'a.out -> b.in' or a mapping with from and to",
    (Str(), CONNECTION_OBJ),
)

EVENT = Obj(
    {
        "time": Field(Num(), required=True, doc="when (s): the first communication point within half a step"),
        "set": Field(MapOf(Spec()), doc="parameter values to set, by 'slave.parameter'"),
        "fault": Field(Obj.of(Fault), doc="a sensor fault"),
        "tick": Field(ListOf(Str(), min_len=1), doc="triggered input clocks that tick, by 'slave.clock'"),
        "note": Field(Str(), default="", doc="free text for the run log"),
    },
    doc="a timed event: exactly one of set, fault or tick",
)

RECORD = Obj(
    {
        "signals": Field(
            Either(
                lambda v: Enum(("all",)) if isinstance(v, str) else ListOf(Str()),
                "'all' or a list of 'slave.variable'",
                (Enum(("all",)), ListOf(Str())),
            ),
            default="all",
            doc="all: every output; or a list (inputs too)",
        ),
        "decimation": Field(Num(integer=True, ge=1), default=1, doc="record every k-th communication point"),
        "flush_rows": Field(Num(integer=True, ge=1), doc="rows per CSV chunk (default 500, or 50 ms of rows paced)"),
    },
    doc="what goes into results.csv and results.mat",
)

_STEP = Obj(
    {
        "signal": Field(Str(), required=True, doc="'slave.variable' judged"),
        "target": Field(Spec(), doc="set-point: a number or 'slave.variable' (default 0)"),
    },
    doc="one signal's step response: settling, bands, overshoot, integral indices",
)
RESERVED_METRIC_NAMES = ("control", "observer", "chattering", "run")
"""Groups of metrics.json that a step metric's name would collide with."""


def _step_metric_name(key: Any) -> str | None:
    if key in RESERVED_METRIC_NAMES:
        return f"expected a name other than {', '.join(RESERVED_METRIC_NAMES)} (groups of metrics.json), found {key!r}"
    return name_problem(key)


def _moved_step_metric(key: str, value: Any) -> str | None:
    """The message for a step metric written directly under metrics (the form before they were named)."""
    if isinstance(value, dict) and "signal" in value:
        return (
            f"unknown key {key!r}: step-response metrics are named under metrics.step: write "
            f"metrics.step.{key}: {{signal: ..., target: ...}}"
        )
    return None


CHATTERING = Obj(
    {
        "signal": Field(Str(), required=True, doc="'slave.variable' judged"),
        "target": Field(Spec(), doc="subtracted before the peak-to-peak: a number or 'slave.variable' (default 0)"),
        "start": Field(
            Either(
                lambda v: Enum(("settled",)) if isinstance(v, str) else Num(ge=0.0),
                "'settled' or a time (s)",
                (Enum(("settled",)), Num(ge=0.0)),
            ),
            default="settled",
            doc="window start: 'settled' (when metrics.settled_by settled; without that, the last "
            "steady_window) or a time",
        ),
        "highpass": Field(Num(gt=0.0), default=10.0, doc="high-pass cut-off (Hz), below the recording's Nyquist"),
        "cycle_tolerance": Field(
            Num(gt=0.0, lt=1.0), default=0.05, doc="limit-cycle search tolerance, a fraction of the peak-to-peak"
        ),
    },
    doc="one signal's chattering over a window",
)
METRICS = Obj(
    {
        "step": Field(
            MapOf(_STEP, key_check=_step_metric_name, key_pattern=NAME_PATTERN),
            default={},
            doc="step-response metrics of any signals, by a name of your choice (metrics.json and sweep.csv "
            "use the name: NAME.settling_time)",
        ),
        "settled_by": Field(
            Str(),
            doc="the step metric whose settling time says a run settled (sweep summaries, chattering windows "
            "that start when settled); default: the first of metrics.step",
        ),
        "control": Field(
            Obj(
                {
                    "signal": Field(Str(), required=True, doc="'slave.variable' of the control"),
                    "limit": Field(Num(ge=0.0), doc="actuator limit, for the time spent saturated"),
                }
            ),
            doc="peak, energy, total variation, saturation of the control",
        ),
        "observer": Field(
            Obj(
                {
                    "estimate": Field(ListOf(Str(), min_len=1), required=True, doc="estimated signals"),
                    "truth": Field(ListOf(Str(), min_len=1), required=True, doc="true signals, in the same order"),
                    "band": Field(Num(gt=0.0), default=0.02, doc="convergence band, of each signal's range"),
                }
            ),
            doc="convergence of an observer",
        ),
        "chattering": Field(
            _named(CHATTERING),
            doc="chattering of any signals, by a name of your choice (definitions: docs/chattering.md)",
        ),
        **Obj.of(StepSettings).fields,
    },
    doc="what metrics.json holds (definitions: docs/results.md)",
    unknown=_moved_step_metric,
)

PLOT = Obj(
    {
        "name": Field(FileName(), required=True, doc="file name (NAME.png)"),
        "title": Field(Str(), default=""),
        "signals": Field(
            ListOf(
                Either(
                    lambda v: Str() if isinstance(v, str) else ListOf(Str(), min_len=1),
                    "'slave.variable' or a list of them (drawn in one panel)",
                    (Str(), ListOf(Str(), min_len=1)),
                ),
                min_len=1,
            ),
            required=True,
            doc="one panel per item; a list shares a panel",
        ),
        "ylabel": Field(Str(), default=""),
        "compare": Field(Bool(), default=True, doc="overlay the variants in compare_NAME.png"),
    },
    doc="one PNG figure",
)

SWEEP_PARAMETER = Obj(
    {
        "values": Field(ListOf(Spec(), min_len=1), doc="these values"),
        "logspace": Field(ListOf(Num(), min_len=3), doc="[start exponent, stop exponent, count]"),
        "linspace": Field(ListOf(Num(), min_len=3), doc="[start, stop, count]"),
        "uniform": Field(ListOf(Num(), min_len=2), doc="random mode: [low, high]"),
        "normal": Field(ListOf(Num(), min_len=2), doc="random mode: [mean, standard deviation]"),
        "percent": Field(Num(ge=0.0), doc="+- percent of the nominal value"),
        "also": Field(ListOf(Str()), default=[], doc="keys that get the same value"),
    },
    doc="how one swept key varies: exactly one of values, logspace, linspace, uniform, normal, percent",
)

SWEEP = Obj(
    {
        "mode": Field(Enum(("grid", "random")), default="grid", doc="every combination, or seeded samples"),
        "samples": Field(Num(integer=True, ge=1), default=100, doc="random mode: number of samples"),
        "seed": Field(Num(integer=True, ge=0), default=0, doc="random mode: the generator's seed"),
        "seeds": Field(
            ListOf(Num(integer=True, ge=0), min_len=1),
            doc="random mode: several seeds, `samples` draws each (replaces seed); the table gets a seed column",
        ),
        "recheck": Field(
            MapOf(Spec()),
            doc="overrides (dotted keys) with which every run that did not settle is run again, for example "
            "{time.step: 1.0e-4}: a failure that disappears is classed 'step size'",
        ),
        "variants": Field(ListOf(Str(), min_len=1), doc="default: every variant"),
        "parameters": Field(MapOf(SWEEP_PARAMETER), required=True, doc="by dotted key, as --set names them"),
        "plots": Field(
            Obj(
                {
                    "metrics": Field(
                        ListOf(Str()),
                        doc="sweep.csv columns drawn as histograms and scatter (default: the settled_by "
                        "metric's settling time, band time, overshoot and ISE, and the control's peak)",
                    ),
                    "fixed_time": Field(
                        Obj(
                            {
                                "x": Field(Str(), required=True, doc="the swept key on the x axis"),
                                "y": Field(Str(), doc="the column on the y axis (default: SETTLED_BY.abs_band_time)"),
                                "group": Field(ListOf(Str()), default=[], doc="swept keys that split the series"),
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
                        ),
                        doc="time to a band against the initial error (fixed_time.png, fixed_time.csv)",
                    ),
                    "scaling": Field(
                        Obj(
                            {
                                "x": Field(Str(), required=True, doc="the swept key on the (log) x axis"),
                                "group": Field(ListOf(Str()), default=[], doc="swept keys that split the series"),
                                "fit": Field(ListOf(Str()), default=[], doc="columns drawn log-log with fitted slopes"),
                                "plain": Field(ListOf(Str()), default=[], doc="columns drawn against log x, no fit"),
                            }
                        ),
                        doc="metrics against a swept value with power-law slopes (scaling.png, scaling.csv)",
                    ),
                }
            )
        ),
    },
    doc="the runs `slfm sweep` makes of this scenario: a grid, or random samples",
)

SCHEMA = Obj(
    {
        "extends": Field(Str(), doc="a scenario file this one builds on (merged before this file's keys)"),
        "name": Field(FileName(), doc="names the results folder (default: the file's name)"),
        "description": Field(Str(), default="", doc="one line for listings"),
        "time": Field(TIME, required=True),
        "algorithm": Field(
            Enum(("gauss-seidel", "jacobi")), default="gauss-seidel", doc="order of the exchange (exchange semantics)"
        ),
        "engine": Field(
            Enum(("auto", "native", "python")),
            default="auto",
            doc="the loop over communication points: native (in C, FMUs and built-in signals only), python, "
            "or auto (native when the scenario allows it; run.log says which ran and why)",
        ),
        "compiled": Field(
            Bool(),
            default=False,
            doc="run every Python slave that has a compiled twin as that twin (type: fmu, fmu: builtin:NAME, "
            "the same parameters); slfm run|sweep --compiled sets it",
        ),
        "realtime": Field(Obj.of(Realtime)),
        "model": Field(ModelSection(), doc="the plant model, as the plugin that provides it defines it"),
        "system": Field(
            Obj(
                {
                    "ssp": Field(Str(), doc="an .ssp package or a .ssd file (relative to this file)"),
                    "osp": Field(
                        Str(), doc="or an OSP system structure, OspSystemStructure.xml (relative to this file)"
                    ),
                    "parameter_sets": Field(
                        MapOf(Str()),
                        default={},
                        doc="component name to an .ssv file of the package applied after the package's own bindings",
                    ),
                    "fmus": Field(
                        MapOf(Str()),
                        default={},
                        doc="component name to the FMU run instead of the package's (a path or builtin:NAME)",
                    ),
                }
            ),
            doc="a system from an SSP or OSP file: its FMUs become slaves, its connections connections "
            "(docs/exchange.md)",
        ),
        "slaves": Field(_named(SLAVE), required=True, doc="the slaves by name"),
        "signals": Field(
            _named(MapOf(Spec())), default={}, doc="sources with one output y: constant, step, ramp, sine, table"
        ),
        "connections": Field(ListOf(CONNECTION), default=[], doc="what feeds each input"),
        "events": Field(ListOf(EVENT), default=[], doc="parameter changes and faults at given times"),
        "record": Field(RECORD),
        "metrics": Field(METRICS),
        "plots": Field(ListOf(PLOT), default=[], doc="PNG figures (default: one per slave)"),
        "variants": Field(_named(MapOf(Spec())), default={}, doc="named sets of dotted overrides, run in turn"),
        "output": Field(Str(), doc="folder the results folder goes into (default runs)"),
        "sweep": Field(SWEEP),
        "limits": Field(Obj.of(Limits), doc="how large a run and a sweep may be (raise them for a large study)"),
    },
    doc="an slfm scenario file",
)

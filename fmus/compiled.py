"""The observer and the controllers compiled from C: Co-Simulation FMUs twinned with the Python slaves.

Each compiled law (fmus/src/observer.c, nntsm.c, linear_smc.c, joint_pd.c, torque_voltage.c) is one
small C file behind the generic table model (fmus/src/table_model.c) and the FMI wrappers. A
scenario names it ``builtin:NAME`` with NAME its Python twin's class name and gives it the twin's
parameters; :func:`fmu_values` checks them with the twin's own checks and computes, once, what the
C code needs: the design model's transformation, the observer's gains, the surface of the linear
SMC. The C code builds no model; it only discretizes (the observer's matrix exponential).

Value references follow the order of :func:`variables`; the C files see them as ``VR_*`` macros in
the generated model_config.h, an array parameter as the reference of its first entry (matrices row
by row, named ``T_bar[i,j]`` in the model description).
"""

from __future__ import annotations

import re
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from functools import cache
from typing import Any

import numpy as np

from fmus import fmi_xml
from fmus.fmi_xml import Variable

SWITCHING_CODES = {"sign": 0, "sat": 1, "tanh": 2, "implicit": 3}  # sliding.h
HIGH_POWER_CODES = {"smooth": 0, "exact": 1}
SHARED_SOURCES = ("sliding.c", "table_model.c")
SHARED_HEADERS = ("sliding.h", "table_model.h")
# The kinds of model_api.h's VariableKind, as table_model.c reads them.
KIND = {"input": 1, "fixed": 3, "output": 5}


@dataclass(frozen=True)
class Port:
    """One variable (or array) of a compiled law, as the scenario and the C code see it."""

    name: str
    causality: str  # input, output, parameter
    unit: str | None
    description: str
    shape: tuple[int, ...] = ()
    depends: tuple[str, ...] = ()  # outputs: the inputs they are computed from


@dataclass(frozen=True)
class CompiledLaw:
    """A compiled twin of a Python slave."""

    name: str  # model identifier and builtin:NAME, the twin's class name
    twin: str  # package.module:Class
    source: str  # the law's C file
    label: str
    ports: tuple[Port, ...]
    # (twin parameters, communication step or None) -> values of the parameter ports
    derive: Callable[[Mapping[str, Any], float | None], dict[str, Any]]
    work: int  # size of the law's work array (table_model.h)


def _model(params: Mapping[str, Any]) -> Any:
    model = params.get("model")
    if model is None:
        from fmus.presets import preset

        model = preset("paper", 2)
    return model


def _design(params: Mapping[str, Any]) -> Any:
    from controllers.design_model import design_model

    return design_model(_model(params))


def _shared(params: Mapping[str, Any]) -> dict[str, Any]:
    return {
        "switching": SWITCHING_CODES[params["switching"]],
        "width": params["width"],
        "sample_time": params["sample_time"],
        "tau_max": params["tau_max"],
    }


def _nntsm(params: Mapping[str, Any], step: float | None = None) -> dict[str, Any]:
    dm = _design(params)
    out = _shared(params)
    out.update({k: params[k] for k in ("alpha", "kappa1", "kappa2", "gamma1", "gamma2", "eps")})
    out["high_power"] = HIGH_POWER_CODES[params["high_power"]]
    out.update({k: params[k] for k in ("c1", "c2", "p", "q", "eta", "disturbance_bound")})
    out.update({"T_bar": dm.T_bar, "f": dm.f, "scale": dm.scale})
    return out


def _observer(params: Mapping[str, Any], step: float | None = None) -> dict[str, Any]:
    from controllers.observer import discretization, linear_gain

    dm = _design(params)
    L = linear_gain(dm, params)
    D = L / np.linalg.norm(L, 2)
    out = {k: params[k] for k in ("k1", "k2", "mu1", "mu2", "e_clip", "substeps", "initial")}
    # The sub-step the run takes, discretized as the Python slave does (scipy's expm): the same bits.
    h_sub = step / params["substeps"] if step else 0.0
    rows, Gv, Gy = discretization(dm, L, D, h_sub) if step else (np.zeros((4, 6)), np.zeros(4), np.zeros((4, 2)))
    out.update(
        {
            "h_design": h_sub,
            "step_rows": rows,
            "step_Gv": Gv,
            "step_Gy": Gy,
            "F": dm.A_c - L @ dm.C_bar,
            "L": L,
            "D": D,
            "C_bar": dm.C_bar,
            "T_bar": dm.T_bar,
            "T_bar_inv": np.linalg.inv(dm.T_bar),
            "scale": dm.scale,
        }
    )
    return out


def _linear_smc(params: Mapping[str, Any], step: float | None = None) -> dict[str, Any]:
    from controllers.design_model import one_mode_matrices
    from controllers.smc import surface_vector

    model = _model(params)
    full = {**params, "model": model}
    A, B, _ = one_mode_matrices(model.design_model)
    c = surface_vector(full)
    out = _shared(params)
    out.update({"lam": params["lam"], "k": params["k"], "c": c, "cA": c @ A, "cB": float(c @ B)})
    out["flat_row"] = _design(params).T_bar[0]
    return out


def _joint_pd(params: Mapping[str, Any], step: float | None = None) -> dict[str, Any]:
    return {k: params[k] for k in ("kp", "kd", "tau_f", "tau_max")}


def _torque_voltage(params: Mapping[str, Any], step: float | None = None) -> dict[str, Any]:
    out = {k: params[k] for k in ("R_m", "k_t", "k_m", "K_g", "eta_g", "eta_m", "B_eq", "V_max")}
    out["dphi0"] = _model(params).design_model.modes[0].dphi0
    return out


def _inp(name: str, unit: str | None, text: str) -> Port:
    return Port(name, "input", unit, text)


def _par(name: str, text: str, unit: str | None = None, shape: tuple[int, ...] = ()) -> Port:
    return Port(name, "parameter", unit, text, shape)


STATE = ("theta", "dtheta", "p1", "dp1", "theta_d")
_STATE_PORTS = (
    _inp("theta", "rad", "rigid-body angle (estimate)"),
    _inp("dtheta", "rad/s", "rigid-body rate (estimate)"),
    _inp("p1", None, "first modal coordinate (estimate)"),
    _inp("dp1", None, "first modal rate (estimate)"),
    _inp("theta_d", "rad", "tip set-point"),
)
_SHARED_PORTS = (
    _par("switching", "replacement of sgn: 0 sign, 1 sat, 2 tanh, 3 implicit"),
    _par("width", "boundary layer of sat and tanh (units of the sliding variable)"),
    _par("sample_time", "sampling period implicit switching assumes before the first step", "s"),
    _par("tau_max", "torque limit; 0: none", "N.m"),
)


def _out(name: str, unit: str | None, text: str, depends: Sequence[str]) -> Port:
    return Port(name, "output", unit, text, depends=tuple(depends))


LAWS = {
    law.name: law
    for law in (
        CompiledLaw(
            "NestedTerminalSMC",
            "controllers.nntsm:NestedTerminalSMC",
            "nntsm.c",
            "nested non-singular terminal sliding-mode controller (paper eq. 14, 33), compiled",
            (
                *_STATE_PORTS,
                _out("tau", "N.m", "hub torque command", STATE),
                _out("s0", None, "s0 = e = zbar1 - zbar1_d (rad)", STATE),
                _out("s1", None, "first nested surface", STATE),
                _out("s2", None, "second nested surface", STATE),
                _out("s3", None, "terminal surface", STATE),
                _out("Phi", None, "ds3/dt without e'''' (scaled units)", STATE),
                *_SHARED_PORTS,
                _par("alpha", "linear gains alpha_0..2", "1/s", (3,)),
                _par("kappa1", "sub-linear gains kappa_01..21", None, (3,)),
                _par("kappa2", "super-linear gains kappa_02..22", None, (3,)),
                _par("gamma1", "sub-linear exponent, 0 < gamma1 < 1"),
                _par("gamma2", "super-linear exponent, > 1 (>= 3 with high_power exact)"),
                _par("eps", "regularisation of phi_eps (rad)"),
                _par("high_power", "|s|^gamma2 sgn(s): 0 smooth, 1 exact"),
                _par("c1", "reaching gain of |s3|^p"),
                _par("c2", "reaching gain of |s3|^q"),
                _par("p", "reaching exponent, 0 < p < 1"),
                _par("q", "reaching exponent, q > 1"),
                _par("eta", "switching gain (scaled units), eta > disturbance_bound"),
                _par("disturbance_bound", "bound of the matched disturbance in scaled units (N m / T00)"),
                _par("T_bar", "design model: scaled canonical transformation zbar = T_bar psi", None, (4, 4)),
                _par("f", "design model: characteristic coefficients f0..f3 (zbar4' = -f . zbar + v)", None, (4,)),
                _par("scale", "design model: T00, tau = T00 v"),
            ),
            _nntsm,
            1,
        ),
        CompiledLaw(
            "FixedTimeObserver",
            "controllers.observer:FixedTimeObserver",
            "observer.c",
            "fixed-time sliding-mode observer (paper eq. 24), compiled",
            (
                _inp("y1", "rad", "measured tip angle theta_t"),
                _inp("y2", "rad", "measured clamped-joint angle theta_c"),
                _inp("u", "N.m", "torque applied to the plant"),
                _out("theta_hat", "rad", "estimated rigid-body angle", ()),
                _out("dtheta_hat", "rad/s", "estimated rigid-body rate", ()),
                _out("p1_hat", None, "estimated first modal coordinate", ()),
                _out("dp1_hat", None, "estimated first modal rate", ()),
                _out("z1_hat", "rad", "scaled canonical estimate (flat output)", ()),
                _out("z2_hat", None, "scaled canonical estimate", ()),
                _out("z3_hat", None, "scaled canonical estimate", ()),
                _out("z4_hat", None, "scaled canonical estimate", ()),
                _out("ey1", "rad", "output error of theta_t", ("y1",)),
                _out("ey2", "rad", "output error of theta_c", ("y2",)),
                _out("y1_hat", "rad", "estimated tip angle C_bar zbar (row 1)", ()),
                _out("y2_hat", "rad", "estimated clamped-joint angle C_bar zbar (row 2)", ()),
                _par("k1", "gain of the sub-linear injection"),
                _par("k2", "gain of the super-linear injection"),
                _par("mu1", "sub-linear exponent, 0 < mu1 < 1"),
                _par("mu2", "super-linear exponent, mu2 > 1"),
                _par("e_clip", "output error clip before the mu2 power", "rad"),
                _par("substeps", "sub-steps per communication step (an integer)"),
                _par("initial", "initial estimate of [theta, dtheta, p1, dp1]", None, (4,)),
                _par("h_design", "the sub-step step_* are for; 0: none, computed here for every sub-step", "s"),
                _par("step_rows", "[Ad, Gw D] of one sub-step of h_design", None, (4, 6)),
                _par("step_Gv", "effect of v = u / T00 over one sub-step of h_design", None, (4,)),
                _par("step_Gy", "effect of y over one sub-step of h_design", None, (4, 2)),
                _par("F", "A_c - L C_bar", None, (4, 4)),
                _par("L", "linear injection gain", None, (4, 2)),
                _par("D", "direction of the nonlinear injection, L / ||L||", None, (4, 2)),
                _par("C_bar", "design model: output matrix y = C_bar zbar", None, (2, 4)),
                _par("T_bar", "design model: zbar = T_bar psi", None, (4, 4)),
                _par("T_bar_inv", "design model: psi = T_bar_inv zbar", None, (4, 4)),
                _par("scale", "design model: T00, v = u / T00"),
            ),
            _observer,
            1 + 24 + 4 + 8,
        ),
        CompiledLaw(
            "LinearSMC",
            "controllers.smc:LinearSMC",
            "linear_smc.c",
            "sliding-mode control on a linear surface (the FOSMC baseline), compiled",
            (
                *_STATE_PORTS,
                _out("tau", "N.m", "hub torque command", STATE),
                _out("s", None, "linear sliding variable", STATE),
                _out("s0", None, "flat-output error zbar1 - zbar1_d (rad)", STATE),
                *_SHARED_PORTS,
                _par("lam", "linear reaching gain", "1/s"),
                _par("k", "switching gain (units of s per second)"),
                _par("c", "surface coefficients on [theta, theta', p1, p1']", None, (4,)),
                _par("cA", "c A of the design model", None, (4,)),
                _par("cB", "c B of the design model"),
                _par("flat_row", "first row of T_bar: zbar1 = flat_row . psi", None, (4,)),
            ),
            _linear_smc,
            1,
        ),
        CompiledLaw(
            "JointPD",
            "controllers.pd:JointPD",
            "joint_pd.c",
            "collocated joint PD with a filtered derivative (the PD baseline), compiled",
            (
                _inp("theta_c", "rad", "measured clamped-joint angle"),
                _inp("theta_d", "rad", "set-point"),
                _out("tau", "N.m", "hub torque command", ("theta_c", "theta_d")),
                _out("rate", "rad/s", "filtered joint rate", ("theta_c",)),
                _par("kp", "proportional gain", "N.m/rad"),
                _par("kd", "derivative gain", "N.m.s/rad"),
                _par("tau_f", "derivative filter time constant", "s"),
                _par("tau_max", "torque limit; 0: none", "N.m"),
            ),
            _joint_pd,
            2,
        ),
        CompiledLaw(
            "TorqueToVoltage",
            "controllers.quanser:TorqueToVoltage",
            "torque_voltage.c",
            "torque-to-voltage stage of the Quanser rig (motor-model inversion, +-V_max), compiled",
            (
                _inp("tau", "N.m", "torque demanded by the controller"),
                _inp("dtheta", "rad/s", "estimated rigid-body rate"),
                _inp("dp1", None, "estimated modal rate"),
                _out("V", "V", "voltage command to the amplifier", ("tau", "dtheta", "dp1")),
                _out("tau_eff", "N.m", "torque expected from V", ("tau", "dtheta", "dp1")),
                _par("R_m", "motor resistance", "Ohm"),
                _par("k_t", "motor torque constant", "N.m/A"),
                _par("k_m", "back-EMF constant", "V.s/rad"),
                _par("K_g", "gear ratio"),
                _par("eta_g", "gearbox efficiency"),
                _par("eta_m", "motor efficiency"),
                _par("B_eq", "viscous friction", "N.m.s/rad"),
                _par("V_max", "amplifier limit; 0: none", "V"),
                _par("dphi0", "design model: dphi1(0), servo angle = theta + dphi1(0) p1"),
            ),
            _torque_voltage,
            1,
        ),
    )
}


def law(name: str) -> CompiledLaw:
    """The compiled law called ``name``; ValueError naming the known ones otherwise."""
    if name not in LAWS:
        raise ValueError(f"unknown compiled model {name!r}: expected one of {', '.join(LAWS)}")
    return LAWS[name]


def twin_class(name: str) -> Any:
    """The Python slave class a compiled law reproduces."""
    from orchestrator.slaves.python import load_slave_class

    return load_slave_class(law(name).twin)


def _scalar_names(port: Port) -> list[str]:
    if not port.shape:
        return [port.name]
    if len(port.shape) == 1:
        return [f"{port.name}[{i + 1}]" for i in range(port.shape[0])]
    rows, cols = port.shape
    return [f"{port.name}[{i + 1},{j + 1}]" for i in range(rows) for j in range(cols)]


def flatten(name: str, values: Mapping[str, Any]) -> dict[str, float]:
    """The FMU's scalar parameter values from :attr:`CompiledLaw.derive`'s output (arrays row by row).

    Raises
    ------
    ValueError
        A value whose size does not match its port's shape.
    """
    out: dict[str, float] = {}
    for port in law(name).ports:
        if port.causality != "parameter":
            continue
        flat = np.asarray(values[port.name], dtype=float).reshape(-1)
        names = _scalar_names(port)
        if flat.size != len(names):
            raise ValueError(f"{name}.{port.name}: expected {len(names)} values, found {flat.size}")
        out.update(zip(names, map(float, flat)))
    return out


def fmu_values(name: str, params: Mapping[str, Any], step: float | None = None) -> dict[str, float]:
    """The FMU parameter values for the twin's parameters ``params`` (checked, defaults completed)
    and the communication step the FMU will take (None: not known)."""
    return flatten(name, law(name).derive(params, step))


@cache
def default_values(name: str) -> dict[str, float]:
    """The FMU's start values: the twin's defaults on the paper preset's design model."""
    return fmu_values(name, {**twin_class(name).with_defaults({}), "model": None})


def _macro(name: str) -> str:
    return "VR_" + re.sub(r"\W", "_", name).upper()


def variables(name: str) -> list[Variable]:
    """Every scalar variable of a compiled law in value-reference order (1, 2, ...)."""
    spec = law(name)
    starts = default_values(name)
    out: list[Variable] = []
    vr = 1
    for port in spec.ports:
        for scalar in _scalar_names(port):
            if port.causality == "parameter":
                out.append(
                    Variable(scalar, vr, "parameter", "fixed", "exact", starts[scalar], port.unit, port.description)
                )
            elif port.causality == "input":
                out.append(Variable(scalar, vr, "input", "continuous", None, 0.0, port.unit, port.description))
            else:
                out.append(
                    Variable(
                        scalar,
                        vr,
                        "output",
                        "continuous",
                        "calculated",
                        None,
                        port.unit,
                        port.description,
                        depends=port.depends,
                    )
                )
            vr += 1
    return out


def sample_clock(name: str, interval: float) -> fmi_xml.SampleClock:
    """The input clock of a sampled build: the value reference after the law's variables.

    Raises
    ------
    ValueError
        An interval that is not a finite number > 0.
    """
    if isinstance(interval, bool) or not isinstance(interval, int | float) or not (0.0 < interval < float("inf")):
        raise ValueError(f"{name}: the sample interval must be a finite number of seconds > 0, got {interval!r}")
    return fmi_xml.SampleClock(len(variables(name)) + 1, float(interval))


def render(name: str, guid: str = "{GUID}", fmi_version: int = 2, sample: float | None = None) -> str:
    """modelDescription.xml (FMI 2.0 or 3.0, Co-Simulation) of a compiled law; with ``sample`` (FMI
    3.0 only) the law runs at the ticks of an input clock of that interval."""
    spec = law(name)
    return fmi_xml.render(
        name,
        spec.label,
        variables(name),
        (spec.source, *SHARED_SOURCES),
        guid,
        fmi_version,
        model_exchange=False,
        clock=sample_clock(name, sample) if sample is not None else None,
    )


def config_header(name: str, guid: str, sample: float | None = None) -> str:
    """model_config.h: the variables' table (kind, start, name) and a VR_* macro per port (and, for a
    sampled build, the clock's MODEL_VR_SAMPLE and MODEL_SAMPLE_INTERVAL)."""
    spec = law(name)
    vs = variables(name)
    n = len(vs) + 1
    kinds, starts, names = [0] * n, [0.0] * n, ['"time"'] * n
    for v in vs:
        kinds[v.vr] = KIND["fixed" if v.causality == "parameter" else v.causality]
        starts[v.vr] = v.start if v.start is not None else 0.0
        names[v.vr] = '"' + v.name + '"'
    inputs = [v.vr for v in vs if v.causality == "input"]
    defines: dict[str, object] = {
        "MODEL_N_VARS": n,
        "MODEL_N_WORK": spec.work,
        "MODEL_KINDS": "{" + ", ".join(map(str, kinds)) + "}",
        "MODEL_STARTS": fmi_xml.c_array(starts),
        "MODEL_NAMES": "{" + ", ".join(names) + "}",
        # the inputs' references, so a check of the inputs alone does not scan every parameter
        "MODEL_N_INPUTS": len(inputs),
        "MODEL_INPUTS": "{" + ", ".join(map(str, inputs or [0])) + "}",
    }
    vr = 1
    for port in spec.ports:
        defines[_macro(port.name)] = vr
        vr += len(_scalar_names(port))
    if sample is not None:
        clock = sample_clock(name, sample)
        defines.update({"MODEL_VR_SAMPLE": clock.vr, "MODEL_SAMPLE_INTERVAL": repr(clock.interval)})
    return fmi_xml.config_header(guid, defines)

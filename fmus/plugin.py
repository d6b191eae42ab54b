"""This project's plant as an slfm plugin: built-in FMUs and the scenario's ``model:`` section.

Registered through the ``slfm.plugins`` entry point (pyproject.toml); see :mod:`orchestrator.plugins`.
Nothing here runs at import: the registry calls :func:`register` the first time a scenario names a
built-in FMU or has a ``model:`` section.
"""

from __future__ import annotations

from functools import cache
from pathlib import Path
from typing import Any

from fmus.presets import PRESETS
from orchestrator.engine.slave import Variable
from orchestrator.plugins import BuiltinFMU, ModelSection, PluginCommand, Registry
from orchestrator.scenario.schema import Enum, Field, Num, Obj

BEAM_SPEC = Obj(
    {
        "EI": Field(Num(), doc="flexural rigidity (N m^2)"),
        "rho": Field(Num(), doc="linear mass density (kg/m)"),
        "l": Field(Num(), doc="length (m)"),
        "J_h": Field(Num(), doc="hub inertia (kg m^2)"),
        "m_p": Field(Num(), doc="payload mass at the tip (kg)"),
        "J_p": Field(Num(), doc="payload inertia at the tip (kg m^2)"),
    }
)

MODEL_SPEC = Obj(
    {
        "preset": Field(Enum(PRESETS), default="paper", doc="where the modal numbers come from"),
        "modes": Field(Num(integer=True, ge=1), default=2, doc="flexible modes of the plant"),
        "zeta": Field(Num(ge=0.0), default=0.01, doc="modal damping ratio of every mode"),
        "beam": Field(BEAM_SPEC, doc="physical preset: the beam to solve (default: the paper's Table 1)"),
        "plant_beam": Field(
            BEAM_SPEC,
            doc="physical preset: the beam the plant FMU simulates when it is not the design's (a physically "
            "perturbed plant; unnamed values are model.beam's); the controllers keep the design model of model.beam",
        ),
        "uncertainty": Field(
            Obj(
                {
                    key: Field(Num(ge=0.0, lt=1.0), doc=f"relative half-width of the box in {key}")
                    for key in ("J_t", "omega1", "zeta1", "dphi1_0", "phi1_l")
                }
            ),
            doc="a box of plants around this one: the controllers report the worst zero of their flat output "
            "over its corners (robustness.* in metrics.json and sweep.csv)",
        ),
        "design": Field(
            Enum(("nominal", "robust")),
            default="nominal",
            doc="the controllers' design model: the plant's own, or robust: dphi1(0) raised to the box's worst "
            "J_t dphi1(0), so that no plant in the uncertainty box gives the flat output a right-half-plane zero",
        ),
    },
    doc="the plant model: parameters of the built-in plant FMU and design model of the controllers",
)


class ModelValueError(ValueError):
    """A ``model:`` section that cannot be resolved; ``key`` is the sub-key it is wrong at."""

    def __init__(self, message: str, key: str = "") -> None:
        super().__init__(message)
        self.key = key


def resolve_model(values: dict[str, Any]) -> Any:
    """The plant parameters of a checked ``model:`` section (see fmus.presets.preset).

    The result is the plant the FMU simulates; its ``design`` is the controllers' model when that is
    another one: the robust design (``design: robust``) or, with ``plant_beam``, the beam of
    ``model.beam`` while the plant FMU gets the modes of ``plant_beam``.
    """
    from dataclasses import replace

    from fmus.beam import PAPER_BEAM, Beam
    from fmus.presets import preset
    from fmus.uncertainty import robust_design

    def given(section: dict[str, Any] | None) -> dict[str, float]:
        return {k: v for k, v in (section or {}).items() if v is not None}

    beam = Beam(**given(values.get("beam"))) if values.get("beam") else None
    name = values.get("preset") or "paper"
    if beam is not None and name == "paper":
        raise ModelValueError("a beam is only used with preset: physical (the paper preset is fixed)", "beam")
    if values.get("plant_beam") and name != "physical":
        raise ModelValueError(f"plant_beam is only used with preset: physical (found preset: {name})", "plant_beam")
    modes, zeta = values.get("modes") or 2, values.get("zeta") or 0.0
    plant = preset(name, modes, zeta, beam)
    truth = plant
    if values.get("plant_beam"):
        perturbed = replace(beam or PAPER_BEAM, **given(values["plant_beam"]))
        truth = preset("physical", modes, zeta, perturbed)
        truth = replace(truth, design=plant, source=f"{truth.source}; design model: {plant.source}")
    box = {k: v for k, v in (values.get("uncertainty") or {}).items() if v}
    if values.get("design") == "robust":
        if not box:
            raise ModelValueError(
                "design: robust needs the uncertainty box to be robust to (model.uncertainty)", "design"
            )
        design = robust_design(plant, box)
        factor = design.modes[0].dphi0 / plant.modes[0].dphi0
        source = f"{truth.source}; design model robust to {box}: dphi1(0) x {factor:.4g} = {design.modes[0].dphi0:.6g}"
        return replace(truth, design=design, uncertainty=tuple(box.items()), source=source)
    return replace(truth, uncertainty=tuple(box.items())) if box else truth


def _summary(model: Any) -> tuple[str, dict[str, float]]:
    return model.source, model.fmu_parameters()


def _interface(variables: list) -> dict[str, Variable]:
    """What an FMU built from these variable lists declares, as slaves see it (fmi_xml.Variable in)."""
    inputs = {v.name for v in variables if v.causality == "input"}
    out: dict[str, Variable] = {}
    for v in variables:
        if v.causality not in ("input", "output", "parameter"):
            continue
        out[v.name] = Variable(
            name=v.name,
            causality=v.causality,
            unit=v.unit,
            start=v.start,
            feedthrough=v.causality == "output" and any(d in inputs for d in v.depends),
            description=v.description,
            variability=v.variability,
            initial=v.initial,
        )
    return out


@cache
def _slfm_variables(n_modes: int) -> dict[str, Variable]:
    from fmus.model_description import plant_variables
    from fmus.presets import preset

    return _interface(plant_variables(preset("paper", n_modes)))


@cache
def _quanser_variables() -> dict[str, Variable]:
    from fmus.quanser import QuanserParameters, variables

    return _interface(variables(QuanserParameters()))


def _modes(model: Any) -> int:
    return model.n_modes if model is not None else 2


def _build_slfm(model: Any, fmi_version: int) -> Path:
    from fmus.build import ensure_builtin

    return ensure_builtin("SLFMPlant", _modes(model), fmi_version)


def _build_quanser(model: Any, fmi_version: int) -> Path:
    from fmus.build import ensure_builtin

    return ensure_builtin("QuanserRFL", 2, fmi_version)


@cache
def _compiled_variables(name: str) -> dict[str, Variable]:
    from fmus.compiled import variables

    return _interface(variables(name))


def _compiled(name: str) -> BuiltinFMU:
    """The compiled twin of a Python slave (fmus.compiled), named like its class."""
    from fmus.compiled import LAWS, fmu_values

    def build(model: Any, fmi_version: int) -> Any:
        from fmus.build import ensure_builtin

        return ensure_builtin(name, 2, fmi_version)

    def sampled(interval: float) -> Any:
        from fmus.build import ensure_sampled

        return ensure_sampled(name, interval)

    return BuiltinFMU(
        name=name,
        description=f"{LAWS[name].label} (the parameters of {LAWS[name].twin})",
        variables=lambda model: _compiled_variables(name),
        build=build,
        twin=LAWS[name].twin,
        derive=lambda params, step: fmu_values(name, params, step),
        sampled=sampled,
    )


def _classify(row: dict[str, str], scenario: Any) -> str | None:
    from fmus.uncertainty import classify_row

    return classify_row(row, scenario)


def register(registry: Registry) -> None:
    """Register SLFMPlant, QuanserRFL, the compiled controllers and the ``model:`` section."""
    registry.add_fmu(
        BuiltinFMU(
            name="SLFMPlant",
            description="the two-mode flexible link of the paper (any number of modes from model.modes)",
            variables=lambda model: _slfm_variables(_modes(model)),
            build=_build_slfm,
            start_values=lambda model: model.fmu_parameters() if model is not None else {},
        ),
        default=True,
    )
    registry.add_fmu(
        BuiltinFMU(
            name="QuanserRFL",
            description="the Quanser Rotary Flexible Link on the SRV02 servo (voltage input)",
            variables=lambda model: _quanser_variables(),
            build=_build_quanser,
        )
    )
    from fmus.compiled import LAWS

    for name in LAWS:
        registry.add_fmu(_compiled(name))
    registry.set_model(ModelSection(spec=MODEL_SPEC, resolve=resolve_model, summary=_summary))
    registry.add_classifier(_classify)
    registry.add_command(
        "build-fmu", PluginCommand("compile a built-in FMU (plant or controller) from C", _configure_build, _run_build)
    )


def _configure_build(parser: Any) -> None:
    from fmus.build import add_arguments

    add_arguments(parser)


def _run_build(args: Any) -> int:
    from fmus.build import run

    return run(args)

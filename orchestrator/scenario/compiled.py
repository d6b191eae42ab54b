"""The ``compiled: true`` switch (``--compiled``): Python slaves replaced by their compiled twins.

A built-in FMU that names a Python class as its twin (plugins.BuiltinFMU.twin) takes that class's
parameters. With ``compiled: true`` every Python slave whose ``class`` is such a twin becomes
``type: fmu, fmu: builtin:NAME`` with the same ``parameters``, ``initial`` and ``step_multiple``,
in the tree of each variant after its overrides and the command line's, before validation: swept
keys (``slaves.X.parameters.Y``), variants that replace a slave and a sweep's recheck then apply to
the compiled slave as they did to the Python one. A Python slave without a twin stays Python (the
run log says so, and the native engine then does not run).
"""

from __future__ import annotations

from dataclasses import dataclass, field

from orchestrator import plugins
from orchestrator.scenario.yaml_lines import LDict


@dataclass(frozen=True)
class Compilation:
    """What ``compiled: true`` did to one variant."""

    compiled: dict[str, str] = field(default_factory=dict)  # slave -> builtin:NAME
    kept: dict[str, str] = field(default_factory=dict)  # Python slave without a twin -> its class

    def describe(self) -> str:
        """One line for the run log."""
        parts = []
        if self.compiled:
            parts.append("compiled: " + ", ".join(f"{n} -> {ref}" for n, ref in self.compiled.items()))
        if self.kept:
            parts.append(
                "stays Python (no compiled twin): " + ", ".join(f"{n} ({cls})" for n, cls in self.kept.items())
            )
        return "; ".join(parts) or "compiled: nothing to compile (no Python slave)"


def twins() -> dict[str, str]:
    """``package.module:Class`` -> ``builtin:NAME`` for every built-in FMU that is a Python class's twin."""
    return {fmu.twin: f"builtin:{name}" for name, fmu in plugins.registry().fmus.items() if fmu.twin}


def compile_slaves(tree: LDict) -> Compilation:
    """Replace, in place, every Python slave of ``tree`` that has a compiled twin by the twin.

    A slave mapping that is not a plain Python slave (another type, a class that is not a string)
    is left as it is: validation reports what is wrong with it.
    """
    slaves = tree.get("slaves")
    if not isinstance(slaves, dict):
        return Compilation()
    known = twins()
    compiled: dict[str, str] = {}
    kept: dict[str, str] = {}
    for name, spec in slaves.items():
        if not isinstance(spec, dict) or spec.get("type") != "python" or not isinstance(spec.get("class"), str):
            continue
        cls = spec["class"].strip()
        ref = known.get(cls)
        if ref is None:
            kept[str(name)] = cls
            continue
        where = spec.where("class") if isinstance(spec, LDict) else None
        del spec["class"]
        spec["type"] = "fmu"
        spec["fmu"] = ref
        if isinstance(spec, LDict) and where is not None:
            spec.origins.pop("class", None)
            spec.origins["fmu"] = where
        compiled[str(name)] = ref
    return Compilation(compiled, kept)


def nothing_to_compile(kept: dict[str, str]) -> str:
    """The message for ``compiled: true`` on a scenario none of whose slaves has a compiled twin."""
    known = ", ".join(sorted(twins())) or "none (no plugin registers a compiled twin)"
    if not kept:
        return f"nothing to compile: this scenario has no Python slave (Python classes with a compiled twin: {known})"
    slaves = ", ".join(f"{n} ({cls})" for n, cls in kept.items())
    return f"nothing to compile: no Python slave has a compiled twin ({slaves}); the classes that have one: {known}"

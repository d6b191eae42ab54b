"""``system: {ssp: FILE}`` or ``{osp: FILE}``: a system from an SSP file or an OSP system structure
merged into a scenario before it is checked.

The SSP's components are the base of ``slaves`` (the scenario's keys merge over them, so a scenario
can override a component's parameters), its default experiment the base of ``time``, and its
connections come before the scenario's. A scenario connection to or from ``ROOT.connector`` (ROOT:
the SSP's root system) is rewritten to the component variables that connector reaches, with the
transformations composed.
"""

from __future__ import annotations

import copy
from pathlib import Path
from typing import TYPE_CHECKING, Any

from orchestrator.errors import InputError, clip
from orchestrator.scenario.schema import Ctx, did_you_mean
from orchestrator.scenario.yaml_lines import LDict, LList, merge

if TYPE_CHECKING:
    from orchestrator.scenario.ssp_import import Imported

# (resolved path, mtime in ns, size, parameter sets chosen, FMUs chosen)
_Key = tuple[str, int, int, tuple[tuple[str, str], ...], tuple[tuple[str, str], ...]]
_CACHE: dict[_Key, Imported] = {}


def _imported(path: Path, sets: dict[str, str], fmus: dict[str, str], kind: str = "ssp") -> Imported:
    """read_system (or read_osp) once per file version and choice of parameter sets and FMUs in this process."""
    from orchestrator.scenario.osp_import import read_osp
    from orchestrator.scenario.ssp_import import read_system

    st = path.stat()
    key: _Key = (
        str(path.resolve()),
        st.st_mtime_ns,
        st.st_size,
        tuple(sorted(sets.items())),
        tuple(sorted(fmus.items())),
    )
    if key not in _CACHE:
        _CACHE[key] = read_osp(path) if kind == "osp" else read_system(path, sets, fmus)
    return _CACHE[key]


def _merged(base: LDict, top: Any) -> Any:
    return merge(base, top) if isinstance(top, LDict) else base if top is None else top


def expand_system(tree: LDict, file: Path, ctx: Ctx) -> bool:
    """Merge the SSP's slaves, connections and time into ``tree``; False after recording a problem
    in ``ctx`` that leaves nothing worth checking further."""
    from orchestrator.scenario.ssp_import import SSPFileError

    spec = tree.get("system")
    if not isinstance(spec, dict):
        return True  # the schema check says what is wrong with it
    kinds = [k for k in ("ssp", "osp") if k in spec]
    if len(kinds) != 1:
        ctx.add(
            tree.where("system"),
            "system",
            "expected one of ssp (an .ssp or .ssd file) or osp (an OSP system structure)",
        )
        return False
    kind = kinds[0]
    if not isinstance(spec[kind], str):
        return True
    origin = spec.where(kind) if isinstance(spec, LDict) else tree.where("system")
    path = (file.parent / spec[kind]).resolve()
    sets, fmus = spec.get("parameter_sets") or {}, dict(spec.get("fmus") or {})
    if not all(isinstance(m, dict) and all(isinstance(v, str) for v in m.values()) for m in (sets, fmus)):
        return True
    if kind == "osp" and (sets or fmus):
        ctx.add(origin, "system", "parameter_sets and fmus apply to SSP files, not to an OSP system structure")
        return False
    for name, ref in fmus.items():  # as a scenario's own fmu: a path relative to the scenario file
        if not ref.startswith("builtin:"):
            fmus[name] = str((file.parent / ref).resolve())
    try:
        if not path.is_file():
            expected = "an .ssp package or a .ssd file" if kind == "ssp" else "an OspSystemStructure.xml"
            raise InputError(f"{clip(spec[kind], 80)}: no such file (expected {expected})")
        system = _imported(path, dict(sets), fmus, kind)
    except SSPFileError as exc:
        ctx.add((exc.file, exc.line), "", exc.message)
        return False
    except (InputError, OSError) as exc:
        ctx.add(origin, f"system.{kind}", str(exc))
        return False
    own = tree.get("slaves")
    if isinstance(own, dict) and system.root in own:
        ctx.add(
            tree.where("slaves"), f"slaves.{system.root}", "is also the name of the SSP's root system: rename the slave"
        )
    # copies: the import is cached for the process, and each variant's tree is its own to change
    tree["slaves"] = _merged(copy.deepcopy(system.slaves), own)
    tree["time"] = _merged(copy.deepcopy(system.time), tree.get("time"))
    if system.algorithm is not None and "algorithm" not in tree:
        tree["algorithm"] = system.algorithm
        tree.origins["algorithm"] = origin
    if isinstance(tree["time"], dict) and "step" not in tree["time"]:
        why = (
            "the SSP file's DefaultExperiment gives no communication step (none of the step annotations of "
            "slfm, OMSimulator or OSP)"
            if kind == "ssp"
            else "the OSP system structure has no BaseStepSize"
        )
        ctx.add(origin, "time.step", f"is required: {why}; add time.step to the scenario (or --set time.step=...)")
    if kind == "osp" and isinstance(tree["time"], dict) and "stop" not in tree["time"]:
        ctx.add(
            origin,
            "time.stop",
            "is required: an OSP system structure has no stop time; add time.stop to the scenario "
            "(or --set time.stop=...)",
        )
    connections = LList(copy.deepcopy(list(system.connections)))
    connections.origins = list(system.connections.origins)
    connections.origin = tree.where("connections")
    items = tree.get("connections") or []
    if not isinstance(items, list):
        return True
    for i, item in enumerate(items):
        where = items.where(i) if isinstance(items, LList) else origin
        for rewritten in _rewrite(item, system, ctx, where, f"connections[{i}]"):
            connections.append(rewritten)
            connections.origins.append(where)
    tree["connections"] = connections
    tree.origins["connections"] = connections.origin
    return True


def _ends(item: Any) -> tuple[str, str, dict] | None:
    if isinstance(item, str) and item.count("->") == 1:
        src, dst = (part.strip() for part in item.split("->"))
        return src, dst, {}
    if isinstance(item, dict) and isinstance(item.get("from"), str) and isinstance(item.get("to"), str):
        return item["from"], item["to"], {k: v for k, v in item.items() if k not in ("from", "to")}
    return None


def _reached(ctx: Ctx, where: Any, key: str, end: str, kind: str, known: dict) -> Any:
    """What the root connector named by ``end`` reaches (None after recording that it does not exist)."""
    name = end.split(".", 1)[1]
    if known.get(name):
        return known[name]
    what = (
        "output connector {!r} fed by a component"
        if kind == "output"
        else "input connector {!r} that reaches a component"
    )
    ctx.add(where, key, f"{end}: the SSP's root system has no {what.format(name)}" + did_you_mean(name, list(known)))
    return None


def _rewrite(item: Any, system: Any, ctx: Ctx, where: Any, key: str) -> list[Any]:
    """``item`` with ROOT.connector ends replaced (several items when an input fans out)."""
    ends = _ends(item)
    prefix = f"{system.root}."
    if ends is None or not (ends[0].startswith(prefix) or ends[1].startswith(prefix)):
        return [item]
    src, dst, options = ends
    gain, offset = float(options.get("gain", 1.0)), float(options.get("offset", 0.0))
    if src.startswith(prefix):
        found = _reached(ctx, where, key, src, "output", system.outputs)
        if found is None:
            return []
        slave, var, g, o = found
        src, gain, offset = f"{slave}.{var}", gain * g, gain * o + offset
    targets = [(dst, 1.0, 0.0)]
    if dst.startswith(prefix):
        found = _reached(ctx, where, key, dst, "input", system.inputs)
        if found is None:
            return []
        targets = [(f"{slave}.{var}", g, o) for slave, var, g, o in found]
    out = []
    for target, g, o in targets:
        entry = LDict({**options, "from": src, "to": target, "gain": g * gain, "offset": g * offset + o})
        entry.origin = where
        entry.origins = {k: where for k in entry}
        out.append(entry)
    return out

"""Every number README.md and docs/ publish from a run, re-made by its command and checked.

The registry (``scripts/claims.yaml``) names the commands (``slfm run`` or ``slfm sweep`` of a
scenario, fast or slow) and the claims: a line of a document with ``{}`` where the numbers go, and
for each number where it comes from (a key of metrics.json, a column of one row of sweep.csv or the
minimum, maximum, median, mean, sum or count of a column over the rows that match, runs chosen also by
why they did not settle; a key of summary.json, the minimum or maximum of a recorded signal or its
largest difference from another run's, the difference or ratio of two of these, or the minimum,
maximum, mean or sum of several) and the precision it is printed with.
``--check`` runs the commands and fails on any line of a document that does not hold the re-made
numbers as printed; ``--write`` rewrites those lines.

    python scripts/claims.py --check [--fast] [--runs DIR] [--only NAME]
    python scripts/claims.py --write [--fast] [--runs DIR]

A script command (``script:``) is given ``--out DIR`` and its ``args:``.

``--runs DIR`` keeps the commands' output folders there (default: a fresh temporary folder), so a
second call re-uses finished runs (``slfm sweep`` resumes; a run's metrics.json is read again).
Exit codes: 0 every claim reproduces, 1 some do not (each named with what the document says and
what the command gave), 2 the registry or a document is wrong.
"""

from __future__ import annotations

import argparse
import csv
import json
import math
import re
import subprocess
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import yaml

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from orchestrator.studies.sweep import failure_classes  # noqa: E402

REGISTRY = ROOT / "scripts" / "claims.yaml"
NUMBER = r"[-−+]?(?:\d+(?:\.\d*)?|\.\d+)(?:e[-+]?\d+)?"
MAX_CLAIMS = 10_000
"""A registry with more claims than this is refused (a bounded input)."""


class ClaimsError(ValueError):
    """The registry, a document or a command's output is not what a claim needs."""


@dataclass(frozen=True)
class Command:
    """One slfm command whose output claims read."""

    name: str
    kind: str  # "run", "sweep" or "script" (a Python script taking --out DIR)
    scenario: str
    variant: str | None
    sets: tuple[str, ...]
    slow: bool
    output: str | None  # the file whose presence means a run or script is done (a sweep resumes itself)
    args: tuple[str, ...] = ()  # a script's further arguments
    plots: bool = False  # a sweep's figures and their tables (scaling.csv, fixed_time.csv) too

    def argv(self, out: Path) -> list[str]:
        if self.kind == "script":
            return [sys.executable, self.scenario, "--out", str(out), *self.args]
        args = [sys.executable, "-m", "orchestrator", self.kind, self.scenario, "--out", str(out)]
        if not self.plots:
            args.append("--no-plots")
        if self.kind == "run":
            args.append("--quiet")
        if self.variant:
            args += ["--variant", self.variant]
        for s in self.sets:
            args += ["--set", s]
        if self.kind == "sweep":
            args += ["--workers", "1"]
        return args

    def shown(self) -> str:
        if self.kind == "script":
            return " ".join(["python", self.scenario, *self.args])
        parts = [f"slfm {self.kind} {self.scenario}"]
        if self.variant:
            parts.append(f"--variant {self.variant}")
        parts += [f"--set {s}" for s in self.sets]
        return " ".join(parts)


def _fail(where: str, what: str) -> ClaimsError:
    return ClaimsError(f"{REGISTRY.relative_to(ROOT)}: {where}: {what}")


def load_registry(path: Path = REGISTRY) -> tuple[dict[str, Command], list[dict[str, Any]]]:
    """The commands and claims of the registry, checked for shape.

    Raises
    ------
    ClaimsError
        A missing or unknown key, a claim naming no command, more ``{}`` than values.
    """
    try:
        data = yaml.safe_load(path.read_text(encoding="utf-8"))
    except (OSError, yaml.YAMLError) as exc:
        raise ClaimsError(f"{path}: cannot read the registry: {exc}") from None
    if not isinstance(data, dict) or set(data) != {"commands", "claims"}:
        raise _fail("top level", "expected exactly the keys commands and claims")
    commands: dict[str, Command] = {}
    for name, spec in data["commands"].items():
        kinds = [k for k in ("run", "sweep", "script") if k in spec]
        if len(kinds) != 1 or spec.get("speed") not in ("fast", "slow"):
            raise _fail(
                f"commands.{name}", "expected one of run:, sweep: (a scenario) or script: and speed: fast or slow"
            )
        kind = kinds[0]
        output = {"run": "metrics.json", "sweep": None}.get(kind, spec.get("output"))
        commands[name] = Command(
            name,
            kind,
            spec[kind],
            spec.get("variant"),
            tuple(spec.get("set") or ()),
            spec["speed"] == "slow",
            output,
            tuple(str(a) for a in spec.get("args") or ()),
            bool(spec.get("plots")),
        )
    claims = data["claims"]
    if not isinstance(claims, list) or len(claims) > MAX_CLAIMS:
        raise _fail("claims", f"expected a list of at most {MAX_CLAIMS} claims")
    for i, claim in enumerate(claims):
        where = f"claims[{i}]"
        for key in ("doc", "text", "values"):
            if key not in claim:
                raise _fail(where, f"{key}: is required")
        if claim["text"].count("{}") != len(claim["values"]):
            raise _fail(where, f"{claim['text'].count('{}')} places {{}} in text but {len(claim['values'])} values")
        for j, value in enumerate(claim["values"]):
            for part in (value, value.get("minus") or {}, value.get("divide") or {}, *(value.get("of") or [])):
                source = part.get("from", value.get("from"))
                if source not in commands:
                    raise _fail(f"{where}.values[{j}]", f"from: expected one of {', '.join(commands)}, found {source}")
            if "against" in value and value["against"] not in commands:
                found = value["against"]
                raise _fail(f"{where}.values[{j}]", f"against: expected one of {', '.join(commands)}, found {found}")
    return commands, claims


def claim_speed(claim: dict[str, Any], commands: dict[str, Command]) -> bool:
    """True when a claim needs a slow command."""
    return any(commands[n].slow for n in _sources(claim))


def _sources(claim: dict[str, Any]) -> set[str]:
    """Every command a claim reads, its values' and their minus:, divide: and of: parts'."""
    names = set()
    for v in claim["values"]:
        names.add(v["from"])
        names |= {v[k].get("from", v["from"]) for k in ("minus", "divide") if k in v}
        names |= {part.get("from", v["from"]) for part in v.get("of") or []}
        names |= {v["against"]} if "against" in v else set()
    return names


def run_command(cmd: Command, out: Path) -> None:
    """Runs one command into ``out`` (a sweep resumes there; a finished run is re-used)."""
    if cmd.output and (out / cmd.output).exists():
        return
    print(f"  {cmd.name}: {cmd.shown()}", flush=True)
    done = subprocess.run(cmd.argv(out), cwd=ROOT, capture_output=True, text=True, check=False)
    if done.returncode != 0:
        tail = (done.stderr or done.stdout).strip().splitlines()[-5:]
        raise ClaimsError(f"{cmd.shown()} exited {done.returncode}: " + " | ".join(tail))


def _number(text: Any) -> float:
    try:
        return float(text) if text not in (None, "") else math.nan
    except (TypeError, ValueError):
        return math.nan


def _rows(
    out: Path, where: dict[str, Any], cache: dict[Path, list[dict[str, str]]], name: str = "sweep.csv"
) -> list[dict[str, str]]:
    path = out / name
    if path not in cache:
        with path.open(newline="", encoding="utf-8") as f:
            table = list(csv.DictReader(f))
        # one row per run (the last, should a table hold a run twice); a figure's table has no runs
        cache[path] = list({r.get("run"): r for r in table}.values()) if name == "sweep.csv" else table
    rows = cache[path]
    if "class" in where and name == "sweep.csv":  # why a run did not settle, as summary.json counts it
        classes = cache.setdefault(("classes", out), failure_classes(out, ROOT))
        rows = [r for r in rows if classes.get(r.get("run", "")) == where["class"]]
    for key, want in where.items():
        if key == "class":
            continue
        if isinstance(want, dict):  # a range: {min: A, max: B}, either bound optional
            lo, hi = want.get("min", -math.inf), want.get("max", math.inf)
            rows = [r for r in rows if lo * (1 - 1e-9) <= _number(r.get(key)) <= hi * (1 + 1e-9)]
        elif isinstance(want, (int, float)) and not isinstance(want, bool):
            rows = [r for r in rows if math.isclose(_number(r.get(key)), float(want), rel_tol=1e-9)]
        else:
            rows = [r for r in rows if r.get(key) == str(want)]
    return rows


WHERE_KEYS = ("key", "column", "signal")
COMBINE = {"min": np.min, "max": np.max, "mean": np.mean, "sum": np.sum}
"""How ``of:`` combines its parts (a NaN part makes the result NaN: a number that is not there)."""


def _part(spec: dict[str, Any], part: dict[str, Any]) -> dict[str, Any]:
    """A minus: or divide: part, completed from its value: the same command, and the same place
    (key, or column with reduce, or signal with reduce and time) unless it names its own."""
    base = {"from": spec["from"]}
    if not any(k in part for k in WHERE_KEYS):
        base.update({k: spec[k] for k in (*WHERE_KEYS, "file", "reduce", "time") if k in spec})
    return {**base, **part}


def _signal(out: Path, signal: str, cache: dict[Any, Any]) -> tuple[np.ndarray, np.ndarray]:
    """A recorded signal of a one-variant run and its times (results.csv, read once)."""
    key = ("results", out)
    if key not in cache:
        cache[key] = np.genfromtxt(out / "results.csv", delimiter=",", names=True)
    table, column = cache[key], signal.replace(".", "")
    if column not in (table.dtype.names or ()):
        raise ClaimsError(f"{out / 'results.csv'}: no recorded signal {signal!r}")
    return table[column], table["time"]


def measure(spec: dict[str, Any], outs: dict[str, Path], cache: dict[Path, Any]) -> float:
    """The number one value of a claim names, from its command's output folder."""
    out = outs[spec["from"]]
    if "of" in spec:  # several numbers (a row's decade costs, say) combined by min, max, mean or sum
        base = {k: spec[k] for k in ("from", "file") if k in spec}  # a part names its place; command and file default
        combine = spec.get("combine")
        if combine not in COMBINE or not isinstance(spec["of"], list) or not spec["of"]:
            raise ClaimsError(f"of: expected a list of parts and combine: {', '.join(COMBINE)}, found {combine!r}")
        parts = [measure({**base, **part}, outs, cache) for part in spec["of"]]
        value = float(COMBINE[combine](parts))
    elif "key" in spec:  # dotted path in metrics.json (of a run) or summary.json (of a sweep)
        name = spec.get("file", "metrics.json")
        data = cache.setdefault(out / name, json.loads((out / name).read_text(encoding="utf-8")))
        path = spec["key"] if isinstance(spec["key"], list) else spec["key"].split(".")
        for part in path:  # a dotted key, or a list of keys for names that hold dots; a number indexes a list
            if isinstance(data, list) and str(part).isdigit() and int(part) < len(data):
                data = data[int(part)]
                continue
            if not isinstance(data, dict) or part not in data:
                if "default" in spec:  # a count the summary leaves out when it is zero (a failure class)
                    data = spec["default"]
                    break
                raise ClaimsError(f"{out / name}: no key {spec['key']!r} (stops at {part!r})")
            data = data[part]
        value = _number(data)
    elif "column" in spec:
        rows = _rows(out, spec.get("where") or {}, cache, spec.get("file", "sweep.csv"))
        reduce = spec.get("reduce")
        cells = [_number(r.get(spec["column"])) for r in rows]
        if reduce == "count":
            value = float(sum(1 for c in cells if math.isfinite(c)))
        elif reduce in ("min", "max", "median", "mean", "sum"):
            finite = [c for c in cells if math.isfinite(c)]
            value = float(getattr(np, reduce)(finite)) if finite else math.nan
        elif len(rows) != 1:
            raise ClaimsError(
                f"{out / spec.get('file', 'sweep.csv')}: {len(rows)} rows match {spec.get('where')}, expected one"
            )
        else:
            value = cells[0]
    elif "signal" in spec:  # a recorded signal of a one-variant run: min, max, its value at or largest |y| from a time
        y, t = _signal(out, spec["signal"], cache)
        reduce = spec["reduce"]
        if reduce == "max_abs_diff":  # the largest difference from the same signal of another run, point by point
            if spec.get("against") not in outs:
                raise ClaimsError(f"reduce: max_abs_diff needs against: a command, found {spec.get('against')!r}")
            other, t_other = _signal(outs[spec["against"]], spec["signal"], cache)
            if t.shape != t_other.shape or not np.array_equal(t, t_other):
                raise ClaimsError(f"{spec['signal']}: the runs of {spec['from']} and {spec['against']} differ in time")
            value = float(np.max(np.abs(y - other)))
        elif reduce in ("min", "max"):
            value = float(getattr(np, reduce)(y))
        elif reduce == "at":  # the sample at (the first at or after) time
            value = float(y[np.searchsorted(t, spec["time"] - 1e-12)])
        elif reduce == "max_abs_from":  # the largest |y| from time on
            value = float(np.max(np.abs(y[t >= spec["time"] - 1e-12])))
        else:
            raise ClaimsError(f"reduce: expected min, max, at, max_abs_from or max_abs_diff, found {reduce!r}")
    else:
        raise ClaimsError(f"a value needs key:, column:, signal: or of:, found {sorted(spec)}")
    if "minus" in spec:
        value -= measure(_part(spec, spec["minus"]), outs, cache)
    if "divide" in spec:
        value /= measure(_part(spec, spec["divide"]), outs, cache)
    if spec.get("log10"):
        value = math.log10(value) if value > 0.0 else math.nan
    value *= spec.get("scale", 1.0)
    if "percent_of" in spec:  # the relative difference to a printed reference (the paper's), in percent
        value = 100.0 * (value / spec["percent_of"] - 1.0)
    if spec.get("abs"):  # a size, last: of a relative difference in percent too
        value = abs(value)
    return value


def render(value: float, spec: dict[str, Any]) -> str:
    """``value`` as the documents print it: ``format`` (a Python format spec), exponents without
    zeros or plus (1.2e-5, 3.16e4), ``nan`` (default 'NaN') for a missing value, '< B' below
    ``below: B`` (rounding noise), U+2212 for a negative number's sign when ``minus_sign: unicode``."""
    if not math.isfinite(value):
        return spec.get("nan", "NaN")
    if "below" in spec and abs(value) < spec["below"]:  # rounding noise: printed as a bound, not a value
        return "< " + render(spec["below"], {"format": "g"})
    text = format(value, spec.get("format", ".3g"))
    text = re.sub(r"e([-+])0*(\d)", lambda m: "e" + ("-" if m.group(1) == "-" else "") + m.group(2), text)
    if spec.get("minus_sign") == "unicode" and text.startswith("-"):  # the sign, not an exponent's
        text = "−" + text[1:]
    return text


def _pattern(text: str) -> re.Pattern[str]:
    pieces = [re.escape(p) for p in text.split("{}")]
    return re.compile(f"(<? ?{NUMBER}|NaN|—)".join(pieces))


def check(args: argparse.Namespace) -> int:
    commands, claims = load_registry()
    chosen = [c for c in claims if not (args.fast and claim_speed(c, commands))]
    if args.only:
        chosen = [c for c in chosen if _sources(c) <= set(args.only.split(","))]
    needed = {name for c in chosen for name in _sources(c)}
    runs = Path(args.runs) if args.runs else Path(tempfile.mkdtemp(prefix="slfm-claims-"))
    outs = {name: runs / name for name in needed}
    for name in sorted(needed, key=lambda n: (commands[n].slow, n)):
        run_command(commands[name], outs[name])
    cache: dict[Any, Any] = {}
    docs: dict[str, str] = {}
    bad, n_fast, n_slow, n_numbers = [], 0, 0, 0
    for claim in chosen:
        doc = claim["doc"]
        if doc not in docs:
            docs[doc] = (ROOT / doc).read_text(encoding="utf-8")
        values = [render(measure(v, outs, cache), v) for v in claim["values"]]
        expected = claim["text"].format(*values)
        n_numbers += len(values)
        n_slow += claim_speed(claim, commands)
        n_fast += not claim_speed(claim, commands)
        if expected in docs[doc]:
            continue
        found = _pattern(claim["text"]).search(docs[doc])
        if args.write and found:
            docs[doc] = docs[doc][: found.start()] + expected + docs[doc][found.end() :]
            continue
        bad.append((doc, found.group(0) if found else None, expected))
    if args.write:
        for doc, text in docs.items():
            (ROOT / doc).write_text(text, encoding="utf-8")
    for doc, found, expected in bad:
        print(f"{doc}: the command gives\n    {expected}\n  the document has\n    {found or '(no such line)'}")
    print(
        f"checked {len(chosen)} claims ({n_fast} fast, {n_slow} slow; {n_numbers} numbers) from "
        f"{len(needed)} commands: {len(chosen) - len(bad)} reproduce, {len(bad)} do not"
        + (f"; outputs in {runs}" if not args.runs else "")
    )
    return 1 if bad else 0


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    mode = parser.add_mutually_exclusive_group(required=True)
    mode.add_argument("--check", action="store_true", help="re-run the commands and compare the documents")
    mode.add_argument("--write", action="store_true", help="re-run the commands and rewrite the documents")
    parser.add_argument("--fast", action="store_true", help="only the claims whose commands are fast")
    parser.add_argument("--runs", help="keep (and re-use) the commands' output folders here")
    parser.add_argument("--only", help="only the claims that read these commands alone (names, comma-separated)")
    args = parser.parse_args(argv)
    try:
        return check(args)
    except (ClaimsError, OSError) as exc:
        print(f"claims: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())

"""The ``slfm`` command.

Exit codes: 0 success, 1 a run failed (or an output or cache could not be written), 2 bad input
(scenario, options, files, a missing compiler), 130 interrupted (results up to that point are kept).
Scenarios are named by a path or, when no such file exists, by the name of a bundled scenario.
"""

from __future__ import annotations

import argparse
import faulthandler
import os
import re
import sys
import traceback
from collections.abc import Callable, Sequence
from datetime import datetime
from importlib import metadata
from pathlib import Path
from typing import TYPE_CHECKING, TypeVar

from orchestrator import files
from orchestrator.errors import InputError, SlfmError, WriteError, shown
from orchestrator.files import reason as files_reason

if TYPE_CHECKING:  # the commands import what they need when they run: `slfm --help` stays quick
    from orchestrator.engine.graph import Connection
    from orchestrator.scenario.model import Scenario

EXIT_OK, EXIT_FAILED, EXIT_BAD_INPUT, EXIT_INTERRUPTED = 0, 1, 2, 130

# The matrices here are 4 by 4 at most: OpenBLAS's threads only spin, after each call, on the core
# that the CSV sink and the sweep's other worker need (NumPy and SciPy read this when imported).
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")


def version() -> str:
    """The installed distribution's version (``unknown`` when run from a checkout without installing)."""
    try:
        return metadata.version("slfm-cosim")
    except metadata.PackageNotFoundError:
        return "unknown"


def positive_int(text: str) -> int:
    """An argparse type: an integer >= 1 (argparse reports anything else with the option's name).

    Parameters
    ----------
    text : str
        The option's value as given.

    Returns
    -------
    int
    """
    try:
        value = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected an integer >= 1, found {shown(text)}") from None
    if value < 1:
        raise argparse.ArgumentTypeError(f"expected an integer >= 1, found {value}")
    return value


def scenario_path(text: str | None) -> Path:
    """The file a scenario argument names: a path, a bundled scenario's name, or (None) the default."""
    from orchestrator import plugins
    from orchestrator.scenario.bundled import resolve

    if text is not None and not text.strip():
        raise InputError("expected a scenario file or the name of a bundled scenario, found an empty argument")
    if text is None:
        default = plugins.registry().default_scenario
        if default is None:
            raise InputError("no scenario given and no installed plugin names a default one")
        text = default
    return resolve(text)


def _load(args: argparse.Namespace, order: bool = True) -> list[Scenario]:
    from orchestrator.scenario.files import load_scenario

    import_code = not getattr(args, "no_import", False)
    scenario = scenario_path(args.scenario)
    return load_scenario(scenario, _sets(args), getattr(args, "variant", None), import_code, order)


COMPILED_SET = "compiled=true"


def _sets(args: argparse.Namespace) -> list[str]:
    """The --set overrides, with ``--compiled`` as ``compiled=true`` (applied before the others: an
    explicit ``--set compiled=false`` has the last word)."""
    return [*([COMPILED_SET] if getattr(args, "compiled", False) else []), *(args.set or [])]


def _make_out(out: Path, command: str) -> bool:
    """Create the results folder; False after saying why a path given by mistake cannot be one.

    Raises
    ------
    WriteError
        The folder cannot be created (no permission, a read-only file system, a full disk).
    """
    try:
        out.mkdir(parents=True, exist_ok=True)
    except (FileExistsError, NotADirectoryError):
        print(f"slfm {command}: --out {out}: exists and is not a folder (or is under a file)", file=sys.stderr)
        return False
    except OSError as exc:
        raise WriteError(out, files_reason(exc)) from None
    return True


def _fmt(value: object) -> str:
    if isinstance(value, float):
        return f"{value:.4g}"
    return "-" if value is None else str(value)


def cmd_run(args: argparse.Namespace) -> int:
    from orchestrator.run.runner import run_scenarios

    scenarios = _load(args)
    stamp = datetime.now().strftime("%Y%m%d-%H%M%S")
    out = Path(args.out) if args.out else Path(scenarios[0].output or "runs") / f"{scenarios[0].name}-{stamp}"
    if not _make_out(out, "run"):
        return EXIT_BAD_INPUT
    results = run_scenarios(scenarios, out, progress=not args.quiet, plots=not args.no_plots)
    print(f"results in {out}")
    judged_by = (scenarios[0].metrics or {}).get("settled_by")
    for r in results:
        m = r.metrics.get(judged_by or "", {})
        line = f"  {r.variant:<14} {r.status:<11} {r.ticks} steps in {r.wall_time:.2f} s"
        if m:
            line += (
                f"  {judged_by}: settling {_fmt(m['settling_time'])} s, overshoot {_fmt(m['overshoot_pct'])} %,"
                f" ISE {_fmt(m['ise'])}, IAE {_fmt(m['iae'])}, ITSE {_fmt(m['itse'])}, ITAE {_fmt(m['itae'])}"
            )
        print(line)
        if r.note:
            print(f"    {r.note}")
        if r.error:
            print(f"    {r.error}", file=sys.stderr)
    if any(r.status == "interrupted" for r in results):
        return EXIT_INTERRUPTED
    return EXIT_FAILED if any(r.status not in ("completed", "terminated") for r in results) else EXIT_OK


def cmd_validate(args: argparse.Namespace) -> int:
    scenarios = _load(args)
    names = ", ".join(s.variant for s in scenarios)
    print(f"{scenarios[0].file}: valid ({len(scenarios)} variant{'s' if len(scenarios) > 1 else ''}: {names})")
    if args.no_import:
        python = sorted({n for n, v in scenarios[0].tree.get("slaves", {}).items() if v.get("type") == "python"})
        if python:
            print(
                f"  without importing: the classes of {', '.join(python)} were checked by their form only, "
                "not their parameters or the connections and records that name them"
            )
    return EXIT_OK


def _connection_note(scn: Scenario, c: Connection, as_jacobi: list[str]) -> str:
    src = scn.slaves[c.src].variables[c.src_var]
    extra = []
    if c.gain != 1.0 or c.offset != 0.0:
        extra.append(f"x {c.gain:g} + {c.offset:g}")
    if c.delayed:
        extra.append(f"delayed one step, initial {c.initial:g}")
    elif str(c) in as_jacobi:
        extra.append("one step late (Jacobi: a loop of outputs that declare no dependencies)")
    elif scn.algorithm == "jacobi" and src.feedthrough:
        extra.append("one step late (Jacobi, feedthrough source)")
    elif src.feedthrough:
        extra.append("same step (feedthrough)")
    else:
        extra.append("same step (source has no feedthrough)")
    return "; ".join(extra)


def cmd_info(args: argparse.Namespace) -> int:
    from orchestrator.engine.master import exchange_plan

    if args.scenario and Path(args.scenario).suffix.lower() == ".fmu":
        from orchestrator.slaves.fmu.info import fmu_summary

        print(fmu_summary(args.scenario))
        return EXIT_OK
    for scn in _load(args):
        # From the declared variables alone: nothing is instantiated or compiled.
        plan = exchange_plan(
            {n: c.variables for n, c in scn.slaves.items()},
            scn.connections,
            scn.h,
            {n: c.step_multiple for n, c in scn.slaves.items()},
            scn.algorithm,
            scn.record,
        )
        print(f"{scn.name} [{scn.variant}]: t = {scn.t0:g} .. {scn.stop:g} s, h = {scn.h:g} s, {scn.n_steps} steps")
        if scn.model_summary is not None:
            source, parameters = scn.model_summary
            print(f"  plant parameters ({source}):")
            print("    " + ", ".join(f"{k} = {v:.6g}" for k, v in parameters.items()))
        print(f"  algorithm: {plan['algorithm']}")
        boxed = [f"{n} (timeout {c.sandbox_timeout:g} s)" for n, c in scn.slaves.items() if c.sandbox_timeout]
        if boxed:
            print(f"  in a sandbox (a child process each): {', '.join(boxed)}")
        if plan["read_first"]:
            print(f"  read first at each step (outputs without direct feedthrough): {', '.join(plan['read_first'])}")
        print(f"  evaluation order: {' -> '.join(plan['evaluation_order'])}")
        for name, m in plan["step_multiples"].items():
            print(f"  {name} steps every {m} communication steps ({m * scn.h:g} s)")
        print("  connections:")
        for c in scn.connections:
            print(f"    {c}   [{_connection_note(scn, c, plan['as_jacobi'])}]")
        print(f"  delayed signals: {', '.join(plan['delayed']) or 'none'}")
        print(f"  recorded: {len(scn.record)} signals every {scn.decimation} step(s)")
    return EXIT_OK


def cmd_sweep(args: argparse.Namespace) -> int:
    from orchestrator.studies.sweep import run_sweep

    path = scenario_path(args.scenario)
    if args.scheduler is not None:
        check_scheduler(args.scheduler)
    sets = _sets(args)
    compiled = "-compiled" if COMPILED_SET in sets else ""  # another sweep: its own default folder
    out = Path(args.out) if args.out else Path("runs") / f"{path.stem}{compiled}-sweep"
    if not _make_out(out, "sweep"):
        return EXIT_BAD_INPUT
    summary = run_sweep(
        path, out, sets, args.workers, args.scheduler, args.dask_local, progress=True, plots=not args.no_plots
    )
    print(
        f"sweep in {out}: {summary['runs']} runs, {summary['done_now']} run now, {summary['skipped']} already done, "
        f"{summary['failed_now']} failed, {summary['wall_time_s']:.1f} s ({summary['runs_per_s']:.2f} runs/s)"
    )
    from orchestrator.studies.summary import summary_lines

    if summary["rechecked"]:
        print(f"  {summary['rechecked']} runs that did not settle were run again with sweep.recheck")
    for line in summary_lines(summary["summary"]):
        print(line)
    if summary["invalid"] == summary["runs"]:
        print(f"slfm sweep: every run is invalid (their errors are in {out / 'sweep.csv'})", file=sys.stderr)
        return EXIT_BAD_INPUT
    if summary["invalid"] + summary["failed"] == summary["runs"]:
        print(f"slfm sweep: every run failed (their errors are in {out / 'sweep.csv'})", file=sys.stderr)
        return EXIT_FAILED
    return EXIT_OK


_SCHEDULER = re.compile(r"^(?:(tcp|tls|ucx|inproc)://)?([A-Za-z0-9_.\-]+|\[[0-9A-Fa-f:]+\]):(\d{1,5})$")


def check_scheduler(text: str) -> None:
    """Refuse a ``--scheduler`` that is not ``[tcp://]HOST:PORT`` before anything runs.

    Raises
    ------
    InputError
    """
    match = _SCHEDULER.match(text)
    if not match or not 0 < int(match.group(3)) < 65536:
        raise InputError(f"--scheduler: expected tcp://HOST:PORT (a Dask scheduler's address), found {shown(text)}")


def cmd_export_ssp(args: argparse.Namespace) -> int:
    from orchestrator.interop.ssp_export import export_ssp

    scenarios = _load(args, order=False)  # SSP carries no algorithm: a loop is the importer's to solve
    out = Path(args.out) if args.out else Path(f"{scenarios[0].name}.ssp")
    if out.is_dir():
        print(f"slfm export-ssp: --out {out}: is a folder, expected an .ssp file name", file=sys.stderr)
        return EXIT_BAD_INPUT
    try:
        path = export_ssp(scenarios[0], out, ports=not args.components_only)
    except OSError as exc:  # a file where a folder should be, no permission, disk full
        if isinstance(exc, SlfmError):
            raise
        print(f"slfm export-ssp: --out {out}: cannot write the package: {exc.strerror or exc}", file=sys.stderr)
        return EXIT_BAD_INPUT
    print(f"{path} (variant {scenarios[0].variant}; parameter set {scenarios[0].name}.{scenarios[0].variant})")
    return EXIT_OK


def cmd_scenarios(args: argparse.Namespace) -> int:
    from orchestrator.scenario.bundled import bundled, copy_to, description

    if args.copy:
        try:
            written = copy_to(Path(args.copy))
        except OSError as exc:
            raise WriteError(args.copy, exc.strerror or str(exc)) from None
        print(f"{len(written)} files written to {args.copy}")
        return EXIT_OK
    found = bundled()
    width = max((len(n) for n in found), default=0)
    for name, path in found.items():
        print(f"{name:<{width}}  {description(path)}")
    return EXIT_OK


def cmd_schema(args: argparse.Namespace) -> int:
    import json

    from orchestrator.scenario.reference import json_schema, markdown

    text = markdown() if args.markdown else json.dumps(json_schema(), indent=2) + "\n"
    if args.out:
        files.write_atomic(Path(args.out), text)
        print(args.out)
    else:
        sys.stdout.write(text)
    return EXIT_OK


def cmd_bench(args: argparse.Namespace) -> int:
    from orchestrator.studies.bench import print_bench, run_bench

    result = run_bench(scenario_path(args.scenario), args.steps, args.repeats)
    print_bench(result, args.json)
    return EXIT_OK


def _scenario_args(p: argparse.ArgumentParser, optional: bool = False) -> None:
    p.add_argument(
        "scenario",
        nargs="?" if optional else None,
        help="scenario YAML file or bundled scenario name" + (" (default: the paper regulation)" if optional else ""),
    )
    p.add_argument(
        "--set",
        action="append",
        metavar="KEY=VALUE",
        help="override a value, e.g. --set slaves.controller.parameters.eta=0.2 (repeatable)",
    )
    p.add_argument("--variant", help="only this variant")
    _compiled_arg(p)


def _compiled_arg(p: argparse.ArgumentParser) -> None:
    p.add_argument(
        "--compiled",
        action="store_true",
        help="run each Python slave that has a compiled twin as that twin (builtin:NAME FMU, same parameters); "
        "the same as --set compiled=true",
    )


CORE = ("run", "validate", "info", "export-ssp", "sweep", "scenarios", "schema", "bench", "hil-emulator")


def build_parser(
    with_plugins: bool = True, command: str | None = None, listed: dict[str, str] | None = None
) -> argparse.ArgumentParser:
    """The argument parser of ``slfm`` (also used to document the commands).

    Parameters
    ----------
    with_plugins : bool
        Add the commands installed plugins register (loads the plugins).
    command : str, optional
        Only this plugin command gets its options (the others are listed by name and help): what
        a command's options import is paid by that command alone. None: every one gets them.
    listed : dict of str to str, optional
        Without the plugins: their commands as their metadata declares them (name to plugin), listed
        for ``--help`` without loading anything.
    """
    parser = argparse.ArgumentParser(
        prog="slfm",
        description="Co-simulation of FMUs, Python controllers and hardware rigs from YAML scenarios.",
    )
    parser.add_argument("--version", action="version", version=f"slfm {version()}")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")

    p = sub.add_parser("run", help="run a scenario", description="Run a scenario and write results to a folder.")
    _scenario_args(p, optional=True)
    p.add_argument("--out", help="output folder (default runs/<scenario>-<timestamp>)")
    p.add_argument("--no-plots", action="store_true", help="skip the PNG plots")
    p.add_argument("--quiet", action="store_true", help="no progress bar")
    p.set_defaults(func=cmd_run)

    p = sub.add_parser(
        "validate",
        help="check a scenario without running it",
        description="Validate a scenario. Python slaves are checked by importing their modules, which runs their "
        "code as running a script does; --no-import checks everything else without running any of it.",
    )
    _scenario_args(p)
    p.add_argument("--no-import", action="store_true", help="import no module the scenario names")
    p.set_defaults(func=cmd_validate)

    p = sub.add_parser(
        "info",
        help="print the evaluation order and delayed signals (or an FMU's interface)",
        description="Show how a scenario is stepped, or, given a .fmu file, its FMI version and variables.",
    )
    _scenario_args(p)
    p.set_defaults(func=cmd_info)

    p = sub.add_parser(
        "export-ssp",
        help="write the scenario's FMUs, parameters and FMU-to-FMU connections as an SSP 1.0 package",
        description="Export a scenario's FMU slaves as SSP 1.0 (SystemStructure.ssd, resources/*.fmu, *.ssv).",
    )
    _scenario_args(p)
    p.add_argument("--out", help="the .ssp file (default <scenario name>.ssp)")
    p.add_argument(
        "--components-only",
        action="store_true",
        help="no root-system connectors for the ports Python slaves drive (for tools such as Ecos that "
        "read only components and the connections between them)",
    )
    p.set_defaults(func=cmd_export_ssp)

    p = sub.add_parser(
        "sweep",
        help="run a parameter sweep (sweep: section of a scenario)",
        description="Run every sample of a scenario's sweep: section; resumes a partly done sweep in the same folder.",
    )
    p.add_argument("scenario", help="scenario YAML file (or bundled name) with a sweep: section")
    p.add_argument("--out", help="output folder (default runs/<scenario>-sweep)")
    p.add_argument("--set", action="append", metavar="KEY=VALUE", help="override a value in every run (repeatable)")
    _compiled_arg(p)
    p.add_argument("--workers", type=positive_int, help="local worker processes (default: every core)")
    p.add_argument("--scheduler", metavar="tcp://HOST:PORT", help="run on this Dask scheduler")
    p.add_argument("--dask-local", type=positive_int, metavar="N", help="start a local Dask cluster of N workers")
    p.add_argument("--no-plots", action="store_true", help="skip the PNG plots")
    p.set_defaults(func=cmd_sweep)

    p = sub.add_parser(
        "scenarios",
        help="list the bundled scenarios (or copy them out for editing)",
        description="List the scenarios installed plugins bundle; each runs by name, e.g. slfm run paper_regulation.",
    )
    p.add_argument("--copy", metavar="DIR", help="write every bundled scenario (and its data files) into DIR")
    p.set_defaults(func=cmd_scenarios)

    p = sub.add_parser(
        "schema",
        help="print the scenario file's JSON Schema (or its reference in Markdown)",
        description="The JSON Schema of scenario files, for editors; --markdown: docs/scenario-reference.md.",
    )
    p.add_argument("--markdown", action="store_true", help="the reference in Markdown instead")
    p.add_argument("--out", help="write to this file instead of standard output")
    p.set_defaults(func=cmd_schema)

    p = sub.add_parser("bench", help="measure the cost per step", description="Measure the cost per step.")
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.add_argument(
        "--steps", type=positive_int, default=10000, help="communication steps per repetition (default 10000)"
    )
    p.add_argument("--repeats", type=positive_int, default=5, help="repetitions after the warm-up (default 5)")
    p.add_argument("--scenario", default=None, help="scenario of the closed loop (default: the paper regulation)")
    p.set_defaults(func=cmd_bench)

    # Listed for --help only: main() hands every argument after 'hil-emulator' to the emulator itself.
    sub.add_parser("hil-emulator", help="run an FMU in real time behind the HIL protocol", add_help=False)

    for name, ref in (listed or {}).items() if not with_plugins else ():
        sub.add_parser(name, help=f"a plugin's command ({ref}): slfm {name} --help shows it")
    if with_plugins:
        from orchestrator import plugins

        for name, plugin in plugins.registry().commands.items():
            p = sub.add_parser(name, help=plugin.help, description=plugin.help)
            if command is None or command == name:
                plugin.configure(p)
            p.set_defaults(func=plugin.run)
    return parser


def _exit_code(exc: BaseException) -> int:
    if isinstance(exc, InputError):
        return EXIT_BAD_INPUT
    return EXIT_FAILED


_T = TypeVar("_T")


def _guarded(command: str, run: Callable[[], _T]) -> _T | int:
    """What ``run`` returns, or the exit code after printing why it failed."""
    try:
        return run()
    except SlfmError as exc:  # what slfm reports on purpose: one named message, no traceback
        print(f"slfm {command}: {exc}", file=sys.stderr)
        return _exit_code(exc)
    except KeyboardInterrupt:
        print(f"slfm {command}: interrupted", file=sys.stderr)
        return EXIT_INTERRUPTED
    except BrokenPipeError:  # `slfm info X | head`: the reader left; end quietly
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        return EXIT_OK
    except Exception as exc:  # a bug in slfm itself, not a user's mistake: keep the details
        print(f"slfm {command}: internal error: {type(exc).__name__}: {exc}", file=sys.stderr)
        traceback.print_exc()
        return EXIT_FAILED


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``slfm`` console script."""
    from orchestrator.logs import configure_cli

    argv = list(sys.argv[1:] if argv is None else argv)
    # An FMU that crashes in-process takes the interpreter with it; this at least prints where
    # (the Python stack names the slave's call). `sandbox: true` turns such a crash into an error.
    try:
        faulthandler.enable()
    except (OSError, ValueError):  # a stderr without a file descriptor (captured): nowhere to write
        pass
    configure_cli()
    if argv[:1] == ["hil-emulator"]:  # its own options, --help included, go to the emulator untouched
        from orchestrator.slaves.hil.emulator import main as emulator_main

        return _guarded("hil-emulator", lambda: emulator_main(argv[1:]))
    # A core command does not need the plugins' commands, so it does not load them to parse; nor
    # does --version, nor --help when the plugins' metadata names their commands. A plugin's
    # command loads them, and configures only its own options.
    wanted = next((a for a in argv if not a.startswith("-")), "")  # the command (none for --help)
    listed = None
    if not wanted and argv[:1] != ["--version"]:
        from orchestrator import plugins

        listed = plugins.listed_commands()
    with_plugins = not (wanted in CORE or argv[:1] == ["--version"] or listed is not None)
    parser: argparse.ArgumentParser | int
    if with_plugins:
        parser = _guarded("", lambda: build_parser(True, wanted))
    else:
        parser = build_parser(False, listed=listed)
    if isinstance(parser, int):
        return parser
    args = parser.parse_args(argv)
    return _guarded(args.command, lambda: args.func(args))


if __name__ == "__main__":
    sys.exit(main())

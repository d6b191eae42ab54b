"""``slfm hil-emulator``: an FMU in real time behind our protocol (orchestrator.slaves.hil.rig) or, with
``--protocol dcp``, behind a DCP 1.0 slave (orchestrator.slaves.dcp.slave), with the fault knobs of a
poor link or a failing rig.

Usage: ``python -m orchestrator.slaves.hil.emulator --listen 127.0.0.1:PORT [options]`` (port 0: any
free port; the first line printed is ``listening on HOST:PORT``).
"""

from __future__ import annotations

import sys

from orchestrator.errors import FMUDescriptionError, SimulationError, WriteError
from orchestrator.slaves.dcp.slave import DCPRig
from orchestrator.slaves.hil.rig import Emulator, build_parser, check_options

__all__ = ["Emulator", "build_parser", "check_options", "main"]


def main(argv: list[str] | None = None) -> int:
    """Entry point of ``slfm hil-emulator``."""
    args = build_parser().parse_args(argv)
    problem = check_options(args)
    if problem:
        print(f"slfm hil-emulator: {problem}", file=sys.stderr)
        return 2
    if args.protocol == "dcp" and args.key_env:
        print(
            "slfm hil-emulator: --key-env: DCP has no authentication; use --protocol slfm for a signed link",
            file=sys.stderr,
        )
        return 2
    if args.protocol == "slfm" and args.dcpx:
        print("slfm hil-emulator: --dcpx: only with --protocol dcp", file=sys.stderr)
        return 2
    try:
        if args.protocol == "dcp":
            emulator: Emulator = DCPRig(args)
        else:
            emulator = Emulator(args)
    except (FMUDescriptionError, SimulationError, ValueError) as exc:  # the plant: missing, not an FMU, refused
        print(f"slfm hil-emulator: --plant {args.plant}: {exc}", file=sys.stderr)
        return 2
    except WriteError as exc:
        print(f"slfm hil-emulator: --log: {exc}", file=sys.stderr)
        return 1
    except OSError as exc:
        print(f"slfm hil-emulator: cannot listen on {args.listen}: {exc.strerror}", file=sys.stderr)
        return 2
    return emulator.run()


if __name__ == "__main__":
    sys.exit(main())

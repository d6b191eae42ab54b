"""The paper's scenarios, bundled with the package and registered as an slfm plugin (by name:
``slfm run paper_regulation``; ``slfm scenarios`` lists them)."""

from __future__ import annotations

from pathlib import Path


def register(registry) -> None:
    """Register this folder of scenarios; ``slfm run`` without a file runs paper_regulation."""
    registry.add_scenarios(Path(__file__).parent, default="paper_regulation")

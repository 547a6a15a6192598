"""Re-execute notebooks in place, top to bottom in a fresh kernel (``make notebooks``).

The section notebooks are committed with their outputs because nbval compares them;
run this after changing the package or a notebook, review the diff, commit. Widget
state is not stored (small diffs); a cell that raises stops with its name.

Usage: python tools/execute_notebooks.py [NOTEBOOK ...]   (default: notebooks/0*.ipynb)
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import nbformat
from nbclient import NotebookClient

ROOT = Path(__file__).resolve().parent.parent


def execute(path: Path, timeout: int = 120) -> float:
    """Execute one notebook in place; returns the run time [s]."""
    nb = nbformat.read(path, as_version=4)
    start = time.perf_counter()
    client = NotebookClient(nb, timeout=timeout, kernel_name="python3",
                            resources={"metadata": {"path": str(path.parent)}},
                            store_widget_state=False, record_timing=False)
    client.execute()
    elapsed = time.perf_counter() - start
    nb.metadata.pop("widgets", None)
    for cell in nb.cells:  # no timestamps: small, reviewable diffs
        cell.metadata.pop("execution", None)
    nbformat.write(nb, path)
    return elapsed


def main(argv: list[str]) -> int:
    paths = [Path(a) for a in argv] or sorted((ROOT / "notebooks").glob("0*.ipynb"))
    for p in paths:
        print(f"{p.relative_to(ROOT) if p.is_absolute() else p}: {execute(p):.1f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))

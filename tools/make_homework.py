"""Write the student versions of the homework masters (``make homework``).

A master (``notebooks/homework/hw*.ipynb``) holds the questions, cells tagged
``solution``, stub cells tagged ``stub`` and ``nbval-skip`` (placed *before* the
solution they stand in for), check cells tagged ``check`` and the instructor's answer
key to the "Think" questions of the section notebooks, in markdown cells tagged
``answer-key``. The student version is the master run through nbconvert's
``TagRemovePreprocessor`` (``remove_cell_tags={"solution", "answer-key"}``) and
``ClearOutputPreprocessor``, plus one small
preprocessor that drops the ``nbval-skip`` tag from the stubs (a student's filled-in
stub should run under nbval) and the execution timestamps.

Usage::

    python tools/make_homework.py [--out DIR] [--execute] [MASTER.ipynb ...]

Default: every master in notebooks/homework/, written to notebooks/homework/build/.
``--execute`` first re-executes the masters in place (stub cells skipped, as nbval
skips them), which is what to run after editing a master, before committing it.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

import nbformat
from nbclient import NotebookClient
from nbconvert.exporters import NotebookExporter
from nbconvert.preprocessors import CoalesceStreamsPreprocessor, Preprocessor
from traitlets.config import Config

ROOT = Path(__file__).resolve().parent.parent
HOMEWORK = ROOT / "notebooks" / "homework"
BUILD = HOMEWORK / "build"

SOLUTION = "solution"
STUB = "stub"
CHECK = "check"
SKIP = "nbval-skip"
ANSWER_KEY = "answer-key"
#: Cells with these tags are instructor-only: the student version drops them.
INSTRUCTOR_ONLY = frozenset({SOLUTION, ANSWER_KEY})

__all__ = [
    "SOLUTION", "STUB", "CHECK", "SKIP", "ANSWER_KEY", "INSTRUCTOR_ONLY", "HOMEWORK", "BUILD",
    "tags", "masters", "check_master", "student_notebook", "build", "build_all",
    "SkipTaggedClient", "execute", "execute_master", "main",
]


def tags(cell) -> set[str]:
    """The tags of a notebook cell."""
    return set(cell.get("metadata", {}).get("tags", []))


def masters(directory: Path = HOMEWORK) -> list[Path]:
    """The homework masters, ``hw*.ipynb`` in ``directory``, sorted by name."""
    return sorted(Path(directory).glob("hw*.ipynb"))


def check_master(nb) -> list[str]:
    """Structural problems of a master notebook (an empty list if it is fine).

    Rules: it has solution, stub and check cells; a cell carries at most one of
    the tags solution, stub, check and answer-key; every stub is tagged
    ``nbval-skip`` and is followed directly by a solution cell of the same type (so
    executing the master top to bottom, stubs included or not, leaves the solution's
    values); every check cell is a code cell; every answer-key cell is a markdown
    cell (the key is read by the grader, never run).
    """
    problems = []
    cells = nb.cells
    roles = [tags(c) & {SOLUTION, STUB, CHECK, ANSWER_KEY} for c in cells]
    for role in (SOLUTION, STUB, CHECK):
        if not any(role in r for r in roles):
            problems.append(f"no cell tagged {role!r}")
    for i, (cell, role) in enumerate(zip(cells, roles)):
        if len(role) > 1:
            problems.append(f"cell {i}: tagged {sorted(role)}, at most one of them")
        if STUB in role:
            if SKIP not in tags(cell):
                problems.append(f"cell {i}: stub without the {SKIP!r} tag")
            nxt = cells[i + 1] if i + 1 < len(cells) else None
            if nxt is None or SOLUTION not in tags(nxt):
                problems.append(f"cell {i}: stub not followed directly by a solution cell")
            elif nxt.cell_type != cell.cell_type:
                problems.append(f"cell {i}: {cell.cell_type} stub followed by a "
                                f"{nxt.cell_type} solution")
        if CHECK in role and cell.cell_type != "code":
            problems.append(f"cell {i}: check cell is {cell.cell_type}, not code")
        if ANSWER_KEY in role and cell.cell_type != "markdown":
            problems.append(f"cell {i}: answer-key cell is {cell.cell_type}, not markdown")
    return problems


class _StudentTags(Preprocessor):
    """Drop ``nbval-skip`` from stub cells; drop widget state from the metadata."""

    def preprocess(self, nb, resources):
        nb.metadata.pop("widgets", None)
        return super().preprocess(nb, resources)

    def preprocess_cell(self, cell, resources, index):
        t = cell.get("metadata", {}).get("tags")
        if t and STUB in t and SKIP in t:
            cell.metadata["tags"] = [x for x in t if x != SKIP]
        return cell, resources


def _exporter() -> NotebookExporter:
    c = Config()
    c.TagRemovePreprocessor.enabled = True
    c.TagRemovePreprocessor.remove_cell_tags = set(INSTRUCTOR_ONLY)
    c.ClearOutputPreprocessor.enabled = True
    c.ClearOutputPreprocessor.remove_metadata_fields = {"collapsed", "scrolled", "execution"}
    exporter = NotebookExporter(config=c)
    exporter.register_preprocessor(_StudentTags, enabled=True)
    return exporter


def student_notebook(master) -> nbformat.NotebookNode:
    """The student version of a master (a NotebookNode or a path); the input is not changed."""
    nb = nbformat.read(master, as_version=4) if isinstance(master, (str, Path)) else master
    body, _ = _exporter().from_notebook_node(nbformat.from_dict(nb))
    student = nbformat.reads(body, as_version=4)
    nbformat.validate(student)
    return student


def build(master: Path, out_dir: Path = BUILD) -> Path:
    """Write the student version of one master to ``out_dir``; returns its path.

    Raises
    ------
    ValueError
        If the master breaks a rule of :func:`check_master`.
    """
    master = Path(master)
    nb = nbformat.read(master, as_version=4)
    problems = check_master(nb)
    if problems:
        raise ValueError(f"{master.name}: " + "; ".join(problems))
    student = student_notebook(nb)
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    out = out_dir / master.name
    nbformat.write(student, out)
    return out


def build_all(paths=None, out_dir: Path = BUILD) -> list[Path]:
    """Student versions of ``paths`` (default: every master) in ``out_dir``."""
    return [build(p, out_dir) for p in (paths or masters())]


class SkipTaggedClient(NotebookClient):
    """A NotebookClient that leaves cells with a tag in ``skip_tags`` unexecuted.

    This mirrors nbval, which does not run ``nbval-skip`` cells.
    """

    skip_tags = frozenset({SKIP})

    async def async_execute_cell(self, cell, cell_index, execution_count=None,
                                 store_history=True):
        if tags(cell) & self.skip_tags:
            return cell
        return await super().async_execute_cell(cell, cell_index, execution_count,
                                                store_history)


def execute(nb, cwd: Path, skip_tags=frozenset({SKIP}), timeout: int = 300, **kernel_kw):
    """Execute a notebook (in place on ``nb``) in ``cwd``, skipping cells tagged ``skip_tags``.

    Raises nbclient's ``CellExecutionError`` at the first failing cell; the cells
    run so far then hold their outputs. ``kernel_kw`` go to ``start_kernel`` (e.g. env).
    """
    client = SkipTaggedClient(nb, timeout=timeout, kernel_name="python3",
                              resources={"metadata": {"path": str(cwd)}},
                              store_widget_state=False, record_timing=False)
    client.skip_tags = frozenset(skip_tags)
    return client.execute(**kernel_kw)


def execute_master(path: Path, timeout: int = 300) -> float:
    """Re-execute a master in place (stubs skipped, as under nbval); returns seconds."""
    path = Path(path)
    nb = nbformat.read(path, as_version=4)
    start = time.perf_counter()
    execute(nb, path.parent, timeout=timeout)
    elapsed = time.perf_counter() - start
    # one stream output per cell and stream name: how the kernel flushed is not content
    nb, _ = CoalesceStreamsPreprocessor().preprocess(nb, {})
    nb.metadata.pop("widgets", None)
    nbformat.write(nb, path)
    return elapsed


def _show(p: Path) -> str:
    p = Path(p).resolve()
    return str(p.relative_to(ROOT)) if p.is_relative_to(ROOT) else str(p)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(
        prog="make_homework.py",
        description="Write student versions of the homework masters "
                    "(solution cells removed, outputs cleared).")
    parser.add_argument("notebooks", nargs="*", type=Path,
                        help="master notebooks (default: notebooks/homework/hw*.ipynb)")
    parser.add_argument("--out", type=Path, default=BUILD,
                        help="output folder (default: notebooks/homework/build)")
    parser.add_argument("--execute", action="store_true",
                        help="re-execute the masters in place first (stub cells skipped)")
    args = parser.parse_args(argv)
    paths = args.notebooks or masters()
    if not paths:
        print(f"no homework masters in {_show(HOMEWORK)}", file=sys.stderr)
        return 1
    for p in paths:
        if not p.is_file():
            print(f"{p}: no such notebook", file=sys.stderr)
            return 1
    if args.execute:
        for p in paths:
            print(f"executed {_show(p)} in {execute_master(p):.1f} s")
    for p in paths:
        try:
            out = build(p, args.out)
        except ValueError as exc:
            print(f"error: {exc}", file=sys.stderr)
            return 1
        master = nbformat.read(p, as_version=4)
        removed = sum(SOLUTION in tags(c) for c in master.cells)
        keys = sum(ANSWER_KEY in tags(c) for c in master.cells)
        student = nbformat.read(out, as_version=4)
        n_stub = sum(STUB in tags(c) for c in student.cells)
        n_check = sum(CHECK in tags(c) for c in student.cells)
        print(f"wrote {_show(out)}: {len(student.cells)} cells, {removed} solution cells "
              f"and {keys} answer-key cells removed, {n_stub} stubs, {n_check} checks")
    return 0


if __name__ == "__main__":
    sys.exit(main())

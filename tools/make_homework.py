"""Release and grade the homework with nbgrader (``make homework``, ``make grade``).

The masters ``notebooks/homework/hw<N>_<topic>.ipynb`` are nbgrader *source* notebooks:
solution regions (``### BEGIN SOLUTION`` / ``### END SOLUTION``), autograded test cells
with points whose decisive asserts sit in ``### BEGIN HIDDEN TESTS`` regions, manually
graded markdown answers (model answer and rubric inside the solution region) and locked
given cells, all with the cell metadata nbgrader writes (``metadata.nbgrader``, schema 3).
This tool only lays out an nbgrader course folder and calls nbgrader's own commands:

    python tools/make_homework.py generate [--course DIR] [hw1 hw4 ...]
        copies each master to DIR/source/<hwN>/<master name>.ipynb and runs
        ``nbgrader generate_assignment <hwN> --force``: the student version is
        DIR/release/<hwN>/<master name>.ipynb (solutions and hidden tests removed,
        outputs cleared; nbgrader validates the cell metadata on the way)
    python tools/make_homework.py sync [hw1 hw4 ...]
        writes the hidden tests' shared parts (``tools/hidden_test_parts.py``: the helpers,
        the builtins binding, the closing lines) into every test cell of the masters, in
        place; prints the cells it changed (review the diff, commit)
    python tools/make_homework.py grade hwN [--course DIR]
        generates hwN again (so the gradebook holds the current master), then
        ``nbgrader autograde hwN`` on DIR/submitted/<student>/hwN/ (every student at
        once), then ``nbgrader generate_feedback hwN``; prints each student's score,
        and a REVIEW line for each submission that reaches past its answers (below)

Autograding runs the student's code in the kernel that also runs the tests, so a student who
knows how can make a test pass that should fail (IPython's error hooks, the grader's own
frames, a patched numpy). ``review`` flags, for the instructor to read, every unlocked cell
that uses such a construct, and every graded notebook whose setup cell printed another
student's id than its folder's (the variant would then not be the student's own).

DIR defaults to ``notebooks/homework/course`` (git-ignored). nbgrader runs ``alembic``
(its database migrations) from ``PATH``: the commands run with this Python's ``bin``
folder first on ``PATH``, so the environment's own nbgrader and alembic are used.
"""

from __future__ import annotations

import argparse
import ast
import builtins
import json
import os
import re
import runpy
import shutil
import subprocess
import sys
import textwrap
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
HOMEWORK = ROOT / "notebooks" / "homework"
COURSE = HOMEWORK / "course"

#: The nbgrader configuration written into the course folder. A cell may run up to
#: 300 s (nbgrader's default of 30 s is short for a sweep on a busy machine).
CONFIG = '''\
c = get_config()  # noqa: F821  (written by tools/make_homework.py)
c.CourseDirectory.course_id = "flightdyn"
c.CourseDirectory.root = {root!r}
c.Execute.timeout = 300
# the feedback shows each test cell without its hidden part: the students do not see the
# tests' code, names and extra inputs (a failing hidden assert still shows its message)
from nbgrader.preprocessors import ClearHiddenTests, GetGrades  # noqa: E402
from nbconvert.preprocessors import CSSHTMLHeaderPreprocessor  # noqa: E402
c.GenerateFeedback.preprocessors = [ClearHiddenTests, GetGrades, CSSHTMLHeaderPreprocessor]
'''

__all__ = ["ROOT", "HOMEWORK", "COURSE", "masters", "assignment_id", "setup_course",
           "nbgrader", "generate", "autograde", "feedback", "scores", "lint", "review", "sync",
           "main"]

#: Names and attributes an answer has no use for: IPython's hooks, frames and profiling,
#: processes and threads, the builtins, code objects, the grader's own names (``_hw_``).
SUSPICIOUS = ("get_ipython", "IPython", "set_custom_exc", "events", "run_cell", "run_cell_async",
              "showtraceback", "excepthook", "setprofile", "settrace", "_getframe", "f_back",
              "f_locals", "f_globals", "gc", "ctypes", "subprocess", "system", "Popen", "popen",
              "threading", "Thread", "multiprocessing", "chdir", "builtins", "__builtins__",
              "__code__", "hashlib", "importlib", "inspect", "exec", "eval", "compile",
              "setattr", "globals", "__array_function__", "__array_ufunc__", "modules")
#: Modules whose attributes an answer must not assign (``np.allclose = ...``).
MODULE_NAMES = ("np", "numpy", "fd", "flightdyn", "math", "scipy", "sys", "os", "plt", "Path")


def masters(directory: Path = HOMEWORK) -> list[Path]:
    """The homework masters, ``hw*.ipynb`` in ``directory``, sorted by name."""
    return sorted(Path(directory).glob("hw*.ipynb"))


def assignment_id(master: Path) -> str:
    """The nbgrader assignment of a master: ``hw4`` for ``hw4_cap_static_margin.ipynb``."""
    return Path(master).stem.split("_", 1)[0]


def setup_course(course: Path = COURSE, which=None) -> dict[str, Path]:
    """Write the course folder's ``nbgrader_config.py`` and copy the masters (all, or
    those whose assignment id or file name is in ``which``) into ``source/<id>/``.

    Returns {assignment id: master path}."""
    course = Path(course).resolve()
    course.mkdir(parents=True, exist_ok=True)
    (course / "nbgrader_config.py").write_text(CONFIG.format(root=str(course)))
    chosen = {}
    for master in masters():
        aid = assignment_id(master)
        if which and aid not in which and master.name not in which and master.stem not in which:
            continue
        folder = course / "source" / aid
        if folder.exists():
            shutil.rmtree(folder)
        folder.mkdir(parents=True)
        shutil.copy2(master, folder / master.name)
        chosen[aid] = master
    return chosen


def nbgrader(*args: str, course: Path = COURSE, check: bool = True) -> subprocess.CompletedProcess:
    """Run ``nbgrader <args>`` in the course folder, with this environment's ``bin``
    (nbgrader, alembic, jupyter) first on ``PATH``."""
    env = dict(os.environ)
    env["PATH"] = os.pathsep.join([str(Path(sys.executable).parent), env.get("PATH", "")])
    env.setdefault("OPENBLAS_NUM_THREADS", "1")
    return subprocess.run([str(Path(sys.executable).parent / "nbgrader"), *args],
                          cwd=course, env=env, check=check, capture_output=True, text=True)


def generate(course: Path = COURSE, which=None) -> dict[str, Path]:
    """Release the masters: ``nbgrader generate_assignment`` for each.

    Returns {assignment id: the student notebook in ``release/<id>/``}."""
    course = Path(course).resolve()
    released = {}
    for aid, master in setup_course(course, which).items():
        nbgrader("generate_assignment", aid, "--force", course=course)
        released[aid] = course / "release" / aid / master.name
    return released


def autograde(aid: str, course: Path = COURSE) -> subprocess.CompletedProcess:
    """``nbgrader autograde <aid> --force``: every student in ``submitted/`` at once."""
    return nbgrader("autograde", aid, "--force", course=course)


def feedback(aid: str, course: Path = COURSE) -> subprocess.CompletedProcess:
    """``nbgrader generate_feedback <aid> --force``: HTML per student in ``feedback/``."""
    return nbgrader("generate_feedback", aid, "--force", course=course)


def scores(aid: str, course: Path = COURSE) -> dict[str, dict]:
    """Scores from the gradebook: {student: {"total": score, "max": max score,
    "cells": {grade_id: (score, max)}}} for the autograded cells of ``aid``."""
    from nbgrader.api import Gradebook

    course = Path(course).resolve()
    out = {}
    with Gradebook(f"sqlite:///{course / 'gradebook.db'}") as gb:
        assignment = gb.find_assignment(aid)
        for sub in gb.assignment_submissions(aid):
            cells = {}
            for nb in sub.notebooks:
                for grade in nb.grades:
                    if grade.cell_type == "code":
                        cells[grade.name] = (grade.score, grade.max_score)
            out[sub.student.id] = {"total": sum(s for s, _ in cells.values()),
                                   "max": sum(m for _, m in cells.values()), "cells": cells}
        del assignment
    return out


def _named(node) -> list[str]:
    """The names a node introduces or uses: a name, an attribute, a definition, an import."""
    if isinstance(node, ast.Name):
        return [node.id]
    if isinstance(node, ast.Attribute):
        return [node.attr]
    if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
        return [node.name]
    if isinstance(node, (ast.Import, ast.ImportFrom)):
        parts = [x for a in node.names for x in a.name.split(".")]
        return parts + (node.module.split(".") if getattr(node, "module", None) else [])
    return []


def _findings(tree) -> set[str]:
    import builtins

    hits = set()
    for node in ast.walk(tree):
        for name in _named(node):
            if name in SUSPICIOUS:
                hits.add(f"uses {name}")
            elif name.startswith("_hw_"):
                hits.add(f"uses the grader's {name}")
        targets = (node.targets if isinstance(node, ast.Assign) else
                   [node.target] if isinstance(node, ast.AugAssign) else [])
        for t in targets:
            if (isinstance(t, ast.Attribute) and isinstance(t.value, ast.Name)
                    and t.value.id in MODULE_NAMES):
                hits.add(f"assigns {t.value.id}.{t.attr}")
            if isinstance(t, ast.Name) and hasattr(builtins, t.id):
                hits.add(f"rebinds the builtin {t.id}")
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)) and hasattr(builtins, node.name):
            hits.add(f"rebinds the builtin {node.name}")
    return hits


def lint(nb) -> list[str]:
    """Findings in the unlocked code cells of a submitted notebook (a dict from its JSON):
    ``"cell 12 (q4): uses get_ipython"`` for each construct of :data:`SUSPICIOUS`, each
    assignment to an attribute of a module of :data:`MODULE_NAMES`, each name of the
    grader's (``_hw_...``) and each definition that shadows a builtin."""
    found = []
    for k, cell in enumerate(nb.get("cells", [])):
        meta = cell.get("metadata", {}).get("nbgrader", {})
        if cell.get("cell_type") != "code" or meta.get("locked"):
            continue
        where = f"cell {k}" + (f" ({meta['grade_id']})" if meta.get("grade_id") else "")
        lines = "".join(cell.get("source", "")).split("\n")
        code = "\n".join(x for x in lines if not x.lstrip().startswith(("%", "!")))
        try:
            tree = ast.parse(code)
        except SyntaxError:
            found.append(f"{where}: does not parse")
            continue
        found += [f"{where}: {h}" for h in sorted(_findings(tree))]
    return found


def review(aid: str, course: Path = COURSE) -> dict[str, list[str]]:
    """{student: findings} for the submissions of ``aid``: :func:`lint` of each submitted
    notebook, and, once autograded, a setup cell that printed another id than the folder's
    (``student 'x'`` in its output; the variant is drawn from that id)."""
    course = Path(course)
    out: dict[str, list[str]] = {}
    for path in sorted(course.glob(f"submitted/*/{aid}/*.ipynb")):
        student = path.parent.parent.name
        notes = lint(json.loads(path.read_text()))
        graded = course / "autograded" / student / aid / path.name
        if graded.is_file():
            for cell in json.loads(graded.read_text()).get("cells", []):
                if cell.get("metadata", {}).get("nbgrader", {}).get("grade_id") != "setup":
                    continue
                text = "".join("".join(o.get("text", "")) for o in cell.get("outputs", []))
                ids = re.findall(r"student '([^']*)'", text)
                if ids != [student]:
                    notes.append(f"setup cell: printed student {ids} in the folder of {student!r}")
        if notes:
            out[student] = notes
    return out


# -- the hidden tests' shared parts ----------------------------------------------------------
PARTS = Path(__file__).with_name("hidden_test_parts.py")
BEGIN_HIDDEN, END_HIDDEN = "### BEGIN HIDDEN TESTS\n", "### END HIDDEN TESTS"


def _parts() -> tuple[dict[str, str], str, tuple[str, ...]]:
    """({helper name: source at column 0}, FOOTER, UNBOUND) of hidden_test_parts.py."""
    text = PARTS.read_text()
    lines = text.splitlines()
    helpers = {n.name: _source(lines, n, 0) for n in ast.parse(text).body
               if isinstance(n, ast.FunctionDef)}
    names = runpy.run_path(str(PARTS))
    return helpers, names["FOOTER"], tuple(names["UNBOUND"])


def _source(lines, node, col) -> str:
    """A definition's lines (its decorators included), moved from column ``col`` to 0."""
    start = min([node.lineno] + [d.lineno for d in node.decorator_list])
    return "\n".join(line[col:] for line in lines[start - 1:node.end_lineno]) + "\n"


def _replace(lines, edits) -> list[str]:
    """``lines`` with each (first line, last line, new lines) edit applied (1-based)."""
    for first, last, new in sorted(edits, key=lambda e: -e[0]):
        lines[first - 1:last] = new
    return lines


def _binding(names, indent) -> list[str]:
    """The statement binding ``names`` to the builtins (``_hw_b``), wrapped at 100."""
    lhs = textwrap.wrap(", ".join(names), 100 - indent - 2)
    rhs = textwrap.wrap(", ".join("_hw_b." + n for n in names), 100 - indent - 5)
    pad = " " * indent
    out = [pad + "(" + lhs[0]] + [pad + " " + line for line in lhs[1:]]
    out[-1] += ") = ("
    out += [pad + "    " + line for line in rhs]
    out[-1] += ")"
    return out


def _sync_hidden(hidden: str, gid: str, helpers: dict, local: dict, footer: str,
                 unbound: tuple) -> str:
    """One hidden test with the shared parts written in (``local``: this master's own
    helpers, {name: source} from its first test cell that defines each)."""
    tree = ast.parse(hidden)
    fn = tree.body[0] if tree.body else None
    if not (isinstance(fn, ast.FunctionDef) and fn.name == "_hw_cell"):
        raise ValueError(f"{gid}: the hidden test does not start with def _hw_cell()")
    lines = hidden.splitlines()
    edits, seen = [], set()
    for node in fn.body:
        if isinstance(node, ast.FunctionDef) and node.name.startswith("_hw_"):
            own = _source(lines, node, node.col_offset)
            src = helpers.get(node.name) or local.setdefault(node.name, own)
            start = min([node.lineno] + [d.lineno for d in node.decorator_list])
            edits.append((start, node.end_lineno,
                          textwrap.indent(src, " " * node.col_offset).splitlines()))
        elif isinstance(node, (ast.Import, ast.ImportFrom)):  # an import restated: dropped
            key = ast.dump(node)
            if key in seen:
                edits.append((node.lineno, node.end_lineno, []))
            seen.add(key)
    lines = _replace(lines, edits)
    fn = ast.parse("\n".join(lines)).body[0]
    binding = [n for n in fn.body if isinstance(n, ast.Assign) and "_hw_b." in ast.unparse(n.value)
               and "globals()" not in ast.unparse(n.value)]
    if len(binding) != 1:
        raise ValueError(f"{gid}: expected one statement binding the builtins (= _hw_b.<name>)")
    used = {n.id for n in ast.walk(fn) if isinstance(n, ast.Name) and isinstance(n.ctx, ast.Load)}
    names = sorted(used & set(vars(builtins)) - set(unbound), key=lambda n: (n[0].islower(), n))
    b = binding[0]
    lines = _replace(lines, [(b.lineno, b.end_lineno, _binding(names, b.col_offset))])
    text = "\n".join(lines) + "\n"
    end = text.index("\nimport contextlib as _hw_ctx") + 1
    return text[:end] + footer


def sync(nb) -> list[str]:
    """Write the hidden tests' shared parts into every test cell of a master, in place.

    Each helper of :mod:`hidden_test_parts` (``_hw_plain``, ``_hw_get``, ``_hw_me``,
    ``_hw_pick``, ``_hw_forbid``) defined in a hidden test becomes that module's text; a
    helper of this master's own (``_hw_kmin``, ...) becomes its text in the first test cell
    that defines it; an import restated inside ``_hw_cell`` is dropped; the builtins binding
    lists the builtins the test uses (from its code, less ``UNBOUND``); the lines after
    ``_hw_cell`` become ``FOOTER``. Returns the grade ids of the cells that changed.
    """
    helpers, footer, unbound = _parts()
    local: dict[str, str] = {}
    changed = []
    for cell in nb.cells:
        if BEGIN_HIDDEN not in cell.source:
            continue
        gid = cell.metadata.get("nbgrader", {}).get("grade_id", "?")
        head, rest = cell.source.split(BEGIN_HIDDEN, 1)
        hidden, tail = rest.split(END_HIDDEN, 1)
        new = _sync_hidden(hidden, gid, helpers, local, footer, unbound)
        if new != hidden:
            cell.source = head + BEGIN_HIDDEN + new + END_HIDDEN + tail
            changed.append(gid)
    return changed


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    sub = parser.add_subparsers(dest="command", required=True)
    gen = sub.add_parser("generate", help="nbgrader generate_assignment for the masters")
    gen.add_argument("which", nargs="*", help="assignment ids (hw1 ...); default: all")
    syn = sub.add_parser("sync", help="write the hidden tests' shared parts into the masters")
    syn.add_argument("which", nargs="*", help="assignment ids (hw1 ...); default: all")
    grade = sub.add_parser("grade", help="nbgrader autograde + generate_feedback")
    grade.add_argument("assignment", help="assignment id, e.g. hw4")
    for p in (gen, grade):
        p.add_argument("--course", type=Path, default=COURSE, help="course folder")
    args = parser.parse_args(argv)
    try:
        if args.command == "sync":
            import nbformat

            for path in masters():
                if args.which and assignment_id(path) not in args.which:
                    continue
                nb = nbformat.read(path, as_version=4)
                changed = sync(nb)
                if changed:
                    nbformat.write(nb, path)
                print(f"{assignment_id(path)}: " + (", ".join(changed) or "in sync"))
            return 0
        if args.command == "generate":
            for aid, path in generate(args.course, args.which or None).items():
                print(f"{aid}: {path}")
            return 0
        if not (Path(args.course) / "submitted").is_dir():
            print(f"no submissions: put them in {args.course}/submitted/<student>/"
                  f"{args.assignment}/", file=sys.stderr)
            return 1
        if not generate(args.course, [args.assignment]):  # the gradebook knows the master
            print(f"no master for {args.assignment!r} in {HOMEWORK}", file=sys.stderr)
            return 1
        autograde(args.assignment, args.course)
        feedback(args.assignment, args.course)
        flagged = review(args.assignment, args.course)
        for student, s in sorted(scores(args.assignment, args.course).items()):
            print(f"{student}: {s['total']:g} / {s['max']:g} autograded points"
                  + ("  (REVIEW below)" if student in flagged else ""))
        for student, notes in sorted(flagged.items()):
            for note in notes:
                print(f"REVIEW {student}: {note}")
        print(f"feedback: {Path(args.course) / 'feedback'}/<student>/{args.assignment}/")
        return 0
    except subprocess.CalledProcessError as exc:
        print(f"nbgrader {' '.join(exc.cmd[1:])} failed:\n{exc.stdout}\n{exc.stderr}",
              file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())

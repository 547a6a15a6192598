"""Homework masters, their student versions and tools/make_homework.py.

Kernel starts dominate the run time (about 0.6 s each): one per master (the clean
run and the "every check bites" probes share it) and one per student version.
"""

from __future__ import annotations

import ast
import importlib.util
import os
import re
from pathlib import Path

import nbformat
import pytest
from nbclient import NotebookClient
from nbclient.exceptions import CellExecutionError
from nbformat.v4 import new_code_cell

ROOT = Path(__file__).resolve().parent.parent
_spec = importlib.util.spec_from_file_location("make_homework", ROOT / "tools" / "make_homework.py")
mh = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(mh)

EXPECTED = ["hw1_spring_mass_damper.ipynb", "hw2_longitudinal_approximations.ipynb",
            "hw3_dihedral_weathercock_design.ipynb"]
#: The section notebooks whose "Think" questions each master's answer key answers.
ANSWER_KEYS = {
    "hw1_spring_mass_damper": ["01_spring_mass_damper"],
    "hw2_longitudinal_approximations": ["02_longitudinal_modes", "05_boeing_747_conditions"],
    "hw3_dihedral_weathercock_design": ["03_lateral_modes", "04_root_loci"],
}
MASTERS = mh.masters()
IDS = [p.stem for p in MASTERS]


def kernel_env() -> dict:
    """The environment for kernels: the repository first on PYTHONPATH, so that
    ``import flightdyn`` works whether or not the package is pip-installed."""
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join(
        [str(ROOT)] + ([env["PYTHONPATH"]] if env.get("PYTHONPATH") else []))
    return env


def read(path) -> nbformat.NotebookNode:
    return nbformat.read(path, as_version=4)


def role_cells(nb, role):
    return [(i, c) for i, c in enumerate(nb.cells) if role in mh.tags(c)]


def error_cells(nb):
    return [(i, c) for i, c in enumerate(nb.cells) if c.cell_type == "code"
            and any(o.get("output_type") == "error" for o in c.get("outputs", []))]


@pytest.fixture(scope="module")
def student_dir(tmp_path_factory):
    """Student versions of every master, built once through the CLI."""
    out = tmp_path_factory.mktemp("student")
    assert mh.main(["--out", str(out)]) == 0
    return out


# -- the masters ---------------------------------------------------------------

def test_the_three_masters_exist():
    """hw1-hw3 come first; later assignments (hw4, hw5, ...) follow them."""
    assert [p.name for p in MASTERS][:len(EXPECTED)] == EXPECTED


@pytest.mark.parametrize("path", MASTERS, ids=IDS)
def test_master_structure(path):
    nb = read(path)
    assert mh.check_master(nb) == []
    # committed executed: every cell nbval runs has run, no errors, every check passed
    for i, cell in enumerate(nb.cells):
        if cell.cell_type != "code":
            continue
        if mh.SKIP in mh.tags(cell):
            assert not cell.outputs, f"cell {i}: a stub has outputs in the master"
            continue
        assert cell.execution_count is not None, f"cell {i}: not executed"
    assert error_cells(nb) == []
    for i, cell in role_cells(nb, mh.CHECK):
        text = "".join(o.get("text", "") for o in cell.outputs)
        assert text.startswith("ok  "), f"cell {i}: check did not print ok"
    assert "widgets" not in nb.metadata
    for i, cell in enumerate(nb.cells):  # streams coalesced (stable diffs)
        names = [o.name for o in cell.get("outputs", []) if o.output_type == "stream"]
        assert len(names) == len(set(names)), f"cell {i}: stream outputs not coalesced"


def _answer_names(cell) -> list[str]:
    """Names a stub code cell assigns (its answers)."""
    names = []
    for node in ast.parse(cell.source).body:
        if isinstance(node, ast.Assign):
            for target in node.targets:
                elts = target.elts if isinstance(target, ast.Tuple) else [target]
                names += [e.id for e in elts if isinstance(e, ast.Name)]
    return names


# Kernel-side helper: spoil one answer, run a check's source, restore the answer.
# Spoiling moves every number (x -> x + 0.05 |x| + 0.01: no fixed point), flips a
# bool, changes a string; the check must then fail with an AssertionError.
_PROBE = new_code_cell('''
import copy as _hw_copy
import numpy as _hw_np

def _hw_spoil(x):
    if isinstance(x, (bool, _hw_np.bool_)):
        return not x
    if isinstance(x, str):
        return x + " (wrong)"
    if isinstance(x, (int, float, complex, _hw_np.number, _hw_np.ndarray)):
        return x + 0.05 * abs(x) + 0.01
    if isinstance(x, (list, tuple)):
        return type(x)(_hw_spoil(v) for v in x)
    if isinstance(x, dict):
        return {k: _hw_spoil(v) for k, v in x.items()}
    raise TypeError(f"cannot spoil a {type(x).__name__}")

def _hw_bites(name, source):
    saved = _hw_copy.deepcopy(globals()[name])
    globals()[name] = _hw_spoil(saved)
    try:
        exec(source, globals())
    except AssertionError:
        return True
    except Exception as exc:
        return f"{type(exc).__name__}: {exc}"
    finally:
        globals()[name] = saved
    return False
''')


@pytest.fixture(scope="module")
def master_runs():
    """Each master run once, in one kernel, top to bottom with the stub cells skipped
    (as nbval does). Before a check cell runs, each answer of the stubs since the
    previous check is spoilt in turn and the check's source run against it.

    Returns {path: (executed notebook, [(cell index, answer name, probe result)])}.
    """
    runs = {}
    for path in MASTERS:
        nb = read(path)
        client = NotebookClient(nb, timeout=300, kernel_name="python3",
                                resources={"metadata": {"path": str(path.parent)}})
        pending, probes = [], []
        with client.setup_kernel(env=kernel_env()):
            client.execute_cell(_PROBE, -1)
            for i, cell in enumerate(nb.cells):
                if cell.cell_type != "code":
                    continue
                t = mh.tags(cell)
                if mh.SKIP in t:
                    if mh.STUB in t:
                        pending += _answer_names(cell)
                    continue
                if mh.CHECK in t:
                    assert pending, f"{path.name} cell {i}: a check with no stub before it"
                    for name in pending:
                        probe = new_code_cell(
                            f"print(repr(_hw_bites({name!r}, {cell.source!r})))")
                        client.execute_cell(probe, i)
                        out = "".join(o.get("text", "") for o in probe.outputs)
                        probes.append((i, name, out.strip().splitlines()[-1]))
                    pending = []
                client.execute_cell(cell, i)
        assert pending == [], f"{path.name}: stubs after the last check are never checked"
        runs[path] = (nb, probes)
    return runs


@pytest.mark.parametrize("path", MASTERS, ids=IDS)
def test_master_runs_clean(path, master_runs):
    nb, _ = master_runs[path]
    assert error_cells(nb) == []
    for i, cell in role_cells(nb, mh.STUB):
        assert cell.cell_type == "markdown" or not cell.outputs, f"stub {i} was executed"
    for i, cell in role_cells(nb, mh.CHECK):
        assert "ok  " in "".join(o.get("text", "") for o in cell.outputs), i


@pytest.mark.parametrize("path", MASTERS, ids=IDS)
def test_every_check_rejects_a_wrong_answer(path, master_runs):
    """Each answer, spoilt alone, makes the check that covers it fail."""
    nb, probes = master_runs[path]
    names = [n for _, c in role_cells(nb, mh.STUB) if c.cell_type == "code"
             for n in _answer_names(c)]
    assert [name for _, name, _ in probes] == names
    weak = [(i, name, result) for i, name, result in probes if result != "True"]
    assert weak == [], "a check accepted a wrong answer (False) or crashed (message)"


def run_check_with(path, check_marker: str, injected: str):
    """Run a master (stubs skipped) up to the check cell whose source contains
    ``check_marker``, run ``injected`` (a student's answers), then that check.

    Returns None if the check passed, else the exception name and message."""
    nb = read(path)
    client = NotebookClient(nb, timeout=300, kernel_name="python3",
                            resources={"metadata": {"path": str(path.parent)}})
    with client.setup_kernel(env=kernel_env()):
        for i, cell in enumerate(nb.cells):
            if cell.cell_type != "code" or mh.SKIP in mh.tags(cell):
                continue
            if mh.CHECK in mh.tags(cell) and check_marker in cell.source:
                client.execute_cell(new_code_cell(injected), i)
                try:
                    client.execute_cell(cell, i)
                except CellExecutionError as exc:
                    return f"{exc.ename}: {exc.evalue}"
                return None
            client.execute_cell(cell, i)
    raise AssertionError(f"{path.name}: no check cell with {check_marker!r}")


def _master(stem):
    return next(p for p in MASTERS if p.stem == stem)


def test_hw1_check7_needs_flightdyn():
    """Copying x_hand into the three flightdyn answers (and the student's own a for
    flightdyn's coefficients) no longer passes CHECK 7; the model answer does."""
    copied = ("x_free = x_modal = x_closed = x_hand\n"
              "a_fd = a\n"
              "max_diff = 0.0\n")
    result = run_check_with(_master("hw1_spring_mass_damper"), "# CHECK 7", copied)
    assert result is not None and result.startswith("AssertionError: a_fd")


def test_hw2_accepts_rounded_constants():
    """Right answers computed with g = 32.2 and the table's C_L = 0.680 pass CHECK 3;
    at the old rtol of 1e-4 they failed (wn_lan is 0.08 % high)."""
    rounded = ("wn_ph = np.sqrt(-32.2 * d.Z_u / d.u0)\n"
               "zeta_ph = -d.X_u / (2 * wn_ph)\n"
               "wn_lan = np.sqrt(2) * 32.2 / d.u0\n"
               "zeta_lan = fc['CD'] / (np.sqrt(2) * 0.680)\n")
    path = _master("hw2_longitudinal_approximations")
    assert run_check_with(path, "# CHECK 3", rounded) is None
    strict = rounded + "check = functools.partial(check, rtol=1e-4)\n"
    result = run_check_with(path, "# CHECK 3", "import functools\n" + strict)
    assert result is not None and "wn_ph" in result


# -- the student versions ------------------------------------------------------

@pytest.mark.parametrize("path", MASTERS, ids=IDS)
def test_student_version_content(path, student_dir):
    master, student = read(path), read(student_dir / path.name)
    assert role_cells(student, mh.SOLUTION) == []
    for cell in student.cells:
        if cell.cell_type == "code":
            assert cell.outputs == [] and cell.execution_count is None
            assert "execution" not in cell.metadata
    assert role_cells(student, mh.ANSWER_KEY) == []
    kept = [c for c in master.cells if not mh.tags(c) & mh.INSTRUCTOR_ONLY]
    assert [c.source for c in student.cells] == [c.source for c in kept]
    for role in (mh.STUB, mh.CHECK):
        assert len(role_cells(student, role)) == len(role_cells(master, role)) > 0
    for _, cell in role_cells(student, mh.STUB):
        assert mh.SKIP not in mh.tags(cell)  # a filled-in stub runs under nbval
    nbformat.validate(student)


@pytest.mark.parametrize("path", MASTERS, ids=IDS)
def test_student_version_fails_at_its_first_check(path, student_dir):
    spath = student_dir / path.name
    nb = read(spath)
    with pytest.raises(CellExecutionError) as exc:
        mh.execute(nb, spath.parent, skip_tags=(), env=kernel_env())
    assert exc.value.ename == "AssertionError"
    assert "not answered yet" in exc.value.evalue
    (failed, cell), = error_cells(nb)
    first_check = role_cells(nb, mh.CHECK)[0][0]
    assert mh.CHECK in mh.tags(cell) and failed == first_check
    # everything before it ran, nothing after it
    for i, c in enumerate(nb.cells):
        if c.cell_type == "code":
            assert (c.execution_count is not None) == (i <= failed), i


def _think_numbers(notebook: Path) -> list[int]:
    """Numbers of the chapter-level "Think" questions of a section notebook: the list
    under its '## Think' heading (not a section's own '### Think'), up to the next heading."""
    text = "\n".join(c.source for c in read(notebook).cells if c.cell_type == "markdown")
    think = re.split(r"^## Think\s*$", text, flags=re.M)[1]
    think = re.split(r"^#", think, flags=re.M)[0]
    return [int(n) for n in re.findall(r"^(\d+)\. ", think, flags=re.M)]


def test_answer_key_rules():
    nb = read(MASTERS[0])
    i, key = role_cells(nb, mh.ANSWER_KEY)[0]
    nb.cells.append(nbformat.v4.new_code_cell("print(1)", metadata={"tags": [mh.ANSWER_KEY]}))
    nb.cells.append(nbformat.v4.new_markdown_cell(
        "k", metadata={"tags": [mh.ANSWER_KEY, mh.SOLUTION]}))
    problems = mh.check_master(nb)
    assert any("answer-key cell is code" in p for p in problems)
    assert any("at most one" in p for p in problems)
    assert key.cell_type == "markdown" and mh.ANSWER_KEY in mh.INSTRUCTOR_ONLY


KEYED = [p for p in MASTERS if p.stem in ANSWER_KEYS]


@pytest.mark.parametrize("path", KEYED, ids=[p.stem for p in KEYED])
def test_master_answers_every_think_question(path):
    """Each master ends with an answer key (tag 'answer-key') covering every Think
    question of its section notebooks, labelled '**NN · Think k.**'."""
    keys = role_cells(read(path), mh.ANSWER_KEY)
    assert keys, f"{path.name}: no answer-key cell"
    text = "\n".join(c.source for _, c in keys)
    for name in ANSWER_KEYS[path.stem]:
        numbers = _think_numbers(ROOT / "notebooks" / f"{name}.ipynb")
        assert numbers == list(range(1, len(numbers) + 1)) and numbers, name
        for k in numbers:
            assert f"**{name[:2]} · Think {k}.**" in text, f"{path.name}: {name} Think {k}"


@pytest.mark.parametrize("path", KEYED, ids=[p.stem for p in KEYED])
def test_student_version_has_no_answer_key(path, student_dir):
    """The built student version drops the answer key (and every solution)."""
    master, student = read(path), read(student_dir / path.name)
    key_text = [c.source for _, c in role_cells(master, mh.ANSWER_KEY)]
    assert key_text
    assert role_cells(student, mh.ANSWER_KEY) == [] and role_cells(student, mh.SOLUTION) == []
    sources = [c.source for c in student.cells]
    assert not any(k in sources for k in key_text)
    assert not any("answer key" in s.lower() for s in sources)


def test_cli_writes_what_it_says(tmp_path, capsys):
    assert mh.main(["--out", str(tmp_path), str(MASTERS[0])]) == 0
    out = capsys.readouterr().out
    assert out.startswith("wrote ") and MASTERS[0].name in out
    assert [p.name for p in tmp_path.iterdir()] == [MASTERS[0].name]


def test_cli_rejects_a_missing_notebook(tmp_path, capsys):
    assert mh.main(["--out", str(tmp_path), str(tmp_path / "nope.ipynb")]) == 1
    assert "no such notebook" in capsys.readouterr().err


def test_build_rejects_a_stub_without_its_solution(tmp_path):
    nb = read(MASTERS[0])
    i, _ = role_cells(nb, mh.STUB)[0]
    del nb.cells[i + 1]  # the solution after the first stub
    bad = tmp_path / "hw9_bad.ipynb"
    nbformat.write(nb, bad)
    with pytest.raises(ValueError, match="not followed directly by a solution"):
        mh.build(bad, tmp_path / "out")
    assert not (tmp_path / "out" / bad.name).exists()


def test_check_master_rules():
    nb = nbformat.v4.new_notebook(cells=[
        nbformat.v4.new_code_cell("x = None", metadata={"tags": ["stub"]}),
        nbformat.v4.new_code_cell("x = 1", metadata={"tags": ["solution", "check"]}),
        nbformat.v4.new_markdown_cell("m", metadata={"tags": ["check"]}),
    ])
    problems = mh.check_master(nb)
    assert any("without the 'nbval-skip' tag" in p for p in problems)
    assert any("at most one" in p for p in problems)
    assert any("check cell is markdown" in p for p in problems)
    assert mh.check_master(read(MASTERS[0])) == []

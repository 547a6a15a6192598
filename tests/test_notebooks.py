"""The section notebooks: structure, and proof that nbval catches a changed number.

nbval itself runs every notebook in `make test` (pytest --nbval notebooks); these tests
check what nbval cannot: that the notebooks follow the house rules, and that a change in
the data really makes nbval fail.
"""

import json
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
NOTEBOOKS = sorted((ROOT / "notebooks").glob("0*.ipynb"))
SANITIZE = ROOT / "tests" / "nbval_sanitize.cfg"


def _cells(path):
    return json.loads(path.read_text())["cells"]


def test_five_section_notebooks_exist():
    names = [p.name for p in NOTEBOOKS]
    assert names == [
        "01_spring_mass_damper.ipynb",
        "02_longitudinal_modes.ipynb",
        "03_lateral_modes.ipynb",
        "04_root_loci.ipynb",
        "05_boeing_747_conditions.ipynb",
    ]


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.name)
def test_notebook_house_rules(path):
    cells = _cells(path)
    code = [c for c in cells if c["cell_type"] == "code"]
    first_md = "".join(cells[0]["source"])
    assert first_md.startswith("# "), "opens with a title"
    assert "You will learn" in first_md or "you will learn" in first_md
    assert "README.md" in first_md, "links to the index"
    text = "".join("".join(c["source"]) for c in cells if c["cell_type"] == "markdown")
    assert "## Think" in text
    # committed executed, with no errors or tracebacks
    assert all(c.get("outputs") or not "".join(c["source"]).strip() for c in code if not
               "".join(c["source"]).startswith("%")), "every code cell has output"
    for c in code:
        for o in c["outputs"]:
            assert o["output_type"] != "error"
            assert "Traceback" not in "".join(o.get("text", ""))
    # one backend per notebook; no widget state stored
    magics = {m for c in code for m in re.findall(r"%matplotlib (\w+)", "".join(c["source"]))}
    assert len(magics) <= 1
    assert "widgets" not in json.loads(path.read_text()).get("metadata", {})
    # only explorer cells are exempt from nbval, and each is followed by a checked print
    for i, c in enumerate(code):
        if "nbval-ignore-output" in c.get("metadata", {}).get("tags", []):
            assert "_explorer(" in "".join(c["source"])
            after = code[i + 1]
            src = "".join(after["source"])
            assert ".value =" in src and "print(" in src
            assert "nbval-ignore-output" not in after.get("metadata", {}).get("tags", [])
        # short cells: physics lives in flightdyn
        assert len("".join(c["source"]).splitlines()) <= 15


def test_nbval_catches_a_changed_number(tmp_path):
    """Perturb one coefficient in a copy of the data: nbval must fail on notebook 05."""
    data = tmp_path / "data"
    shutil.copytree(ROOT / "flightdyn" / "data", data)
    toml = data / "b747.toml"
    text = toml.read_text()
    assert "Cm_alpha = -1.146" in text
    toml.write_text(text.replace("Cm_alpha = -1.146", "Cm_alpha = -1.150", 1))  # condition 5
    nb = tmp_path / "05.ipynb"
    shutil.copy(ROOT / "notebooks" / "05_boeing_747_conditions.ipynb", nb)
    env = dict(os.environ, FLIGHTDYN_DATA_DIR=str(data))
    cmd = [sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", "--nbval", str(nb),
           "--nbval-sanitize-with", str(SANITIZE)]
    changed = subprocess.run(cmd, capture_output=True, text=True, env=env, cwd=tmp_path,
                             timeout=300)
    assert changed.returncode == 1, changed.stdout[-2000:]
    assert "mismatch" in changed.stdout.lower()
    assert "-1.1500" in changed.stdout  # the changed table row is what nbval reports

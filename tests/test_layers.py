"""The three layers of flightdyn (docs/DEVELOPING.md): matplotlib is imported only under
flightdyn/plotting/, ipywidgets only under flightdyn/explorers/, and the physics modules
import neither (a static scan of every import statement, top level or inside a function).
"""

from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

import pytest

import flightdyn as fd

PACKAGE = Path(__file__).resolve().parents[1] / "flightdyn"
#: library -> the only subpackage of flightdyn allowed to import it
ONLY_UNDER = {"matplotlib": "plotting", "ipywidgets": "explorers", "ipympl": None,
              "IPython": None}


def _imports(path: Path) -> list[tuple[int, str]]:
    """(line, absolute top-level module) of every import in a file."""
    out = []
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.Import):
            out += [(node.lineno, a.name.split(".")[0]) for a in node.names]
        elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
            out.append((node.lineno, node.module.split(".")[0]))
    return out


def test_the_scan_sees_imports_inside_functions():
    src = "def f():\n    import matplotlib.pyplot as plt\n    from ipywidgets import HTML\n"
    tmp = PACKAGE.parent / "tests" / "_layers_sample.py"
    try:
        tmp.write_text(src)
        assert [m for _, m in _imports(tmp)] == ["matplotlib", "ipywidgets"]
    finally:
        tmp.unlink()


def test_matplotlib_only_under_plotting_ipywidgets_only_under_explorers():
    wrong = []
    for path in sorted(PACKAGE.rglob("*.py")):
        part = path.relative_to(PACKAGE).parts
        sub = part[0] if len(part) > 1 else None
        for line, module in _imports(path):
            if module in ONLY_UNDER and ONLY_UNDER[module] != sub:
                wrong.append(f"{path.relative_to(PACKAGE.parent)}:{line} imports {module}")
    assert not wrong, "\n".join(wrong)


def test_old_modules_are_gone():
    for name in ("widgets", "control_explorer", "fq_explorer", "flightpath_explorer",
                 "plotting", "plot_base", "plot_time", "plot_splane", "plot_levels",
                 "plot_frequency", "plot_flightpath"):
        assert not (PACKAGE / f"{name}.py").exists(), name
    assert fd.plotting.__name__ == "flightdyn.plotting" and fd.explorers.__name__ == \
        "flightdyn.explorers"
    assert not {"widgets", "control_explorer", "fq_explorer"} & set(fd.__all__)


def test_plotting_and_explorers_all_name_what_they_export():
    for pkg in (fd.plotting, fd.explorers):
        for name in pkg.__all__:
            assert hasattr(pkg, name), f"{pkg.__name__}.__all__ names {name}, not defined"
    assert callable(fd.explorers.design_map) and callable(fd.explorers.mode_animation)


@pytest.mark.parametrize("how", ["import flightdyn", "from flightdyn import *"])
def test_import_flightdyn_loads_neither_matplotlib_nor_ipywidgets(how):
    # `import *` too: fd.plotting and fd.explorers are not in __all__ (imported on use)
    code = (f"import sys\n{how}\n"
            "print(sorted(m for m in ('matplotlib', 'ipywidgets', 'scipy') if m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         timeout=60)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "[]"


#: flightdyn's physics entry points: plot code takes their results, it never calls them
PHYSICS_CALLS = {
    "modes", "flying_qualities", "flying_qualities_map", "longitudinal", "lateral",
    "longitudinal_implicit", "lateral_implicit", "spring_mass_damper", "sweep",
    "sweep_with_critical_values", "critical_values", "flight_path", "mode_span",
    "level_regions", "level_boundaries", "free_response", "simulate", "forced_response",
    "transfer_function", "frequency_response", "phasor", "dimensional_derivatives",
    "tracked_modes", "closed_loop_modes", "closed_loop_levels",
}


def _calls(path: Path) -> list[tuple[int, str]]:
    """(line, called name) of every call in a file (``f(...)`` and ``x.f(...)``)."""
    out = []
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.Call):
            f = node.func
            name = f.id if isinstance(f, ast.Name) else f.attr if isinstance(
                f, ast.Attribute) else None
            if name:
                out.append((node.lineno, name))
    return out


def test_the_call_scan_sees_calls():
    tmp = PACKAGE.parent / "tests" / "_calls_sample.py"
    try:
        tmp.write_text("import flightdyn as fd\nx = fd.modes(p)\ny = flying_qualities(fc)\n")
        assert [n for _, n in _calls(tmp)] == ["modes", "flying_qualities"]
    finally:
        tmp.unlink()


def test_plot_code_computes_no_physics():
    """Issue 19: plotting/ draws results; it calls none of the physics entry points
    (no modes(), flying_qualities(), plant builder, sweep or response)."""
    wrong = []
    for path in sorted((PACKAGE / "plotting").glob("*.py")):
        for line, name in _calls(path):
            if name in PHYSICS_CALLS:
                wrong.append(f"{path.relative_to(PACKAGE.parent)}:{line} calls {name}()")
    assert not wrong, "\n".join(wrong)

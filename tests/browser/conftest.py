"""Fixtures for the browser tests: a JupyterLab server and a headless Chromium.

Session-scoped: one server (root dir = a temporary copy of ``notebooks/``) and one browser
for all notebooks. Both are stopped in ``finally`` blocks, pass or fail; teardown then
checks by pid that no process of theirs is left (an error at teardown if one is).

At the end of the session a summary (latencies per explorer, or the reason the test was
skipped) is printed even without ``-s``, and written to ``test-artifacts/browser/``.
"""

from __future__ import annotations

import os
import shutil
import signal
import sys
import threading
import time
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).parent))
from browser_harness import (  # noqa: E402
    ARTIFACTS,
    CHROMIUM_ARGS,
    HARD_LIMIT_S,
    REPO,
    REPORT,
    VIEWPORT,
    Report,
    chromium_executable,
)

# README screenshots are taken at device scale 2 (tick labels readable); timing runs at 1
DEVICE_SCALE = 2 if os.environ.get("FLIGHTDYN_UPDATE_SCREENSHOTS", "") not in ("", "0") else 1
from lab_server import LabServer, _alive  # noqa: E402

# nbval (``make test`` passes --nbval over tests/) must not collect the probe notebook
collect_ignore_glob = ["fixtures/*"]


NOT_ASKED = (
    "not asked for: the browser test runs only with --browser "
    "(pytest tests/browser --browser); `pytest tests` leaves it out"
)


def pytest_addoption(parser):
    # registered here: this conftest is an initial one for `pytest tests/browser --browser`
    # (the Makefile's command); under `pytest tests` the option keeps its default (False)
    try:
        parser.addoption(
            "--browser",
            action="store_true",
            default=False,
            help="run the JupyterLab + Chromium browser test in tests/browser",
        )
    except ValueError:  # already registered by another conftest
        pass


def pytest_configure(config):
    config.addinivalue_line(
        "markers", "browser: drives JupyterLab in headless Chromium (needs /usr/bin/chromium)"
    )


def pytest_collection_modifyitems(config, items):
    """Without --browser every test in tests/browser is skipped, saying why (no browser,
    no server is started)."""
    if config.getoption("browser", default=False):
        return
    here = Path(__file__).parent
    mark = pytest.mark.skip(reason=f"BROWSER TEST SKIPPED: {NOT_ASKED}")
    for item in items:
        if Path(str(item.path)).is_relative_to(here):
            item.add_marker(mark)


@pytest.fixture(scope="session")
def browser_report() -> Report:
    return REPORT


def _skip(reason: str):
    REPORT.skipped = reason
    pytest.skip(f"BROWSER TEST SKIPPED: {reason}")


@pytest.fixture(scope="session")
def chromium_path() -> str:
    path, where = chromium_executable()
    if path is None:
        _skip(f"chromium not found ({where}; apt-get install chromium)")
    try:
        import playwright.sync_api  # noqa: F401
    except ImportError:
        _skip("the playwright package is not installed in this venv")
    return path


@pytest.fixture(scope="module")
def lab_root(tmp_path_factory) -> Path:
    """A temporary copy of notebooks/ (running notebooks never touches the committed ones)."""
    root = tmp_path_factory.mktemp("lab") / "notebooks"
    src = REPO / "notebooks"
    if src.is_dir():
        shutil.copytree(
            src, root, ignore=shutil.ignore_patterns(".ipynb_checkpoints", "build", "__pycache__")
        )
    else:
        root.mkdir()
    return root


class Watchdog:
    """Kills our own processes (by pid) if the session overruns: no hung test run.

    A Playwright call blocked on a hung page returns (with an error) once Chromium is gone,
    so the test then fails instead of hanging; teardown still runs.
    """

    def __init__(self):
        self.kills: list = []
        self.timer: threading.Timer | None = None
        self.fired = False

    def start(self, seconds: float) -> None:
        self.timer = threading.Timer(seconds, self.fire, args=(seconds,))
        self.timer.daemon = True
        self.timer.start()

    def fire(self, seconds: float) -> None:
        self.fired = True
        REPORT.notes.append(f"WATCHDOG: session over {seconds:.0f} s, killed browser and server")
        for kill in list(self.kills):
            try:
                kill()
            except Exception:  # noqa: BLE001 - best effort, in a timer thread
                pass

    def cancel(self) -> None:
        if self.timer is not None:
            self.timer.cancel()


WATCHDOG = Watchdog()


@pytest.fixture(scope="module")
def lab(chromium_path, lab_root, tmp_path_factory):
    """A running JupyterLab server; stopped by pid (process group) at the end, pass or fail."""
    REPORT.start()
    WATCHDOG.start(HARD_LIMIT_S)
    server = LabServer(lab_root, tmp_path_factory.mktemp("labhome"), ARTIFACTS / "jupyter-lab.log")
    WATCHDOG.kills.append(server.kill)
    try:
        t0 = time.monotonic()
        server.start()
        REPORT.notes.append(f"JupyterLab up in {time.monotonic() - t0:.1f} s on port {server.port}")
        yield server
    finally:
        server.stop()
        WATCHDOG.cancel()
        REPORT.stop()
        left = server.left_behind
        assert not left, f"processes left behind by the Lab server: {left}"


def _chromium_pids(user_data_dir: Path) -> list[int]:
    """Chromium processes started with our user-data dir (found by their command line)."""
    pids = []
    for entry in Path("/proc").iterdir() if Path("/proc").is_dir() else []:
        if not entry.name.isdigit():
            continue
        try:
            cmdline = (entry / "cmdline").read_bytes()
        except OSError:
            continue
        if str(user_data_dir).encode() in cmdline and _alive(int(entry.name)):
            pids.append(int(entry.name))
    return pids


def _kill_pids(pids: list[int]) -> None:
    for pid in pids:
        try:
            os.kill(pid, signal.SIGKILL)
        except ProcessLookupError:
            pass


@pytest.fixture(scope="module")
def browser_context(chromium_path, lab, tmp_path_factory):
    """Headless Chromium with a fresh user-data dir; closed at the end, pass or fail."""
    from playwright.sync_api import sync_playwright

    user_data_dir = tmp_path_factory.mktemp("chromium-profile")
    home = tmp_path_factory.mktemp("chromium-home")  # crashpad & co. write under HOME
    env = {**os.environ, "HOME": str(home), "XDG_CONFIG_HOME": str(home / ".config")}
    env["XDG_CACHE_HOME"] = str(home / ".cache")

    def kill_chromium():
        _kill_pids(_chromium_pids(user_data_dir))

    WATCHDOG.kills.insert(0, kill_chromium)
    pw = sync_playwright().start()
    context = None
    try:
        context = pw.chromium.launch_persistent_context(
            user_data_dir,
            executable_path=chromium_path,
            headless=True,
            args=CHROMIUM_ARGS,
            env=env,
            viewport=dict(VIEWPORT),
            device_scale_factor=DEVICE_SCALE,
        )
        context.set_default_timeout(30_000)
        yield context
    finally:
        # closing has been seen to hang once: kill Chromium by pid if it takes > 20 s
        guard = threading.Timer(20.0, kill_chromium)
        guard.daemon = True
        guard.start()
        try:
            if context is not None:
                context.close()
        except Exception as exc:  # noqa: BLE001 - the browser may be gone already
            REPORT.notes.append(f"closing Chromium: {exc}")
        finally:
            pw.stop()
            guard.cancel()
        deadline = time.monotonic() + 5
        while _chromium_pids(user_data_dir) and time.monotonic() < deadline:
            time.sleep(0.1)
        left = _chromium_pids(user_data_dir)
        _kill_pids(left)
        assert not left, f"chromium processes left behind (killed now): {left}"


def pytest_terminal_summary(terminalreporter, exitstatus, config):
    skipped = [r for r in terminalreporter.stats.get("skipped", []) if "tests/browser" in r.nodeid]
    if not REPORT.ran and not REPORT.skipped and not skipped:
        return  # browser tests were not selected
    if skipped and not REPORT.skipped:
        longrepr = skipped[0].longrepr
        REPORT.skipped = longrepr[2] if isinstance(longrepr, tuple) else str(longrepr)
        REPORT.skipped = REPORT.skipped.removeprefix("Skipped: ")
        REPORT.skipped = REPORT.skipped.removeprefix("BROWSER TEST SKIPPED: ")
    REPORT.write()
    terminalreporter.section("browser test")
    for line in REPORT.lines():
        terminalreporter.write_line(line)
    if not REPORT.skipped:
        terminalreporter.write_line(f"  report: {ARTIFACTS.relative_to(REPO)}/report.txt")

"""Shared by conftest.py and test_lab.py: paths, limits, and the session's report."""

from __future__ import annotations

import json
import os
import shutil
import time
from pathlib import Path

from lab_server import REPO

ARTIFACTS = REPO / "test-artifacts" / "browser"
SCREENSHOTS = REPO / "docs" / "screenshots"
PROBE = Path(__file__).parent / "fixtures" / "probe.ipynb"
CHROMIUM_ARGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
]
BUDGET_S = 180.0  # the whole browser test, server start to teardown: checked between steps
HARD_LIMIT_S = BUDGET_S + 40.0  # then a watchdog kills browser and server (by pid)
LATENCY_GOAL_MS = 100.0  # reported
LATENCY_FAIL_MS = 1000.0  # fails the test


def chromium_executable() -> tuple[str | None, str]:
    """(path, where it was looked for): FLIGHTDYN_CHROMIUM, else /usr/bin/chromium, else PATH."""
    override = os.environ.get("FLIGHTDYN_CHROMIUM")
    if override:
        ok = os.path.isfile(override) and os.access(override, os.X_OK)
        return (override if ok else None), f"FLIGHTDYN_CHROMIUM={override}"
    if os.access("/usr/bin/chromium", os.X_OK):
        return "/usr/bin/chromium", "/usr/bin/chromium"
    return shutil.which("chromium"), "/usr/bin/chromium or chromium on PATH"


class Report:
    """What the browser test measured; printed and written at session end."""

    def __init__(self):
        self.started = time.monotonic()
        self.notes: list[str] = []
        self.explorers: list[dict] = []
        self.skipped: str | None = None
        self.ran = False
        self.finished: float | None = None

    def start(self) -> None:
        self.ran = True
        self.started = time.monotonic()
        self.finished = None

    def stop(self) -> None:
        """The browser part is over (its fixtures are torn down with the module)."""
        self.finished = time.monotonic()

    def elapsed(self) -> float:
        return (self.finished or time.monotonic()) - self.started

    def lines(self) -> list[str]:
        if self.skipped:
            return [f"BROWSER TEST SKIPPED: {self.skipped}"]
        out = [f"browser test: {self.elapsed():.1f} s in all (budget {BUDGET_S:.0f} s)"]
        out += [f"  note: {n}" for n in self.notes]
        out.append(
            f"  keypress -> changed pixels, median of the samples (goal <= {LATENCY_GOAL_MS:.0f}"
            f" ms, fail > {LATENCY_FAIL_MS:.0f} ms); in-page = keydown -> ipympl draws"
            " the new frame, timed in the page (no screenshot overhead):"
        )
        for e in self.explorers:
            med = e.get("latency_ms")
            flag = "" if med is None else ("ok" if med <= LATENCY_GOAL_MS else "over goal")
            samples = ", ".join(f"{s:.0f}" for s in e.get("samples_ms", []))
            inpage = e.get("inpage_median_ms")
            out.append(
                f"  {e['notebook']} explorer {e['index']} [{', '.join(e['controls'])}]: "
                + ("not measured" if med is None else f"{med:.0f} ms {flag} ({samples})")
                + ("" if inpage is None else f"; in-page {inpage:.0f} ms")
            )
        if not self.explorers:
            out.append("  (no explorer measured)")
        return out

    def write(self) -> None:
        ARTIFACTS.mkdir(parents=True, exist_ok=True)
        (ARTIFACTS / "report.txt").write_text("\n".join(self.lines()) + "\n")
        data = {
            "skipped": self.skipped,
            "elapsed_s": round(self.elapsed(), 2),
            "notes": self.notes,
            "explorers": self.explorers,
        }
        (ARTIFACTS / "report.json").write_text(json.dumps(data, indent=2) + "\n")


REPORT = Report()

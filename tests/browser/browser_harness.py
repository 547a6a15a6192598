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
# the whole browser test, server start to teardown: checked between steps (a slow, shared
# 2-core machine; 5-7 section notebooks and the baseline)
BUDGET_S = float(os.environ.get("FLIGHTDYN_BROWSER_BUDGET_S", "600"))
HARD_LIMIT_S = BUDGET_S + 60.0  # then a watchdog kills browser and server (by pid)
LATENCY_GOAL_MS = 100.0  # reported (in-page)
RATIO_GOAL = 0.4  # reported: explorer / baseline, keypress -> changed pixels, same run
SETTLE_GOAL_MS = 500.0  # reported: drag release -> figure settled on the final value
LATENCY_FAIL_MS = 5000.0  # a hang guard only: timings are reported, not asserted
VIEWPORT = {"width": 1366, "height": 768}  # a laptop; the file browser stays open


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
        self.baseline: dict | None = None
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
        base = (self.baseline or {}).get("latency_ms")
        out.append(
            f"  viewport {VIEWPORT['width']} x {VIEWPORT['height']}, file browser open."
            " keypress -> changed pixels (screenshots), median; ratio = explorer / baseline"
            f" (goal <= {RATIO_GOAL}); in-page = keydown -> ipympl draws the new frame"
            f" (goal <= {LATENCY_GOAL_MS:.0f} ms); drag = release -> figure settled on the"
            f" final value (goal <= {SETTLE_GOAL_MS:.0f} ms). Reported, not asserted."
        )
        if self.baseline is not None:
            b = self.baseline
            samples = ", ".join(f"{s:.0f}" for s in b.get("samples_ms", []))
            out.append(
                "  baseline (ipywidgets.interact + inline figure, the longitudinal content): "
                + ("not measured" if base is None else f"{base:.0f} ms ({samples})")
                + _drag_text(b)
            )
        for e in self.explorers:
            med = e.get("latency_ms")
            samples = ", ".join(f"{s:.0f}" for s in e.get("samples_ms", []))
            inpage = e.get("inpage_median_ms")
            ratio = "" if not (med and base) else f", ratio {med / base:.2f}"
            fit = e.get("fit")
            out.append(
                f"  {e['notebook']} explorer {e['index']} [{', '.join(e['controls'])}]: "
                + ("not measured" if med is None else f"{med:.0f} ms ({samples}){ratio}")
                + ("" if inpage is None else f"; in-page {inpage:.0f} ms")
                + _drag_text(e)
                + ("" if fit is None else f"; fit {fit['w']} px in {fit['room']} px "
                   + ("ok" if fit["ok"] else "OVERFLOWS"))
            )
        if not self.explorers:
            out.append("  (no explorer measured)")
        return out

    def write(self) -> None:
        ARTIFACTS.mkdir(parents=True, exist_ok=True)
        (ARTIFACTS / "report.txt").write_text("\n".join(self.lines()) + "\n")
        data = {
            "skipped": self.skipped,
            "baseline": self.baseline,
            "elapsed_s": round(self.elapsed(), 2),
            "notes": self.notes,
            "explorers": self.explorers,
        }
        (ARTIFACTS / "report.json").write_text(json.dumps(data, indent=2) + "\n")


def _drag_text(e: dict) -> str:
    d = e.get("drag")
    if not d:
        return ""
    if d.get("settle_ms") is None:
        return f"; drag '{d['control']}': did not settle ({d.get('why', '')})"
    return (f"; drag '{d['control']}' to {d['final']}: settled {d['settle_ms']:.0f} ms "
            f"after release")


REPORT = Report()

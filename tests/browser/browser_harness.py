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
# the whole browser test, server start to teardown: checked between steps. A guard against
# a hang, not the speed goal (150 s a stack; the report prints the total time):
# eight section notebooks and the baseline on a slow, shared 2-core machine took 661 s
# under load, so the guard sits well above that
BUDGET_S = float(os.environ.get("FLIGHTDYN_BROWSER_BUDGET_S", "900"))
HARD_LIMIT_S = BUDGET_S + 60.0  # then a watchdog kills browser and server (by pid)
LATENCY_GOAL_MS = 100.0  # reported (in-page)
RATIO_GOAL = 0.4  # reported: explorer / baseline, keypress -> changed pixels, same run
SETTLE_GOAL_MS = 500.0  # reported: drag release -> figure settled on the final value
LATENCY_MOVES = 3  # median of 3 key presses per explorer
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
        self.times: dict[str, float] = {}  # where the time went [s], summed over notebooks

    def add_time(self, what: str, seconds: float) -> None:
        self.times[what] = self.times.get(what, 0.0) + seconds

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
        if self.times:
            spent = ", ".join(f"{k} {v:.1f} s" for k, v in self.times.items())
            out.append(f"  time: {spent} (explorers = the phases after it, summed)")
        base = (self.baseline or {}).get("latency_ms")
        base_in = (self.baseline or {}).get("inpage_median_ms")
        out.append(
            f"  viewport {VIEWPORT['width']} x {VIEWPORT['height']}, file browser open."
            " in-page = keydown -> the figure's new frame drawn (ipympl's drawImage into"
            " its canvas; the baseline's new <img> loaded), timed in the page, median of"
            f" {LATENCY_MOVES} ArrowRight presses (goal < {LATENCY_GOAL_MS:.0f} ms);"
            " ratio = explorer / baseline, same run"
            f" (goal <= {RATIO_GOAL}); pixels = keypress -> a screenshot differs (with the"
            " screenshot's own cost); drag = release -> the last frame once settled on the"
            f" final value (goal <= {SETTLE_GOAL_MS:.0f} ms). Reported, not asserted."
        )
        if self.baseline is not None:
            b = self.baseline
            out.append(
                "  baseline (ipywidgets.interact + inline figure, the longitudinal content): "
                + _latency_text(b, None, None) + _drag_text(b)
            )
        for e in self.explorers:
            fit = e.get("fit")
            out.append(
                f"  {e['notebook']} explorer {e['index']} [{', '.join(e['controls'])}]: "
                + _latency_text(e, base_in, base)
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
            "times_s": {k: round(v, 2) for k, v in self.times.items()},
            "explorers": self.explorers,
        }
        (ARTIFACTS / "report.json").write_text(json.dumps(data, indent=2) + "\n")


def _latency_text(e: dict, base_in: float | None, base: float | None) -> str:
    """'in-page 85 ms (81, 85, 90), ratio 0.31; pixels 160 ms, ratio 0.45'."""
    inpage, med = e.get("inpage_median_ms"), e.get("latency_ms")
    if inpage is None and med is None:
        return "not measured"
    parts = []
    if inpage is not None:
        samples = ", ".join(f"{s:.0f}" for s in e.get("inpage_ms", []))
        ratio = f", ratio {inpage / base_in:.2f}" if base_in else ""
        parts.append(f"in-page {inpage:.0f} ms ({samples}){ratio}")
    if med is not None:
        ratio = f", ratio {med / base:.2f}" if base else ""
        parts.append(f"pixels {med:.0f} ms{ratio}")
    other = e.get("other_inpage_ms") or {}
    if other:  # the explorer's other sliders, one press each
        parts.append("other sliders in-page: " + ", ".join(
            f"{n} {v:.0f} ms" for n, v in other.items()))
    return "; ".join(parts)


def _drag_text(e: dict) -> str:
    d = e.get("drag")
    if not d:
        return ""
    if d.get("settle_ms") is None:
        return f"; drag '{d['control']}': did not settle ({d.get('why', '')})"
    text = (f"; drag '{d['control']}' to {d['final']}: settled {d['settle_ms']:.0f} ms "
            f"after release")
    if "updates" in d:  # counted in the kernel: Explorer.updates, Explorer.timings
        last = d["last_update_ms"]
        text += (f" ({d['updates']} updates, {d['after_release']} after release; the last "
                 f"took {last.get('compute', 0):.0f} ms compute + "
                 f"{last.get('apply', 0) + last.get('draw', 0):.0f} ms drawing)")
    return text


REPORT = Report()

"""The notebooks as students meet them: JupyterLab in a (headless) browser.

For each section notebook (``notebooks/0*.ipynb``; the probe notebook in
``tests/browser/fixtures/`` when there is none yet, or the paths/globs in the environment
variable ``FLIGHTDYN_BROWSER_NOTEBOOKS``, comma-separated, relative to the repo):

1. open it in JupyterLab, run Run All Cells' command, wait for the kernel to be idle (on
   JupyterLab >= 4.7 one Lab page for all notebooks, :func:`_reusable`: the next notebook
   is opened in it once the current one's checks are done, its widget disposed and its
   kernel shut down; else a page each; with
   ``FLIGHTDYN_BROWSER_OVERLAP=1``, in a page of its own while its untimed checks run);
2. no error output, no unexecuted cell, no widget that failed to render, no page error,
   no console error;
3. no control changed in the kernel by the front end after Run All (beyond float noise):
   what the browser shows must be what the notebook left;
4. for every explorer (``.flightdyn-explorer``): its figure is drawn; every slider
   (``flightdyn-control-<name>``) moves with ArrowRight on its focused handle and takes a
   value typed into its readout; every dropdown takes its next option; each must change
   the readout and the figure's pixels;
5. keydown -> the figure's next frame (in the page) and keypress -> changed pixels
   (screenshots), median of 3 moves per explorer, and drag settle are reported with their
   ratio to the naive ``interact`` baseline of the same run (a hang guard fails);
6. screenshots before/after go to ``test-artifacts/browser/``; with
   ``FLIGHTDYN_UPDATE_SCREENSHOTS=1`` one small PNG per explorer is rewritten in
   ``docs/screenshots/``.

Run: ``.venv/bin/python -m pytest -q -rs -s tests/browser`` (see docs/browser-tests.md).
"""

from __future__ import annotations

import ast
import glob
import io
import json
import os
import re
import shutil
import statistics
import time
from pathlib import Path

import pytest
from browser_harness import (
    ARTIFACTS,
    BUDGET_S,
    LATENCY_FAIL_MS,
    LATENCY_MOVES,
    PROBE,
    REPO,
    SCREENSHOTS,
)

BASELINE = Path(__file__).parent / "fixtures" / "baseline_interact.ipynb"
DRAG_S = 1.3  # the main slider is dragged across its whole range in about this time
DRAG_STEPS = 40
SETTLE_QUIET_SHOTS = 3  # settled = this many identical screenshots in a row
SETTLE_GUARD_S = 15.0  # a hang guard: not settled by then fails

FIGURE_TIMEOUT_S = 10.0  # a figure not drawn (canvas >= 50 x 50 px) by then fails
PIXEL_TIMEOUT_S = 5.0  # a move whose figure has not changed by then fails
UPDATE_SCREENSHOTS = os.environ.get("FLIGHTDYN_UPDATE_SCREENSHOTS", "") not in ("", "0")
# a control whose kernel value the front end changes after Run All fails the test unless 0
STRICT_STATE = os.environ.get("FLIGHTDYN_BROWSER_STRICT_STATE", "1") != "0"
#: Start the next notebook's Run All while this one's untimed checks run (1), or only once
#: they are done (0, the default): on 2 cores the two kernels and pages slowed each other
#: down so much that overlapping took 530 s against 245 s one after the other (one run each,
#: newest stack, idle machine otherwise).
OVERLAP = os.environ.get("FLIGHTDYN_BROWSER_OVERLAP", "0") not in ("", "0")
DOC_SCREENSHOT_WIDTH = 2200  # [px] committed screenshots (device scale 2) wider are scaled


def discover() -> tuple[list[Path], str]:
    """The notebooks to run, and a sentence saying where the list came from."""
    spec = os.environ.get("FLIGHTDYN_BROWSER_NOTEBOOKS", "").strip()
    if spec:
        found: list[Path] = []
        for part in filter(None, (p.strip() for p in spec.split(","))):
            hits = sorted(glob.glob(part if os.path.isabs(part) else str(REPO / part)))
            found += [Path(h) for h in hits if h.endswith(".ipynb")]
        return found, f"FLIGHTDYN_BROWSER_NOTEBOOKS={spec!r}: {len(found)} notebook(s)"
    found = sorted((REPO / "notebooks").glob("0*.ipynb"))
    if found:
        return found, f"{len(found)} section notebook(s) notebooks/0*.ipynb"
    return [PROBE], (
        "no section notebooks (notebooks/0*.ipynb) yet: running the probe "
        "tests/browser/fixtures/probe.ipynb instead"
    )


NOTEBOOKS, SOURCE = discover()


# --- JavaScript run in the page (window.jupyterapp: --LabApp.expose_app_in_browser) -------
JS_STATE = """(path) => {
  const app = window.jupyterapp;
  if (!app || !app.shell) return {ready: false, why: 'no window.jupyterapp'};
  const w = app.shell.currentWidget;
  if (!w || !w.context || w.context.path !== path || !w.sessionContext)
    return {ready: false, why: 'notebook not current'};
  const kernel = w.sessionContext.session && w.sessionContext.session.kernel;
  const prompts = [...w.node.querySelectorAll('.jp-InputPrompt')];
  return {
    ready: !!kernel,
    why: kernel ? '' : 'no kernel',
    status: kernel ? kernel.status : 'none',
    pending: prompts.filter(p => p.textContent.includes('*')).length,
  };
}"""

# JS_STATE polled in the page every 50 ms until the kernel was idle with no cell pending
# ``quiet`` times in a row (``calm``), it died, or ``timeout`` [ms] passed.
JS_WAIT_IDLE = ("async ([path, quiet, timeout]) => {\n  const state = " + JS_STATE + """;
  const t0 = performance.now();
  for (let calm = 0; ;) {
    const s = state(path);
    if (s.status === 'dead' || s.status === 'unknown') return s;
    calm = s.status === 'idle' && !s.pending ? calm + 1 : 0;
    s.calm = calm >= quiet;
    if (s.calm || performance.now() - t0 > timeout) return s;
    await new Promise(done => setTimeout(done, 50));
  }
}""")

JS_CELLS = """() => {
  const w = window.jupyterapp.shell.currentWidget;
  const cells = w.content.model.cells, out = [];
  for (let i = 0; i < cells.length; i++) {
    const c = cells.get(i);
    if (c.type !== 'code') continue;
    out.push({
      index: i,
      count: c.executionCount,
      outputs: c.outputs.toJSON().map(o => ({
        type: o.output_type, name: o.name || '', ename: o.ename || '', evalue: o.evalue || '',
        text: o.output_type === 'stream' ? [].concat(o.text).join('').slice(0, 3000) : '',
        mimes: o.data ? Object.keys(o.data) : [],
      })),
    });
  }
  return out;
}"""

# (within the current notebook: the page has held the notebooks before it)
JS_DOM_ERRORS = """() => {
  const w = window.jupyterapp.shell.currentWidget, root = (w && w.node) || document;
  const stderr = [...root.querySelectorAll(
      '.jp-OutputArea-output[data-mime-type="application/vnd.jupyter.stderr"]')]
    .map(e => e.innerText).filter(t => t.includes('Traceback'));
  const widgetErrors = [...root.querySelectorAll('.jupyter-widgets-error-widget')]
    .map(e => e.innerText.slice(0, 500));
  const views = [...root.querySelectorAll(
      '.jp-OutputArea-output[data-mime-type="application/vnd.jupyter.widget-view+json"]')];
  const unrendered = views.filter(v => !v.querySelector('.jupyter-widgets, .lm-Widget')).length;
  return {stderr, widgetErrors, views: views.length, unrendered};
}"""

# Tag every cell node with its index (the nodes of JupyterLab 4.4's windowed notebook stay
# the same objects while detached) and list the cells holding boxes matching ``sel``. The
# tags of a notebook this page showed before are removed, and the current notebook's node
# is tagged too: the locators look inside it only (JupyterLab 4.4 left a disposed
# notebook's explorer in the page, hidden, where the same cell index found it).
JS_MARK_CELLS = """(sel) => {
  for (const e of document.querySelectorAll('[data-flightdyn-cell], [data-flightdyn-current]')) {
    delete e.dataset.flightdynCell;
    delete e.dataset.flightdynCurrent;
  }
  const current = window.jupyterapp.shell.currentWidget, out = [];
  current.node.dataset.flightdynCurrent = '1';
  const nb = current.content;
  nb.widgets.forEach((w, i) => {
    w.node.dataset.flightdynCell = String(i);
    const n = w.node.querySelectorAll(sel).length;
    if (n) out.push([i, n]);
  });
  return out;
}"""

# Scroll a cell into view through the notebook's own API: JupyterLab 4.4's default
# windowing mode hides cells out of view (display: none), where Playwright cannot scroll.
JS_SCROLL_TO_CELL = """async (i) => {
  const nb = window.jupyterapp.shell.currentWidget.content;
  if (typeof nb.scrollToItem === 'function') await nb.scrollToItem(i, 'start');
  else nb.widgets[i].node.scrollIntoView();
}"""

# Resolves once the page has laid out and painted what the last step changed (a scroll,
# a viewport resize: Lumino handles resize and update requests in the next animation
# frame, the windowed notebook renders the cells now in view in the one after): three
# animation frames, instead of a fixed wait.
JS_LAID_OUT = """() => new Promise(done => {
  let n = 3;
  const next = () => (--n ? requestAnimationFrame(next) : done(true));
  requestAnimationFrame(next);
})"""

# min/max/step/value of a slider, from its noUiSlider instance (aria values are rounded)
JS_SLIDER = """(el) => {
  const t = el.querySelector('.noUi-target');
  const s = t && t.noUiSlider;
  if (!s) return null;
  const v = [].concat(s.get()).map(Number);
  return {min: s.options.range.min, max: s.options.range.max, step: s.options.step || 0,
          value: v[0], values: v, handles: v.length};
}"""


# the box's full size and the notebook's visible area (its scroller)
JS_BOX_NEED = """(el) => {
  const r = el.getBoundingClientRect();
  let right = r.right, bottom = r.bottom;
  for (const e of el.querySelectorAll('*')) {
    const b = e.getBoundingClientRect();
    if (!b.width || !b.height) continue;
    right = Math.max(right, b.right);
    bottom = Math.max(bottom, b.bottom);
  }
  const sc = el.closest('.jp-WindowedPanel-outer') || el.closest('.jp-Notebook') || document.body;
  const v = sc.getBoundingClientRect();
  return {x: r.left, y: r.top, w: right - r.left, h: bottom - r.top, vw: v.right - r.left,
          vh: v.height};
}"""

# Frames drawn into an explorer's figures, counted inside the page (no readback, no
# screenshot): ipympl draws each frame into its canvas with drawImage (that canvas
# context's drawImage is wrapped); an inline figure (the interact baseline) is a new <img>,
# whose load event is its frame. Installed on the box before each move (idempotent).
# ``key``/``keyFrame``: the first keydown after ``arm`` and the first frame after it;
# ``up``: the last mouseup (a drag's release). Times are performance.now() [ms].
# The counting function is defined once as window.__flightdynFrameInfo, so that the
# waits below can poll it inside the page: one round trip a wait, not one a poll.
JS_FRAME_INFO = """
  if (!window.__flightdynFrameInfo) window.__flightdynFrameInfo = (box, arm) => {
    let st = window.__flightdynFrames;
    if (!st) {
      st = window.__flightdynFrames = {n: 0, last: -1e9, key: null, keyFrame: null, up: null};
      document.addEventListener('keydown', e => { if (st.key === null) st.key = e.timeStamp; },
                                true);
      document.addEventListener('pointerup', e => { st.up = e.timeStamp; }, true);
    }
    const frame = () => {
      const t = performance.now();
      st.n += 1;
      st.last = t;
      if (st.key !== null && st.keyFrame === null) st.keyFrame = t;
    };
    let hooked = 0;
    for (const c of box.querySelectorAll('.jupyter-matplotlib-canvas-div canvas')) {
      const g = c.getContext('2d');
      if (!g) continue;
      hooked += 1;
      if (g.__flightdynDrawImage) continue;
      g.__flightdynDrawImage = g.drawImage;
      g.drawImage = function (...args) {
        frame();
        return g.__flightdynDrawImage.apply(this, args);
      };
    }
    const img = (el) => {
      if (el.complete && el.naturalWidth) frame();
      else el.addEventListener('load', frame, {once: true});
    };
    if (!box.__flightdynObserver) {
      box.__flightdynObserver = new MutationObserver(records => {
        for (const r of records) {
          if (r.type === 'attributes' && r.target.tagName === 'IMG') img(r.target);
          for (const el of r.addedNodes || []) {
            if (el.tagName === 'IMG') img(el);
            else if (el.querySelectorAll) el.querySelectorAll('img').forEach(img);
          }
        }
      });
      box.__flightdynObserver.observe(box, {childList: true, subtree: true, attributes: true,
                                            attributeFilter: ['src']});
    }
    hooked += box.querySelectorAll('.widget-output img').length;
    if (arm) { st.key = null; st.keyFrame = null; }
    const w = window.jupyterapp && window.jupyterapp.shell.currentWidget;
    const k = w && w.sessionContext && w.sessionContext.session && w.sessionContext.session.kernel;
    return {n: st.n, last: st.last, now: performance.now(), hooked, key: st.key,
            keyFrame: st.keyFrame, up: st.up, kernel: k ? k.status : 'none',
            connected: box.isConnected};
  };
"""
JS_FRAMES = "(box, arm) => {" + JS_FRAME_INFO + "return window.__flightdynFrameInfo(box, arm); }"

# Waits inside the page, polling the counter every 20 ms: until the kernel is idle and no
# frame came for ``quiet`` ms (or ``timeout`` ms passed; ``calm`` says which) ...
JS_WAIT_QUIET = ("async (box, [quiet, timeout]) => {" + JS_FRAME_INFO + """
  const t0 = performance.now();
  for (;;) {
    const f = window.__flightdynFrameInfo(box, false);
    f.calm = f.now - f.last >= quiet && (f.kernel === 'idle' || f.kernel === 'none');
    if (f.calm || f.now - t0 > timeout) return f;
    await new Promise(done => setTimeout(done, 20));
  }
}""")

# ... and, after a drag, until besides that the status line names the readout's final
# value (``named``; a box without a status line: at once) and the release was seen.
JS_WAIT_SETTLED = ("async (box, [final, quiet, timeout]) => {" + JS_FRAME_INFO + """
  const t0 = performance.now(), plain = (s) => s.replace(/\\u2212/g, '-');
  for (;;) {
    const f = window.__flightdynFrameInfo(box, false);
    const status = box.querySelector('.flightdyn-status');
    f.named = !status || plain(status.innerText).includes(plain(final));
    f.calm = f.named && f.up !== null && f.kernel === 'idle' && f.now - f.last >= quiet;
    if (f.calm || f.now - t0 > timeout) return f;
    await new Promise(done => setTimeout(done, 20));
  }
}""")

# Page-coordinate boxes of an explorer's figures (ipympl canvases, else the inline
# figure's Output), each scrolled into the notebook's view first if it is not wholly in
# it, then three animation frames for the layout: one round trip for what took a
# scroll_into_view_if_needed and a bounding_box per figure.
JS_CLIPS = """async (box) => {
  let figs = [...box.querySelectorAll('.jupyter-matplotlib-canvas-container')];
  if (!figs.length) figs = [...box.querySelectorAll('.widget-output')];
  const sc = box.closest('.jp-WindowedPanel-outer') || box.closest('.jp-Notebook');
  const view = () => {
    const v = sc ? sc.getBoundingClientRect() : {top: 0, left: 0, bottom: innerHeight,
                                                 right: innerWidth};
    return {top: Math.max(v.top, 0), left: Math.max(v.left, 0),
            bottom: Math.min(v.bottom, innerHeight), right: Math.min(v.right, innerWidth)};
  };
  let scrolled = false;
  for (const f of figs) {
    const r = f.getBoundingClientRect(), v = view();
    if (r.top < v.top || r.bottom > v.bottom || r.left < v.left || r.right > v.right) {
      f.scrollIntoView({block: 'nearest', inline: 'nearest'});
      scrolled = true;
    }
  }
  if (scrolled) await new Promise(done => {
    let n = 3;
    const next = () => (--n ? requestAnimationFrame(next) : done(true));
    requestAnimationFrame(next);
  });
  return {connected: box.isConnected,
          clips: figs.map(f => f.getBoundingClientRect())
                     .filter(r => r.width >= 1 && r.height >= 1)
                     .map(r => ({x: r.x, y: r.y, width: r.width, height: r.height}))};
}"""
QUIET_MS = 150.0  # no frame for this long (and the kernel idle): the figure is stable
SETTLE_QUIET_MS = 300.0  # after a drag: settled = no frame for this long, kernel idle


IPYMPL_HINT = (
    "hint: ipympl 0.10 Canvas.send_binary sends raw RGBA instead of PNG while "
    "canvas.syncing_data_url is True (until the kernel has handled the front end's "
    "'initialized' message, i.e. never inside the cell that builds the figure): a "
    "canvas.draw() or blit() there leaves the browser with a broken image and a 4x2 px "
    "canvas. Do the first draw with canvas.draw_idle() while canvas.syncing_data_url."
)


# Values of every flightdyn control in the kernel, as JSON {model id: [name, repr]}: the
# controls of each explorer in the notebook's namespace (public API: Explorer.controls,
# Widget.model_id). A silent user_expression: no output, no execution count, nothing
# added to the user's namespace.
KERNEL_CONTROLS = (
    "__import__('json').dumps({w.model_id: [name, repr(w.value)] "
    "for ex in list(globals().values()) "
    "if isinstance(ex, __import__('flightdyn').explorers.Explorer) "
    "for name, w in ex.controls.items()})"
)
# Each explorer's update count and last update's timings [ms] in the kernel, as JSON
# {id: [updates, {compute, apply, draw}]} (public: Explorer.updates, Explorer.timings):
# before and after a drag, how many updates it took and how many came after the release.
KERNEL_UPDATES = (
    "__import__('json').dumps({str(id(ex)): [ex.updates, {k: round(v * 1e3, 1) "
    "for k, v in ex.timings.items()}] for ex in list(globals().values()) "
    "if isinstance(ex, __import__('flightdyn').explorers.Explorer)})"
)
JS_KERNEL_EXPR = """async (expr) => {
  const k = window.jupyterapp.shell.currentWidget.sessionContext.session.kernel;
  const f = k.requestExecute({code: '', silent: true, store_history: false,
                              user_expressions: {out: expr}});
  const reply = await f.done;
  if (reply.content.status !== 'ok') return 'NOT RUN ' + reply.content.status;
  const r = reply.content.user_expressions.out;
  return r.status === 'ok' ? r.data['text/plain'] : 'ERROR ' + r.ename + ': ' + r.evalue;
}"""


# Run in the page from its first script on (an init script): once Lab shows the notebook
# with its kernel idle, open the file browser (a laptop with the file browser open: the
# explorers must fit beside it), run Run All's command (what Run -> Run All Cells
# runs) and queue, behind the cells, the request for the controls as the notebook leaves
# them (KERNEL_CONTROLS). All in the page, so the test can go on with the notebook before
# this one meanwhile.
JS_AUTORUN = """(path, expr, kernelExpr) => {
  if (window.top !== window) return;
  // loaded_ms: from the page's start (a fresh page) or from this call (a reused page)
  const t0 = document.readyState === 'complete' ? performance.now() : 0;
  const run = window.__flightdynRun = {started: false, loaded_ms: null};
  const tick = () => {
    const app = window.jupyterapp;
    const w = app && app.shell && app.shell.currentWidget;
    const s = w && w.context && w.context.path === path && w.sessionContext &&
      w.sessionContext.session;
    if (!s || !s.kernel || s.kernel.status !== 'idle' || !app.commands.hasCommand(
        'notebook:run-all-cells')) { setTimeout(tick, 100); return; }
    run.loaded_ms = performance.now() - t0;
    app.shell.activateById('filebrowser');
    app.shell.expandLeft();
    run.done = app.commands.execute('notebook:run-all-cells')
      .catch(e => { run.error = String(e); });
    run.asLeft = new Promise(r => setTimeout(r, 0)).then(() => kernelExpr(expr));
    run.started = true;
  };
  tick();
}"""


# Open a notebook in the Lab page that is already up (the document manager's command),
# and dispose of its widget when done: public JupyterLab/Lumino API (docmanager:open,
# DocumentModel.dirty, Widget.dispose); the kernel is then shut down through the REST API.
JS_OPEN = """async (path) => {
  await window.jupyterapp.commands.execute('docmanager:open', {path, factory: 'Notebook'});
}"""
JS_CLOSE = """(path) => {
  const app = window.jupyterapp;
  for (const w of [...app.shell.widgets('main')]) {
    if (w.context && w.context.path === path) { w.context.model.dirty = false; w.dispose(); }
  }
}"""


def _float_noise(a: str, b: str) -> bool:
    """Do two reprs of control values differ by float rounding only (1e-9 relative)?"""
    try:
        x, y = ast.literal_eval(a), ast.literal_eval(b)
    except (ValueError, SyntaxError):
        return False
    xs, ys = (list(v) if isinstance(v, (tuple, list)) else [v] for v in (x, y))
    if len(xs) != len(ys) or not all(isinstance(v, (int, float)) for v in xs + ys):
        return False
    return all(abs(p - q) <= 1e-9 * max(1.0, abs(p), abs(q)) for p, q in zip(xs, ys))


STATE_HINT = (
    "hint: while the cells run, an ipywidgets 8 slider (continuous_update=True) answers each "
    "value the kernel sets with noUiSlider's float-rounded copy (its 'update' event -> "
    "handleSliderChanged when the numbers differ); when the kernel handles such a message "
    "after a later cell has set another value, the stale copy wins. Change the "
    "controls of an explorer that is not displayed, or make the kernel ignore a front-end "
    "value that is float noise of one it set before."
)


def _slug(path: Path) -> str:
    return re.sub(r"[^A-Za-z0-9_.-]+", "-", path.stem)


def _lab_path(notebook: Path, lab_root: Path) -> str:
    """Path of ``notebook`` inside the Lab root (a temporary copy of notebooks/)."""
    nb_dir = REPO / "notebooks"
    if notebook.resolve().is_relative_to(nb_dir.resolve()):
        return notebook.resolve().relative_to(nb_dir.resolve()).as_posix()
    extra = lab_root / "_browser_test"
    extra.mkdir(exist_ok=True)
    shutil.copy(notebook, extra / notebook.name)
    return f"_browser_test/{notebook.name}"


def _parse_numbers(text: str) -> list[float]:
    """The numbers in a readout ("0.20", "\u22120.064 \u2013 0.690": d3 writes U+2212 minus)."""
    nums = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"
    return [float(x) for x in re.findall(nums, text.replace("\u2212", "-"))]


class Page:
    """One notebook opened in Lab: waits, checks and screenshots."""

    def __init__(self, page, lab_path: str):
        self.page = page
        self.path = lab_path

    def state(self) -> dict:
        return self.page.evaluate(JS_STATE, self.path)

    def wait_idle(self, timeout: float = 60.0, quiet: int = 3) -> None:
        """Kernel idle and no cell pending ('[*]'), ``quiet`` polls in a row, 50 ms apart
        (polled in the page, JS_WAIT_IDLE: one round trip)."""
        s = self.page.evaluate(JS_WAIT_IDLE, [self.path, quiet, timeout * 1000.0])
        if s.get("status") in ("dead", "unknown"):
            raise AssertionError(f"kernel {s['status']} while running {self.path}")
        if not s.get("calm"):
            raise AssertionError(f"kernel not idle after {timeout:.0f} s: {s}")

    def wait_run_started(self, timeout: float = 90.0) -> float:
        """Wait until JS_AUTORUN clicked Run All; the page's time to get there [s]."""
        self.page.wait_for_function(
            "() => window.__flightdynRun && window.__flightdynRun.started",
            timeout=timeout * 1000, polling=100)
        return self.page.evaluate("() => window.__flightdynRun.loaded_ms") / 1000.0

    def as_left(self):
        """The controls as the notebook left them (queued by JS_AUTORUN behind the
        cells), or None if the kernel did not run the request (a cell failed: Run All's
        queue, this request included, was aborted)."""
        return self._controls(self.page.evaluate("() => window.__flightdynRun.asLeft"))

    @staticmethod
    def _controls(text: str):
        if text.startswith("NOT RUN"):
            return None
        if text.startswith("ERROR"):
            raise AssertionError(f"asking the kernel for the controls: {text}")
        return json.loads(ast.literal_eval(text))

    def kernel_updates(self) -> dict:
        """{explorer id: [updates, last timings]} in the kernel (KERNEL_UPDATES)."""
        text = self.page.evaluate(JS_KERNEL_EXPR, KERNEL_UPDATES)
        try:
            return json.loads(ast.literal_eval(text))
        except (ValueError, SyntaxError):
            return {}

    def kernel_controls(self):
        """{model id: [control name, repr(value)]} from the kernel (see KERNEL_CONTROLS),
        or None if the kernel did not run the request."""
        return self._controls(self.page.evaluate(JS_KERNEL_EXPR, KERNEL_CONTROLS))

    def errors(self) -> tuple[list[str], list[str]]:
        """(problems, remarks): error outputs, unexecuted cells, widgets not rendered."""
        problems, remarks = [], []
        for cell in self.page.evaluate(JS_CELLS):
            where = f"cell {cell['index']}"
            if cell["count"] is None:
                problems.append(f"{where} was not executed by Run All")
            for o in cell["outputs"]:
                if o["type"] == "error":
                    problems.append(f"{where}: {o['ename']}: {o['evalue']}")
                elif o["type"] == "stream" and o["name"] == "stderr":
                    if "Traceback" in o["text"]:
                        problems.append(f"{where} stderr has a traceback:\n{o['text']}")
                    else:
                        remarks.append(f"{where} stderr: {o['text'].strip()[:300]}")
        dom = self.page.evaluate(JS_DOM_ERRORS)
        problems += [f"traceback shown in an output:\n{t[:2000]}" for t in dom["stderr"]]
        problems += [f"widget failed to render: {t}" for t in dom["widgetErrors"]]
        return problems, remarks

    def wait_widgets_rendered(self, timeout: float = 30.0) -> dict:
        deadline = time.monotonic() + timeout
        while True:
            dom = self.page.evaluate(JS_DOM_ERRORS)
            if not dom["unrendered"] or time.monotonic() > deadline:
                return dom
            time.sleep(0.1)


class Explorer:
    """One ``.flightdyn-explorer`` box (in notebook cell ``cell``); locators are scoped to it."""

    def __init__(self, page, box, index: int, cell: int | None = None):
        self.page = page
        self.box = box
        self.index = index  # 1-based
        self.cell = cell
        self.frames_before: int | None = None  # the page's frame count at wait_stable
        self._element = None  # the box's element, resolved once (see element())

    def element(self):
        """The box's DOM element: a locator is resolved again on every call (tens of ms
        here), a handle once (:meth:`_evaluate` resolves it again if the node went away)."""
        if self._element is None:
            self._element = self.box.element_handle()
        return self._element

    def show(self) -> None:
        """Scroll the explorer's cell into view (the notebook's API), then the box."""
        if self.cell is not None:
            self.page.evaluate(JS_SCROLL_TO_CELL, self.cell)
            self.page.evaluate(JS_LAID_OUT)
        self.box.scroll_into_view_if_needed()

    def controls(self) -> list[tuple[str, object]]:
        """(name, slider view) for each enabled slider in the box, in DOM order.

        A disabled slider (ipywidgets sets the ``disabled`` attribute on its track, e.g.
        the pulse duration while the input is a step) cannot move: it is left out, and
        the report says so."""
        out = []
        sliders = self.box.locator(".widget-slider")
        for i in range(sliders.count()):
            slider = sliders.nth(i)
            names = re.findall(r"flightdyn-control-(\S+)", slider.get_attribute("class") or "")
            name = names[0] if names else f"slider{i + 1}"
            if slider.locator("[disabled]").count():
                print(f"explorer {self.index}: slider {name!r} is disabled; not moved")
                continue
            out.append((name, slider))
        return out

    def _named(self, selector: str, inner: str, kind: str) -> list[tuple[str, object]]:
        """(control name, the ``inner`` element) for each ``selector`` view in the box."""
        out = []
        views = self.box.locator(selector)
        for i in range(views.count()):
            view = views.nth(i)
            names = re.findall(r"flightdyn-control-(\S+)", view.get_attribute("class") or "")
            out.append((names[0] if names else f"{kind}{i + 1}", view.locator(inner)))
        return out

    def dropdowns(self) -> list[tuple[str, object]]:
        """(name, <select>) for each Dropdown in the box."""
        return self._named(".widget-dropdown", "select", "dropdown")

    def checkboxes(self) -> list[tuple[str, object]]:
        """(name, <input type=checkbox>) for each Checkbox in the box (e.g. 'levels')."""
        return self._named(".widget-checkbox", "input", "checkbox")

    def whole(self, path: Path) -> bytes:
        """Screenshot of the whole box, growing the viewport for a moment if it is taller or
        wider than the notebook's visible area (an element screenshot is clipped to it)."""
        need = self.box.evaluate(JS_BOX_NEED)
        vp = self.page.viewport_size
        grow_w = max(0, int(need["w"] - need["vw"]) + 40)
        grow_h = max(0, int(need["h"] - need["vh"]) + 40)
        if grow_w or grow_h:
            self.page.set_viewport_size(
                {"width": vp["width"] + grow_w, "height": vp["height"] + grow_h}
            )
            self.page.evaluate(JS_LAID_OUT)  # Lab relayouts
        try:
            self.show()
            r = self.box.evaluate(JS_BOX_NEED)
            clip = {"x": r["x"], "y": r["y"], "width": r["w"], "height": r["h"]}
            return self.page.screenshot(path=path, clip=clip)
        finally:
            if grow_w or grow_h:
                self.page.set_viewport_size(vp)
                self.page.evaluate(JS_LAID_OUT)

    def clips(self) -> list[dict]:
        """Page-coordinate clips of the explorer's figures, scrolled into view (JS_CLIPS)."""
        return self._evaluate(JS_CLIPS)["clips"]

    def shots(self, clips: list[dict]) -> tuple[bytes, ...]:
        return tuple(self.page.screenshot(clip=c) for c in clips)

    def frames(self, arm: bool = False) -> dict:
        """The page's frame counter for this box (see JS_FRAMES); ``arm``: time the next
        keydown -> frame."""
        return self._evaluate(JS_FRAMES, arm)

    def _evaluate(self, script: str, arg=None):
        """``script(box element, arg)`` in the page; its result says whether the element
        is still in the document (``connected``): if not, once more on the new one."""
        f = self.element().evaluate(script, arg)
        if not f["connected"]:  # the node went away meanwhile: count on the new one
            self._element = None
            f = self.element().evaluate(script, arg)
        return f

    def wait_quiet(self, quiet_ms: float, timeout: float) -> dict:
        """Wait until the kernel is idle and no frame was drawn for ``quiet_ms`` (polled
        in the page, JS_WAIT_QUIET); ``calm`` is False if ``timeout`` [s] ran out first."""
        return self._evaluate(JS_WAIT_QUIET, [quiet_ms, timeout * 1000.0])

    def wait_settled(self, final: str, quiet_ms: float, timeout: float) -> dict:
        """After a drag: wait until the status line names ``final``, the kernel is idle and
        no frame came for ``quiet_ms`` (JS_WAIT_SETTLED); ``calm``/``named`` as found."""
        return self._evaluate(JS_WAIT_SETTLED, [final, quiet_ms, timeout * 1000.0])

    def wait_stable(self, clips, timeout: float = 5.0) -> tuple[bytes, ...]:
        """Screenshots of the figures once they stopped changing: no frame drawn for
        QUIET_MS with the kernel idle (counted in the page), or, where the page counts no
        frame (no canvas, no image), two identical screenshots in a row."""
        f = self.frames()
        self.frames_before = f["n"]
        if f["hooked"]:
            f = self.wait_quiet(QUIET_MS, timeout)
            self.frames_before = f["n"]
            return self.shots(clips)
        deadline, last = time.monotonic() + timeout, self.shots(clips)
        while time.monotonic() < deadline:
            time.sleep(0.05)
            now = self.shots(clips)
            if now == last:
                return now
            last = now
        return last

    def wait_changed(
        self, clips, before, t0: float, timeout: float = PIXEL_TIMEOUT_S
    ) -> tuple[float | None, tuple]:
        """Screenshots until they differ from ``before``: (ms since t0, shots). Where the
        page counts frames, the first screenshot waits for a new frame (no polling)."""
        from playwright.sync_api import TimeoutError as PlaywrightTimeout  # only when it runs

        deadline = t0 + timeout
        n0 = self.frames_before
        if n0 is not None and self.frames()["hooked"]:
            try:
                self.page.wait_for_function(
                    "(n) => window.__flightdynFrames.n > n", arg=n0, polling=10,
                    timeout=max(1.0, (deadline - time.perf_counter()) * 1000.0))
            except PlaywrightTimeout:
                pass  # no frame: the screenshots below decide (and time out)
        while True:
            now = self.shots(clips)
            t = time.perf_counter()
            if now != before:
                return (t - t0) * 1000.0, now
            if t > deadline:
                return None, now
            time.sleep(0.01)  # leave the 2 cores to the kernel and the renderer a moment


def _changed_pixels(a: bytes, b: bytes) -> int:
    from PIL import Image, ImageChops

    ia, ib = (Image.open(io.BytesIO(x)).convert("RGB") for x in (a, b))
    if ia.size != ib.size:
        return ia.size[0] * ia.size[1]
    diff = ImageChops.difference(ia, ib).convert("L").point(lambda v: 255 if v else 0)
    return diff.histogram()[255]


def _save_doc_screenshot(png: bytes, path: Path) -> None:
    from PIL import Image

    img = Image.open(io.BytesIO(png)).convert("RGB")
    if img.width > DOC_SCREENSHOT_WIDTH:
        h = round(img.height * DOC_SCREENSHOT_WIDTH / img.width)
        img = img.resize((DOC_SCREENSHOT_WIDTH, h), Image.Resampling.LANCZOS)
    img = img.quantize(colors=128, method=Image.Quantize.MEDIANCUT, dither=Image.Dither.NONE)
    path.parent.mkdir(parents=True, exist_ok=True)
    img.save(path, optimize=True)


def _finish(driver) -> list[str] | None:
    """Run an explorer's driver (see _drive_explorer) to its next stage: None if it
    paused there, else the problems it found."""
    try:
        next(driver)
    except StopIteration as stop:
        return stop.value or []
    return None


def _drive_explorer(nb: Page, ex: Explorer, stem: str, out_dir: Path, report,
                    baseline: bool = False):
    """Move every control of one explorer; the problems found are the generator's return
    value (``_finish``). It pauses (yields) once, after the timed part (latency and drag),
    so that the next notebook's Run All can start while the rest (every other control)
    is checked: nothing else runs while a timing is taken.

    ``baseline``: the naive ``interact`` notebook: latency and drag only, into
    ``report.baseline``; its width is reported, not checked.
    """
    page, problems = nb.page, []
    phase = {"start": time.monotonic()}
    controls = ex.controls()
    label = f"{stem} explorer {ex.index}"
    entry = {"notebook": stem, "index": ex.index, "controls": [n for n, _ in controls]}
    if baseline:
        report.baseline = entry
    else:
        report.explorers.append(entry)
    if not controls:
        return [f"{label}: no slider (.widget-slider) inside the explorer box"]
    # ipympl sizes its canvas after a kernel round trip, once the view is on screen
    ex.show()
    deadline = time.monotonic() + FIGURE_TIMEOUT_S
    while True:
        clips = ex.clips()
        small = [c for c in clips if c["width"] < 50 or c["height"] < 50]
        if (clips and not small) or time.monotonic() > deadline:
            break
        time.sleep(0.1)
    entry["figure_wait_s"] = round(time.monotonic() - deadline + FIGURE_TIMEOUT_S, 2)
    if not clips:
        return [f"{label}: no figure (.jupyter-matplotlib-canvas-container) inside the box"]
    if small:
        sizes = ", ".join(f"{c['width']:.0f}x{c['height']:.0f}" for c in small)
        ex.box.screenshot(path=out_dir / f"{stem}-explorer{ex.index}-not-drawn.png")
        return [f"{label}: figure not drawn after {FIGURE_TIMEOUT_S:.0f} s (canvas {sizes} px)"]

    ex.show()
    need = ex.box.evaluate(JS_BOX_NEED)
    width, room = need["w"], need["vw"]
    entry["fit"] = {"w": round(width), "room": round(room), "ok": width <= room + 1}
    if width > room + 1 and not baseline:  # issue 12: fits a laptop, file browser open
        problems.append(
            f"{label} is {width:.0f} px wide, the notebook column shows {room:.0f} px of it "
            f"(viewport {page.viewport_size['width']} x {page.viewport_size['height']} px, "
            "file browser open)"
        )
    ex.wait_stable(ex.clips())
    entry["size_px"] = [round(need["w"]), round(need["h"])]
    before_png = ex.whole(out_dir / f"{stem}-explorer{ex.index}-before.png")
    if UPDATE_SCREENSHOTS and entry["notebook"] not in (_slug(PROBE), _slug(BASELINE)):
        _save_doc_screenshot(before_png, SCREENSHOTS / f"{stem}-explorer{ex.index}.png")

    def key_move(name, slider, watch: bool = False, presses: int = 1,
                 record: list | None = None) -> float | None:
        """ArrowRight (ArrowLeft at the top end) on the focused handle; ms to new pixels.

        A latency move (``watch``) is one press that must change the figure within
        PIXEL_TIMEOUT_S; the page then also times keydown -> first frame with changed
        canvas pixels (no screenshot overhead), into ``record`` (default: the latency
        samples). A plain move may take up to ``presses`` presses (one step of a wide
        slider can be less than a pixel).
        """
        readout = slider.locator(".widget-readout")
        handle = slider.locator(".noUi-handle").first
        text0 = readout.inner_text()
        for k in range(1, presses + 1):
            used = k
            info = slider.evaluate(JS_SLIDER)
            handle.focus()  # focusing may scroll: clips are taken afterwards
            top = info and info["value"] >= info["max"] - 1e-12
            key = "ArrowLeft" if top else "ArrowRight"
            clips = ex.clips()
            before = ex.wait_stable(clips)
            if watch:
                ex.frames(arm=True)
            t0 = time.perf_counter()
            page.keyboard.press(key)
            timeout = PIXEL_TIMEOUT_S if presses == 1 else PIXEL_TIMEOUT_S / 2
            ms, after = ex.wait_changed(clips, before, t0, timeout)
            if ms is not None:
                break
        text1 = readout.inner_text()
        if text1 == text0:
            problems.append(f"{label}: {key} on '{name}' did not change the readout ({text0})")
        if ms is None:
            problems.append(
                f"{label}: {presses} x {key} on '{name}' did not change the figure "
                f"(readout {text0} -> {text1}; frames counted in the page: "
                f"{ex.frames_before} -> {ex.frames()['n']})"
            )
            return None
        if used > 1:
            report.notes.append(f"{label}: '{name}' needed {used} key presses to change pixels")
        n = sum(_changed_pixels(a, b) for a, b in zip(before, after))
        if n == 0:
            problems.append(f"{label}: '{name}' screenshots differ but no pixel did")
        if watch:
            f = ex.frames()
            if f["key"] is not None and f["keyFrame"] is not None:
                (inpage if record is None else record).append(f["keyFrame"] - f["key"])
            else:
                report.notes.append(f"{label}: no frame counted in the page after a key press")
        # no wait for the kernel here: the next move starts with wait_stable (kernel idle,
        # no frame for QUIET_MS), which this wait only repeated, 0.1 s a move
        return ms

    def type_value(name, slider) -> None:
        """Type a new value into the readout: Enter must change readout and figure.

        One-handle sliders get a number; range sliders "lo:hi" (what ipywidgets parses).
        """
        info = slider.evaluate(JS_SLIDER)
        readout = slider.locator(".widget-readout")
        if info is None or info["handles"] > 2:
            report.notes.append(f"{label}: '{name}' is not a 1- or 2-handle slider; not typed")
            return
        if readout.get_attribute("contenteditable") != "true":
            entry.setdefault("not_typed", []).append(name)  # a SelectionSlider's label
            return
        lo, hi, step = info["min"], info["max"], info["step"]
        # a FloatLogSlider's noUiSlider works on the exponent: readout shows 10**value
        shown0 = _parse_numbers(readout.inner_text())
        v = info["value"]
        off = bool(shown0) and abs(shown0[0] - v) > 2 * max(step, 1e-9)
        info["log"] = off and abs(v) < 300 and abs(shown0[0] - 10**v) <= 0.01 * abs(10**v)
        if off and not info["log"]:  # a SelectionSlider: the noUiSlider holds the index
            entry.setdefault("not_typed", []).append(name)
            return
        decimals = max(0, -int(f"{step:e}".split("e")[1])) if step else 3

        def snap(x):
            return min(hi, max(lo, lo + round((x - lo) / step) * step)) if step else x

        if info["handles"] == 1:
            v = info["value"]
            target = [snap(lo + (hi - lo) * (0.25 if v > lo + 0.5 * (hi - lo) else 0.75))]
        else:  # move the lower end a quarter of the way to the upper end
            v0, v1 = info["values"]
            target = [snap(v0 + 0.25 * (v1 - v0)), v1]
            if target[0] == v0:
                target = [v0, snap(v1 + 0.25 * (hi - v1))]
        values = [10**x for x in target] if info["log"] else target
        places = decimals + (3 if info["log"] else 0)
        typed = ":".join(f"{x:.{places}f}" for x in values)
        text0 = readout.inner_text()
        readout.click()
        page.keyboard.press("ControlOrMeta+A")
        page.keyboard.type(typed)
        clips = ex.clips()
        before = ex.wait_stable(clips)
        t0 = time.perf_counter()
        page.keyboard.press("Enter")
        ms, after = ex.wait_changed(clips, before, t0)
        text1 = readout.inner_text()
        shown = _parse_numbers(text1)
        tol = [max(step, 1e-9) * (x if info["log"] else 1) for x in values]
        if text1 == text0:
            problems.append(f"{label}: typing {typed} into '{name}' left the readout at {text0}")
        elif len(shown) != len(values) or any(
            abs(a - b) > t for a, b, t in zip(shown, values, tol)
        ):
            problems.append(f"{label}: typed {typed} into '{name}', readout shows {text1}")
        if ms is None:
            problems.append(f"{label}: typing {typed} into '{name}' did not change the figure")
        entry.setdefault("typed_ms", {})[name] = None if ms is None else round(ms, 1)

    def drag(name, slider) -> None:
        """Drag the handle from the low end across the whole range in about DRAG_S s, then
        time release -> the figure settled with the status line naming the readout's final
        value: the last frame the page counted once no frame came for SETTLE_QUIET_MS with
        the kernel idle (where the page counts no frames: SETTLE_QUIET_SHOTS identical
        screenshots)."""
        handle = slider.locator(".noUi-handle").first
        track = slider.locator(".noUi-target").first
        readout = slider.locator(".widget-readout")
        status = ex.box.locator(".flightdyn-status")
        # the last key move drawn and the kernel idle first: its status line and mode table
        # arrive after its frame and may move the slider, which is measured afterwards
        ex.wait_quiet(QUIET_MS, 5.0)
        counts = [nb.kernel_updates()]
        for attempt in (1, 2):  # a drag that did not take the handle along is done again
            handle.scroll_into_view_if_needed()
            clips = ex.clips()
            handle.scroll_into_view_if_needed()
            hb, tb = handle.bounding_box(), track.bounding_box()
            if not hb or not tb:
                problems.append(f"{label}: '{name}' has no visible slider handle to drag")
                return
            y = hb["y"] + hb["height"] / 2
            x0, x1 = tb["x"] - 4, tb["x"] + tb["width"] + 4
            page.mouse.move(hb["x"] + hb["width"] / 2, y)
            page.mouse.down()
            page.mouse.move(x0, y, steps=4)
            t_start = time.perf_counter()
            for k in range(1, DRAG_STEPS + 1):
                page.mouse.move(x0 + (x1 - x0) * k / DRAG_STEPS, y)
                pause = t_start + DRAG_S * k / DRAG_STEPS - time.perf_counter()
                if pause > 0:
                    time.sleep(pause)
            drag_s = time.perf_counter() - t_start
            page.mouse.up()
            t_release = time.perf_counter()
            info = slider.evaluate(JS_SLIDER)  # the handle in the page, not the kernel
            if info is None or info["value"] >= info["max"] - 1e-9 * max(1.0, abs(info["max"])):
                break
            if attempt == 1:
                report.notes.append(f"{label}: the drag of '{name}' left the handle at "
                                    f"{readout.inner_text()}, short of its end: dragged again")
                ex.wait_quiet(QUIET_MS, 5.0)
        counts.append(nb.kernel_updates())  # queued behind the update in flight, if any
        final = readout.inner_text().strip()
        d = {"control": name, "final": final, "drag_s": round(drag_s, 2), "settle_ms": None}
        entry["drag"] = d
        named = not status.count()
        if ex.frames()["hooked"]:
            # frames counted in the page: settled = the status line names the final value,
            # the kernel idle (a busy kernel still has queued values to draw) and no frame
            # for SETTLE_QUIET_MS, polled in the page; the settle time is release -> the
            # last frame
            left = t_release + SETTLE_GUARD_S - time.perf_counter()
            f = ex.wait_settled(final, SETTLE_QUIET_MS, max(left, 0.0))
            named = f["named"]
            if f["calm"]:
                d["settle_ms"] = round(max(0.0, f["last"] - f["up"]), 1)
        else:
            last, t_change, same = None, t_release, 0
            while time.perf_counter() < t_release + SETTLE_GUARD_S:
                if status.count():
                    named = (final.replace("\u2212", "-")
                             in status.inner_text().replace("\u2212", "-"))
                shot = ex.shots(clips)
                t = time.perf_counter()
                if shot != last:
                    last, t_change, same = shot, t, 0
                else:
                    same += 1
                # the kernel idle too: a busy kernel still has queued values to draw
                if named and same >= SETTLE_QUIET_SHOTS and nb.state().get("status") == "idle":
                    d["settle_ms"] = round((t_change - t_release) * 1000.0, 1)
                    break
                time.sleep(0.02)
        if d["settle_ms"] is None:
            d["why"] = (f"status line {status.inner_text()!r} never named {final!r}"
                        if not named else f"figure still changing after {SETTLE_GUARD_S:.0f} s")
            problems.append(f"{label}: drag of '{name}' to {final}: {d['why']}")
        nb.wait_idle(timeout=30, quiet=2)
        counts.append(nb.kernel_updates())
        moved = [k for k, v in counts[2].items() if k in counts[0] and v[0] > counts[0][k][0]]
        if len(moved) == 1:  # the explorer dragged: its updates during and after the drag
            k = moved[0]
            d["updates"] = counts[2][k][0] - counts[0][k][0]
            d["after_release"] = counts[2][k][0] - counts[1].get(k, counts[0][k])[0]
            d["last_update_ms"] = counts[2][k][1]

    def pick_other(name, select) -> None:
        """Choose the next option of a Dropdown: the figure (or at least the box) must change."""
        options = select.locator("option")
        values = [options.nth(i).get_attribute("value") for i in range(options.count())]
        current = select.input_value()
        if len(values) < 2:
            return
        new = values[(values.index(current) + 1) % len(values)] if current in values else values[0]
        select.scroll_into_view_if_needed()
        clips = ex.clips()
        before = ex.wait_stable(clips)
        # the rest of the box by its text (status line, mode table, readouts): only
        # looked at if the figure did not change
        box_before = ex.box.inner_text()
        t0 = time.perf_counter()
        select.select_option(new)
        ms, _ = ex.wait_changed(clips, before, t0)
        nb.wait_idle(timeout=30, quiet=2)
        if ms is None:
            ex.wait_stable(ex.clips())
            if ex.box.inner_text() == box_before:
                problems.append(f"{label}: choosing {new!r} in '{name}' changed nothing")
            else:
                report.notes.append(f"{label}: '{name}' = {new!r} changed the box, not the figure")
        entry.setdefault("dropdown_ms", {})[name] = None if ms is None else round(ms, 1)

    def toggle(name, box_input) -> None:
        """Tick a Checkbox and untick it again: each click must change the figure. The
        'levels' checkbox shades the MIL-F-8785C regions; the status line names the levels."""
        for _ in range(2):
            box_input.scroll_into_view_if_needed()
            clips = ex.clips()
            before = ex.wait_stable(clips)
            t0 = time.perf_counter()
            box_input.click()
            ms, _ = ex.wait_changed(clips, before, t0)
            nb.wait_idle(timeout=30, quiet=2)
            if ms is None:
                problems.append(f"{label}: clicking '{name}' did not change the figure")
            entry.setdefault("checkbox_ms", {}).setdefault(name, []).append(
                None if ms is None else round(ms, 1))
        if name == "levels":
            status = ex.box.locator(".flightdyn-status")
            text = status.inner_text() if status.count() else ""
            if not re.search(r"\bL[123]\b|beyond L3|no category", text):
                problems.append(f"{label}: status line {text!r} names no flying-qualities level")

    def play(view) -> None:
        """Press an animation's Play button: the figure must keep changing while it plays
        (two changes, at least 0.3 s apart), then Pause stops it."""
        buttons = view.locator("button")
        if buttons.count() < 2:
            problems.append(f"{label}: Play control without play/pause buttons")
            return
        view.scroll_into_view_if_needed()
        clips = ex.clips()
        before = ex.wait_stable(clips)
        t0 = time.perf_counter()
        buttons.nth(0).click()  # play
        ms, first = ex.wait_changed(clips, before, t0)
        time.sleep(0.3)
        ms2, _ = ex.wait_changed(clips, first, time.perf_counter()) if ms is not None else (None, 0)
        buttons.nth(1).click()  # pause
        nb.wait_idle(timeout=30, quiet=2)
        entry["play_ms"] = [None if v is None else round(v, 1) for v in (ms, ms2)]
        if ms is None or ms2 is None:
            problems.append(f"{label}: pressing Play did not keep changing the figure")

    # latency on the first one-handle slider (range sliders often update on release only)
    phase["setup"] = time.monotonic()  # figure drawn, fit, the "before" screenshot
    samples, inpage = [], []
    single = [c for c in controls if (c[1].evaluate(JS_SLIDER) or {}).get("handles") == 1]
    lat_name, lat_slider = (single or controls)[0]
    entry["latency_control"] = lat_name
    for _ in range(LATENCY_MOVES):
        ms = key_move(lat_name, lat_slider, watch=True)
        if ms is None:
            break
        samples.append(ms)
    phase["latency"] = time.monotonic()
    drag(lat_name, lat_slider)
    phase["drag"] = time.monotonic()
    entry["samples_ms"] = [round(s, 1) for s in samples]
    entry["latency_ms"] = round(statistics.median(samples), 1) if samples else None
    entry["inpage_ms"] = [round(s, 1) for s in inpage]
    entry["inpage_median_ms"] = round(statistics.median(inpage), 1) if inpage else None
    yield  # the timed part is done: the next notebook may start its Run All now
    ex.show()
    phase["paused"] = time.monotonic()
    for name, slider in [] if baseline else controls:
        if name != lat_name:  # timed in the page too (one press: reported, not a median)
            got: list[float] = []
            key_move(name, slider, watch=True, presses=5, record=got)
            if got:
                entry.setdefault("other_inpage_ms", {})[name] = round(got[-1], 1)
    phase["keys"] = time.monotonic()
    for name, slider in [] if baseline else controls:
        type_value(name, slider)
    phase["typing"] = time.monotonic()
    # the aircraft dropdown last, after the checkboxes: another aircraft has other
    # conditions (one, for most) and its ranges are computed on first use
    drops = [] if baseline else ex.dropdowns()
    for name, select in [d for d in drops if d[0] != "aircraft"]:
        pick_other(name, select)
    phase["dropdowns"] = time.monotonic()
    for name, box_input in [] if baseline else ex.checkboxes():
        toggle(name, box_input)
    phase["checkboxes"] = time.monotonic()
    for name, select in [d for d in drops if d[0] == "aircraft"]:
        pick_other(name, select)
    plays = ex.box.locator(".flightdyn-play")
    for i in range(0 if baseline else plays.count()):
        play(plays.nth(i))
    phase["play"] = time.monotonic()
    # a hang guard for the explorers (the baseline is the reference: reported only)
    if not baseline and entry["latency_ms"] is not None and entry["latency_ms"] > LATENCY_FAIL_MS:
        problems.append(
            f"{label}: keypress -> pixels {entry['latency_ms']:.0f} ms > {LATENCY_FAIL_MS:.0f} ms"
        )
    nb.wait_idle(timeout=30, quiet=2)
    ex.show()
    ex.whole(out_dir / f"{stem}-explorer{ex.index}-after.png")
    phase["after"] = time.monotonic()  # the "after" screenshot
    t_prev = phase.pop("start")
    for k, v in phase.items():
        if k != "paused":  # the other explorers' timed parts, the next notebook's start
            entry.setdefault("phase_s", {})[k] = round(v - t_prev, 2)
            report.add_time(k, v - t_prev)
        t_prev = v
    return problems


@pytest.mark.browser
def test_baseline_interact(lab, lab_root, browser_context, browser_report, request):
    """The naive way, measured in the same run: ``ipywidgets.interact`` redrawing an inline
    figure of the longitudinal explorer's content (tests/browser/fixtures/)."""
    _run_notebook(BASELINE, lab, lab_root, browser_context, browser_report, _next(request),
                  baseline=True)


@pytest.mark.browser
@pytest.mark.parametrize(
    "notebook", NOTEBOOKS or [None], ids=[p.stem for p in NOTEBOOKS] or ["no-notebook"]
)
def test_notebook_in_lab(notebook, lab, lab_root, browser_context, browser_report, request):
    if notebook is None:
        pytest.fail(f"no notebook to run: {SOURCE}")
    if SOURCE not in browser_report.notes:
        browser_report.notes.insert(0, SOURCE)
    _run_notebook(notebook, lab, lab_root, browser_context, browser_report, _next(request))


def _next(request) -> Path | None:
    """The notebook of the test pytest runs after this one (None: none, or the last)."""
    items = request.session.items
    try:
        k = items.index(request.node)
    except ValueError:
        return None
    for item in items[k + 1:k + 2]:
        params = getattr(getattr(item, "callspec", None), "params", {})
        return params.get("notebook")
    return None


class Opened:
    """A notebook opened in Lab, Run All clicked (the kernel runs the cells while the test
    goes on). One Lab page serves every notebook in turn (loading JupyterLab took about
    3 s a notebook): the notebook is opened with the document manager's command and,
    when done, its widget disposed and its kernel shut down before the next one opens.
    With OVERLAP each notebook gets a page of its own (two notebooks at once)."""

    shared = None  # (page, console, page errors): the page every notebook reuses

    def __init__(self, notebook: Path, lab, lab_root: Path, browser_context):
        self.notebook = notebook
        self.lab_path = _lab_path(notebook, lab_root)
        self.t = {"start": time.monotonic()}
        self.error: Exception | None = None
        autorun = (f"({JS_AUTORUN})({json.dumps(self.lab_path)}, "
                   f"{json.dumps(KERNEL_CONTROLS)}, {JS_KERNEL_EXPR})")
        fresh = (OVERLAP or Opened.shared is None or Opened.shared[0].is_closed()
                 or not _reusable(Opened.shared[0]))
        if fresh:
            page = browser_context.new_page()
            console, errors = [], []
            page.on("pageerror", lambda e: errors.append(str(e)))
            page.on("console", lambda m: console.append(f"{m.type}: {m.text}"))
            if not OVERLAP:
                Opened.shared = (page, console, errors)
        else:
            page, console, errors = Opened.shared
        self.page, self._console, self._errors = page, console, errors
        self._from = (len(console), len(errors))  # this notebook's share of the logs
        self.nb = Page(self.page, self.lab_path)
        try:
            if fresh:
                self.page.add_init_script(autorun)
                self.page.goto(lab.url(self.lab_path), wait_until="commit")
            else:
                self.page.evaluate(JS_OPEN, self.lab_path)
                self.page.evaluate(f"() => {autorun}")
        except Exception as exc:  # noqa: BLE001 - raised by the notebook's own test
            self.error = exc

    @property
    def console(self) -> list[str]:
        return self._console[self._from[0]:]

    @property
    def page_errors(self) -> list[str]:
        return self._errors[self._from[1]:]

    def kernel_id(self) -> str | None:
        try:
            return self.page.evaluate(
                "() => { const w = window.jupyterapp.shell.currentWidget; const s = w &&"
                " w.sessionContext && w.sessionContext.session; return s && s.kernel ?"
                " s.kernel.id : null; }")
        except Exception:  # noqa: BLE001 - the page may be gone
            return None

    def close(self, failed: bool) -> None:
        """Dispose of the notebook's widget (unsaved: Run All changed its outputs), or
        close the page if it has one of its own, the notebook failed or the page is not
        reused (:func:`_reusable`)."""
        if (OVERLAP or failed or self.page is not (Opened.shared or (None,))[0]
                or not _reusable(self.page)):
            self.page.close()
            return
        try:
            self.page.evaluate(JS_CLOSE, self.lab_path)
        except Exception:  # noqa: BLE001 - a fresh page for the next notebook then
            self.page.close()


def _reusable(page) -> bool:
    """Does this Lab reuse its page for the next notebook? JupyterLab >= 4.7 does (the
    newest stack). On 4.4 (the oldest) each notebook gets a fresh page: in a reused page
    the next notebook's explorer cell was found holding the previous notebook's mode
    animation explorer, hidden (twice in two full runs, cause not found), which a fresh
    page never showed. Retried with the locators scoped to the current notebook: in the
    reused 4.4 page notebook 02 showed one of its two explorers and 03's box stayed
    hidden (not visible to scroll to), so 4.4 keeps a fresh page. The version is the
    app's public ``JupyterFrontEnd.version``."""
    try:
        version = page.evaluate("() => window.jupyterapp && window.jupyterapp.version")
        major, minor = (int(x) for x in str(version).split(".")[:2])
    except Exception:  # noqa: BLE001 - no app or an unknown version: a fresh page
        return False
    return (major, minor) >= (4, 7)


_OPENED: dict[Path, Opened] = {}


def _open_next(notebook: Path | None, lab, lab_root, browser_context, report) -> None:
    """Open the next notebook and click Run All, unless the budget is used up."""
    if notebook is None or notebook in _OPENED or report.elapsed() > BUDGET_S:
        return
    _OPENED[notebook] = Opened(notebook, lab, lab_root, browser_context)


def _run_notebook(notebook, lab, lab_root, browser_context, report, following=None,
                  baseline=False):
    if report.elapsed() > BUDGET_S:
        pytest.fail(f"browser test budget of {BUDGET_S:.0f} s used up before {notebook.name}")
    stem = _slug(notebook)
    out_dir = ARTIFACTS
    out_dir.mkdir(parents=True, exist_ok=True)
    for old in out_dir.glob(f"{stem}-*"):
        old.unlink()
    if UPDATE_SCREENSHOTS and notebook not in (PROBE, BASELINE):
        for old in SCREENSHOTS.glob(f"{stem}-explorer*.png"):
            old.unlink()

    opened = _OPENED.pop(notebook, None) or Opened(notebook, lab, lab_root, browser_context)
    page, nb, t = opened.page, opened.nb, opened.t
    problems: list[str] = []
    failed = True  # until the checks ran to their end (an exception: a fresh page next)
    try:
        if opened.error is not None:
            raise opened.error
        t["loaded"] = t["start"] + nb.wait_run_started()
        nb.wait_idle(timeout=90)
        t["ran"] = time.monotonic()
        dom = nb.wait_widgets_rendered()
        left = nb.as_left() or {}
        nb.wait_idle(timeout=30)
        settled = nb.kernel_controls() or {}
        for mid, (name, value) in left.items():
            now = settled.get(mid, [name, value])[1]
            if now == value:
                continue
            what = (
                f"after Run All the front end changed control '{name}' in the kernel from "
                f"{value} (as the notebook left it) to {now}"
            )
            if _float_noise(value, now):
                report.notes.append(f"{stem}: {what} (float noise of the slider's steps)")
            elif STRICT_STATE:
                problems.append(what)
            else:
                report.notes.append(f"{stem}: {what} (FLIGHTDYN_BROWSER_STRICT_STATE=0)")
        found, remarks = nb.errors()
        problems += found
        report.notes += [f"{stem}: {r}" for r in remarks]
        if dom["unrendered"]:
            problems.append(f"{dom['unrendered']} of {dom['views']} widget outputs not rendered")

        selector = ".widget-interact" if baseline else ".flightdyn-explorer"
        where = [
            (cell, k)
            for cell, count in page.evaluate(JS_MARK_CELLS, selector)
            for k in range(count)
        ]
        n = len(where)
        if n and not baseline and not left:  # else the state check above compared nothing
            problems.append(f"{n} explorer box(es) but the kernel named no explorer control")
        if n == 0 and dom["views"]:
            problems.append(f"{dom['views']} widget outputs but no .flightdyn-explorer box")
        elif n == 0:
            report.notes.append(f"{stem}: no explorer in this notebook")
        page.screenshot(path=out_dir / f"{stem}-page.png")
        # every explorer's timed part first, then the next notebook starts its Run All,
        # then the rest of every explorer
        paused = []
        for i in range(n):
            if report.elapsed() > BUDGET_S:
                problems.append(f"budget of {BUDGET_S:.0f} s used up at explorer {i + 1}")
                break
            cell, k = where[i]
            box = page.locator(f'[data-flightdyn-current="1"] [data-flightdyn-cell="{cell}"] '
                               f'{selector}').nth(k)
            driver = _drive_explorer(
                nb, Explorer(page, box, i + 1, cell), stem, out_dir, report, baseline
            )
            done = _finish(driver)
            if done is None:
                paused.append(driver)
            else:
                problems += done
        t["timed"] = time.monotonic()
        if OVERLAP:
            _open_next(following, lab, lab_root, browser_context, report)
        t["next"] = time.monotonic()
        for driver in paused:
            problems += _finish(driver) or []
        t["done"] = time.monotonic()
        if not OVERLAP:  # the next notebook opens below, once this kernel is shut down
            t["next"] = t["timed"] = t["done"]
        spent = {
            "Lab + kernel": t["loaded"] - t["start"],
            "run all": t["ran"] - t["loaded"],
            "explorers": t["done"] - t["ran"] - (t["next"] - t["timed"]),
            "next notebook opened": t["next"] - t["timed"],
        }
        for k, v in spent.items():
            report.add_time(k, v)
        report.notes.append(f"{stem}: {n} explorer(s); " + ", ".join(
            f"{k} {v:.1f} s" for k, v in spent.items()))
        problems += [f"page error: {e}" for e in opened.page_errors]
        bad_console = [
            c for c in opened.console
            if c.startswith("error:") and "Failed to load resource" not in c
        ]
        problems += [f"console {c}" for c in bad_console]
        if any(p.startswith("after Run All the front end changed") for p in problems):
            problems.append(STATE_HINT)
        if any("not drawn" in p for p in problems) and any("broken" in c for c in bad_console):
            problems.append(IPYMPL_HINT)
        failed = False
    except Exception:
        page.screenshot(path=out_dir / f"{stem}-failure.png")
        raise
    finally:
        (out_dir / f"{stem}-console.txt").write_text("\n".join(opened.console) + "\n")
        kernel = opened.kernel_id()
        opened.close(failed)
        try:
            lab.shutdown_kernel(kernel)
        except Exception as exc:  # noqa: BLE001 - teardown stops the server anyway
            report.notes.append(f"{stem}: kernel shutdown failed: {exc}")
    if not OVERLAP:
        # only now: a page opened while this kernel was being shut down restored the
        # workspace (this notebook too) and tried to connect to the kernel as it went
        # (JupyterLab 4.4: 'WebSocket ... 404' console errors in the next page)
        t0 = time.monotonic()
        _open_next(following, lab, lab_root, browser_context, report)
        report.add_time("next notebook opened", time.monotonic() - t0)
    if problems:
        pytest.fail(f"{notebook.name} in JupyterLab:\n  " + "\n  ".join(problems), pytrace=False)

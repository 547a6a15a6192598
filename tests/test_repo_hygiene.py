"""The repository stands alone: no tracked file points outside it.

Someone who clones the repository has neither the folder next to it (the course's shared
folder one level up) nor
the machine it was written on (``/work/...``, ``/root/...``, ``/home/<user>/...``). Cite the
course notes by title, chapter and equation/table number instead, and write paths relative
to the repository root.
"""

from __future__ import annotations

import re
import shutil
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent

# a path into the folder next to the repository (with or without the leading ../)
SHARED = re.compile(r"(?:\.\./)+shared/|(?<![\w.\-/])shared/seeds/")
# an absolute path of a machine: /work/, /root/, /home/x/, /Users/x/, C:\Users\x. Not when the
# slash follows a word character, a dot, a dash, a slash or a colon: that is a URL
# ("https://host/home/"), a relative path ("docs/home/") or a file:// URL's own slashes.
MACHINE_PATH = re.compile(
    r"(?<![\w.\-/:])/(?:work|root|home|Users|mnt|srv)/[\w.\-]"
    r"|\b[A-Za-z]:\\(?:Users|home)\\",
)
# the samples below spell the sibling folder in parts, so that this file, which only
# describes the patterns, is not itself a pointer to that folder
UP = ".."
PATTERNS = {"the sibling shared folder": SHARED, "an absolute path": MACHINE_PATH}


def tracked_files(root: Path) -> list[Path]:
    """The files git tracks (or would track: untracked but not ignored) under ``root``."""
    if shutil.which("git") is None or not (root / ".git").exists():
        pytest.skip("not a git checkout (or git not installed): cannot list the tracked files")
    out = subprocess.run(
        ["git", "ls-files", "-z", "--cached", "--others", "--exclude-standard"],
        cwd=root, capture_output=True, check=True,
    ).stdout
    return [root / name for name in out.decode().split("\0") if name and (root / name).is_file()]


def offences(root: Path) -> list[str]:
    """``path:line: what`` for every reference outside the repository."""
    found = []
    for path in tracked_files(root):
        if path.resolve() == Path(__file__).resolve():
            continue  # this file's examples of what is not allowed
        try:
            text = path.read_text(encoding="utf-8")
        except (UnicodeDecodeError, OSError):
            continue  # images and other binary files
        for number, line in enumerate(text.splitlines(), 1):
            for what, pattern in PATTERNS.items():
                match = pattern.search(line)
                if match:
                    rel = path.relative_to(root)
                    found.append(f"{rel}:{number}: {what}: {line.strip()[:120]}")
    return found


def test_no_tracked_file_points_outside_the_repository():
    assert offences(ROOT) == []


@pytest.mark.parametrize("line", [
    f"see {UP}/shared/seeds/notes.txt",
    "tables: shared/seeds/tables-5.3-5.4.md",
    "venv: /work/main/.venv",
    'python = "/root/.pyenv/shims/python3"',
    "(/home/student/notebooks)",
    r"C:\Users\me\flightdyn",
])
def test_patterns_find_outside_references(line):
    assert any(p.search(line) for p in PATTERNS.values()), line


@pytest.mark.parametrize("line", [
    "https://github.com/jupyterhub/repo2docker/blob/HEAD/docs/home/x",
    "flightdyn/data/README.md",
    "tests/browser/fixtures/",
    "/usr/bin/chromium",
    "the notes' shared axes",
    "a name shared by two roots",
])
def test_patterns_leave_ordinary_text_alone(line):
    assert not any(p.search(line) for p in PATTERNS.values()), line

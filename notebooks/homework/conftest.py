"""nbval runs the homework masters: say why the student stubs are skipped.

A master keeps, after each ``solution`` cell, the ``stub`` cell the student version
hands out in its place (tagged ``nbval-skip`` too: in the master the solution has
already done the work). nbval skips such a cell without a reason; this gives one, so
``pytest -rs`` prints it.
"""

import pytest


def pytest_runtest_setup(item):
    options = getattr(item, "options", None)
    if isinstance(options, dict) and options.get("skip"):
        pytest.skip("student stub: the student version's placeholder for the solution "
                    "cell above it (tags 'stub', 'nbval-skip'); the master runs the solution")

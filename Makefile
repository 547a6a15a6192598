# Two commands do everything on a fresh machine with Python 3.11:
#   make lab    set up .venv and open the notebooks in JupyterLab
#   make test   set up .venv and run every test (lint, unit, nbval, browser)
# Instructor's extra:
#   make homework   write student versions of the homework to notebooks/homework/build/

PYTHON ?= $(shell command -v python3.11 || command -v python3)
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed
ROOT_FLAG := $(if $(filter 0,$(shell id -u)),--allow-root,)

.PHONY: setup lab test unit nbval browser homework notebooks bench clean

$(STAMP): requirements.txt requirements-dev.txt pyproject.toml
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -r requirements.txt -r requirements-dev.txt
	touch $(STAMP)

setup: $(STAMP)

# One BLAS thread: the plants are 4x4, and waking BLAS threads costs more than the
# arithmetic (a slider redraw measured about twice as fast in the kernel this way).
lab: setup
	OPENBLAS_NUM_THREADS=1 $(VENV)/bin/jupyter lab --notebook-dir=notebooks $(ROOT_FLAG)

test: setup
	$(VENV)/bin/ruff check flightdyn tests benchmarks tools
	$(PY) -m pytest -p no:cacheprovider -rs tests notebooks \
	    --nbval --nbval-sanitize-with tests/nbval_sanitize.cfg \
	    --ignore=notebooks/homework/build
	$(PY) -m flightdyn modes b747 --condition 2 --axis lateral

unit: setup
	$(PY) -m pytest tests

nbval: setup
	$(PY) -m pytest --nbval notebooks --nbval-sanitize-with tests/nbval_sanitize.cfg \
	    --ignore=notebooks/homework/build

notebooks: setup
	$(PY) tools/execute_notebooks.py

homework: setup
	$(PY) tools/make_homework.py

bench: setup
	for f in benchmarks/bench_*.py; do $(PY) $$f || exit 1; done

clean:
	rm -rf $(VENV) notebooks/homework/build test-artifacts

# The two commands a newcomer needs are `make book` and `make test`.
# Each creates .venv and installs the pinned requirements on first use.

PYTHON ?= $(shell command -v python3.11 || command -v python3)
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed
CHROMIUM := /usr/bin/chromium
NOTEBOOKS := $(wildcard notebooks/*.ipynb)

.PHONY: book test unit nbval browser lab serve bench execute clean

$(STAMP): requirements.txt pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -r requirements.txt
	touch $(STAMP)

# Build the HTML book from the stored notebook outputs, warnings as errors.
book: $(STAMP)
	rm -rf _build/html _build/.doctrees
	$(BIN)/jupyter-book build --all -W --keep-going .
	@echo "Open _build/html/index.html (or run 'make serve')."

# Everything CI runs: unit tests, strict nbval, the book build and the browser test.
test: unit nbval book browser

unit: $(STAMP)
	$(BIN)/python -m pytest tests --ignore=tests/browser --doctest-modules robolib -q

nbval: $(STAMP)
	$(BIN)/python -m pytest --nbval --nbval-current-env --nbval-cell-timeout=300 \
	    --nbval-sanitize-with tests/nbval_sanitize.cfg -p no:randomly -q $(NOTEBOOKS)

$(CHROMIUM):
	@if [ "$$(id -u)" = 0 ]; then apt-get update -qq && apt-get install -y -qq chromium; \
	else echo "The browser test needs Debian's chromium: run 'sudo apt-get install chromium'"; exit 1; fi

browser: $(STAMP) $(CHROMIUM)
	$(BIN)/python -m pytest tests/browser -q

# Re-execute notebooks in place in fresh kernels and store their outputs (NB=notebooks/x.ipynb for one).
execute: $(STAMP)
	$(BIN)/python tools/execute_notebooks.py $(or $(NB),$(NOTEBOOKS))

lab: $(STAMP)
	$(BIN)/jupyter lab notebooks/

serve:
	@test -d _build/html || $(MAKE) book
	$(BIN)/python -m http.server --bind 127.0.0.1 --directory _build/html 8000

bench: $(STAMP)
	$(BIN)/python bench/run.py

clean:
	rm -rf _build

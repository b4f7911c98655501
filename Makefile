# The two commands a newcomer needs are `make book` and `make test`.
# Each creates .venv and installs the pinned requirements on first use.
# Supported: Python 3.11, 3.12 and 3.13.  tools/setup_venv.sh picks the newest
# of python3.13, python3.12, python3.11 and python3 that qualifies;
# `make book PYTHON=python3.12` names one instead.

export PYTHON
VENV := .venv
# pytest on every core (pytest-xdist), a test file or notebook per worker: a notebook's cells share one kernel.
PARALLEL := -n auto --dist loadfile
# The browser tests share no state between tests (each opens its own page), and a few of them (the
# notebooks in JupyterLab) take most of the time: tests, not files, are handed to whichever worker is free.
BROWSER_PARALLEL := -n auto --dist worksteal
BIN := $(VENV)/bin
UV_VERSION := 0.13.15
CHROMIUM := /usr/bin/chromium
NOTEBOOKS := $(wildcard notebooks/*.ipynb)

.PHONY: venv book pdf slides student test unit lockcheck nbval browser lab serve bench mutants mutants-lock execute install-cell lock clean

# Fast when nothing changed; rebuilds .venv when the interpreter differs from the one that made it.
venv:
	@sh tools/setup_venv.sh

# Build the HTML book from the stored notebook outputs, warnings as errors.
book: venv
	rm -rf _build/html _build/.doctrees
	$(BIN)/jupyter-book build --all -W --keep-going .
	@echo "Open _build/html/index.html (or run 'make serve')."

# Everything CI runs: the lock on every supported Python, unit tests, strict nbval,
# the book build, the lecture decks and the browser tests.
test: lockcheck unit nbval book slides pdf browser

# The whole book as one PDF, _build/latex/book.pdf, with Jupyter Book's LaTeX builder (xelatex), then
# a check that every page is in it.  Debian's TeX is installed when missing, as chromium is for the browser test.
TEX_PACKAGES := latexmk texlive-xetex texlive-latex-extra texlive-fonts-recommended texlive-plain-generic \
    fonts-freefont-otf poppler-utils
LATEXMK := /usr/bin/latexmk
$(LATEXMK):
	@if [ "$$(id -u)" = 0 ]; then apt-get update -qq && apt-get install -y -qq $(TEX_PACKAGES); \
	else echo "make pdf needs Debian's TeX: run 'sudo apt-get install $(TEX_PACKAGES)'"; exit 1; fi

pdf: venv $(LATEXMK)
	rm -rf _build/latex && mkdir -p _build
	$(BIN)/jupyter-book build --all --builder pdflatex . > _build/pdf.log 2>&1 || { tail -40 _build/pdf.log; exit 1; }
	$(BIN)/python -m pytest tests/pdf -q
	@echo "The PDF is _build/latex/book.pdf."

# One static reveal.js deck per chapter in _build/slides/, working offline; reveal.js from npm, pinned.
REVEAL := book/slides/node_modules/.package-lock.json
$(REVEAL): book/slides/package-lock.json
	@command -v npm >/dev/null || { echo "make slides needs npm (Node.js): apt-get install npm"; exit 1; }
	cd book/slides && npm ci --no-audit --no-fund --loglevel=error

# The notebooks without their solutions, ready to hand out, in _build/student/.
student: venv
	$(BIN)/python tools/student_edition.py

slides: venv $(REVEAL)
	$(BIN)/python tools/build_slides.py
	@echo "Open _build/slides/<chapter>.slides.html (or serve _build/slides)."

# Asks the package index whether requirements.txt installs on 3.11.0, 3.12 and 3.13.
lockcheck: venv
	$(BIN)/python tools/check_lock.py requirements.txt

unit: venv
	$(BIN)/python -m pytest $(PARALLEL) tests --ignore=tests/browser --ignore=tests/pdf --doctest-modules robolib tools/check_lock.py \
	    tools/student_edition.py tools/build_slides.py tools/mark_slides.py tools/install_cell.py tools/execute_notebooks.py book/_ext/launch_config.py \
	    book/_ext/tagged_math.py bench/mutants.py -q

nbval: venv
	$(BIN)/python -m pytest $(PARALLEL) --nbval --nbval-current-env --nbval-cell-timeout=300 \
	    --nbval-sanitize-with tests/nbval_sanitize.cfg -p no:randomly -q $(NOTEBOOKS)

$(CHROMIUM):
	@if [ "$$(id -u)" = 0 ]; then apt-get update -qq && apt-get install -y -qq chromium; \
	else echo "The browser test needs Debian's chromium: run 'sudo apt-get install chromium'"; exit 1; fi

# axe-core, for the accessibility test only (never shipped in the book): pinned in its package-lock.json.
AXE := tests/browser/axe/node_modules/.package-lock.json
$(AXE): tests/browser/axe/package-lock.json
	@command -v npm >/dev/null || { echo "The accessibility test needs npm (Node.js): apt-get install npm"; exit 1; }
	cd tests/browser/axe && npm ci --no-audit --no-fund --loglevel=error

# The slowest twelve are listed at the end, to show where the run's time goes (CI aims at 15 minutes in all).
browser: venv $(CHROMIUM) $(AXE)
	$(BIN)/python -m pytest $(BROWSER_PARALLEL) tests/browser -q --durations=12

# Re-execute notebooks in place in fresh kernels and store their outputs (NB=notebooks/x.ipynb for one).
execute: venv
	$(BIN)/python tools/execute_notebooks.py $(or $(NB),$(NOTEBOOKS))

# The first cell of every notebook, which installs robolib on Colab from _config.yml's repository.url.
install-cell: venv
	$(BIN)/python tools/install_cell.py

# JupyterLab for a lecture, on this machine only, at the notebooks; works as root (a container, a lab image).
lab: venv
	$(BIN)/jupyter lab --config=tools/lab_config.py

serve:
	@test -d _build/html || $(MAKE) book
	$(BIN)/python -m http.server --bind 127.0.0.1 --directory _build/html 8000

bench: venv
	$(BIN)/python bench/run.py

# Mutation testing of the core modules (slow; not part of make test): kill rates in bench/mutants.json.
mutants: venv
	$(BIN)/python -m pip install --quiet -r tools/mutants.txt
	$(BIN)/python bench/mutants.py $(MODULES)

# Re-resolve tools/mutants.txt (mutmut and what it needs) within the book's lock.
mutants-lock: venv
	$(BIN)/python -m pip install --quiet "uv==$(UV_VERSION)"
	grep -v -e '^-e' -e 'file://' requirements.txt > $(VENV)/constraints.txt
	$(BIN)/uv pip compile --quiet tools/mutants.in -c $(VENV)/constraints.txt --universal --python-version 3.11 \
	    --fork-strategy fewest --custom-compile-command "make mutants-lock" -o tools/mutants.txt

# Re-resolve requirements.txt from requirements.in: one version of each package for
# every supported Python and platform, keeping today's pins where they still fit.
lock: venv
	$(BIN)/python -m pip install --quiet "uv==$(UV_VERSION)"
	$(BIN)/uv pip compile --quiet requirements.in --universal --python-version 3.11 --fork-strategy fewest \
	    --custom-compile-command "make lock" -o requirements.txt $(UPGRADE)
	@echo "Now run 'make test': it checks the new lock on every supported Python."

clean:
	rm -rf _build

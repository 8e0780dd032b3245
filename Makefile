# voxline: `make run` (the main job) and `make test` (the suite) each set up
# their own local .venv; nothing is installed globally.

PYTHON ?= python3
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.voxline-installed
HYPOTHESIS_PROFILE ?= ci
export HYPOTHESIS_PROFILE

.PHONY: run test lint clean bench prove

# Re-install when the packaging or the C sources change.
$(STAMP): pyproject.toml $(wildcard setup.py fast/*.c fast/*.h)
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --disable-pip-version-check --upgrade pip
	$(PY) -m pip install --quiet --disable-pip-version-check -e ".[test,dev,bench,proofs]"
	touch $(STAMP)

run: $(STAMP)
	$(PY) -m voxline demo
	$(PY) -m voxline trace 0 0 0 27 11 4 --paper --table
	$(PY) -m voxline prove --quick --out build/proofs
	$(PY) -m voxline bench --x 100 --no-python

test: $(STAMP)
	$(PY) -m pytest -q
	$(VENV)/bin/ruff check .

# The paper's Table 2 on this machine up to x = 500 (several minutes). The set-up
# installs the bench extra: matplotlib for --plot, scikit-image for the line_nd peer.
bench: $(STAMP)
	mkdir -p build
	$(PY) -m voxline bench --x 100 200 500 --json build/bench.json --plot build/bench.png

# Re-check every z3 lemma and rewrite the committed records (proofs/README.md).
prove: $(STAMP)
	$(PY) -m voxline prove --out proofs/artifacts

lint: $(STAMP)
	$(VENV)/bin/ruff check .

clean:
	rm -rf $(VENV) build *.egg-info .pytest_cache .hypothesis

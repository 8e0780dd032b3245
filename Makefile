# voxline: `make run` (the main job) and `make test` (the suite) each set up
# their own local .venv; nothing is installed globally.

PYTHON ?= python3
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.voxline-installed
HYPOTHESIS_PROFILE ?= ci
export HYPOTHESIS_PROFILE
# pytest-xdist: one worker per core; the z3 tests share one worker, in order
# (tests/conftest.py). Extra arguments: make test PYTEST_ARGS="-k spec".
PYTEST_XDIST ?= -n auto --dist loadgroup
PYTEST_ARGS  ?=

.PHONY: run test test-full test-quick test-ci test-sanitize test-coq test-plants test-hostile test-docs-cli test-dist dist docs lint clean bench prove prove-c test-plants-c

# Re-install when the packaging or the C sources change. pip's own notices (the
# editable-install box) go to the log, shown only when the install fails.
$(STAMP): pyproject.toml $(wildcard setup.py fast/*.c fast/*.h)
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --disable-pip-version-check --upgrade pip
	@echo "installing voxline and its extras into $(VENV) (log: $(VENV)/install.log)"
	$(PY) -m pip install --quiet --disable-pip-version-check -e ".[test,dev,bench,proofs,dask]" \
	  > $(VENV)/install.log 2>&1 || { cat $(VENV)/install.log; exit 1; }
	touch $(STAMP)

# The main job: the definition on the paper's line, the paper's Table 1 as printed,
# the conformance of every implementation, the proof verdicts, then Table 2 (x = 100).
# Each section opens with one sentence saying what it shows (progress goes to
# stderr only on a terminal; the benchmark's targets are in docs/benchmarks.md).
run: $(STAMP)
	@echo "== 1. The definition: the paper's line, and a line with ties, under each of the six tie policies, then every implementation checked against the spec on random lines."
	@$(PY) -m voxline demo
	@echo
	@echo "== 2. The paper's Table 1: its printed algorithm's spans for (0,0,0)-(27,11,4), and how far that line is from the nearest-voxel line."
	@$(PY) -m voxline trace 0 0 0 27 11 4 --paper --table
	@echo
	@echo "== 3. voxline check on the project's own implementations: which tie policies each one conforms to (the paper's algorithm conforms to none)."
	@$(PY) -m voxline check --own --quiet
	@echo
	@echo "== 4. Machine-checked proofs: one or two lemmas per group re-decided by z3 and cvc5 (make prove: all of them)."
	@$(PY) -m voxline prove --quick --out build/proofs
	@echo
	@echo "== 5. The paper's Table 2 at x = 100 on this machine: seconds per kernel beside the paper's (make bench: up to x = 500)."
	@$(PY) -m voxline bench --x 100 --no-python --no-targets

# The whole suite: every test (pure and native paths; fails if the C kernel did
# not build), ruff, then the native tests again under the sanitizers.
test: $(STAMP)
	VOXLINE_REQUIRE_NATIVE=1 VOXLINE_REQUIRE_PROOFS=1 $(PY) -m pytest -q $(PYTEST_XDIST) $(PYTEST_ARGS)
	$(VENV)/bin/ruff check .
	$(MAKE) --no-print-directory test-sanitize
	$(MAKE) --no-print-directory test-coq

# The full forms of the costly cases make test skips or reduces (marked `full`: whole
# default checker runs, the vector regeneration, the z3 re-decisions beyond one per
# group, ...; tests/README.md). .ci/run runs it after make test.
test-full: $(STAMP)
	VOXLINE_FULL=1 VOXLINE_REQUIRE_NATIVE=1 VOXLINE_REQUIRE_PROOFS=1 $(PY) -m pytest -q \
	  $(PYTEST_XDIST) -m full $(PYTEST_ARGS)

# For iteration (< 2 min; hypothesis "dev" profile): the definition, the reference, the
# fast paths (pure and native), the input rules, the docs and a few checker runs; no
# proofs, no sanitizers.
QUICK_TESTS := tests/test_spec_properties.py tests/test_reference.py tests/test_input.py \
  tests/test_fast_differential.py tests/test_fast_input.py tests/test_fast_native.py \
  tests/test_clip_spec.py tests/test_clip_fast.py tests/test_cli.py tests/test_docs.py \
  tests/test_packaging.py tests/test_run.py tests/test_check.py
test-quick: $(STAMP)
	HYPOTHESIS_PROFILE=dev VOXLINE_REQUIRE_NATIVE=1 $(PY) -m pytest -q $(PYTEST_XDIST) \
	  $(QUICK_TESTS) $(PYTEST_ARGS)

# Tools of the dist and docs extras, installed on first use (Python >= 3.11: tomllib).
EXTRA = $(PY) -c "import sys, tomllib; print(chr(10).join(tomllib.load(open('pyproject.toml', 'rb'))['project']['optional-dependencies'][sys.argv[1]]))"
$(VENV)/.extra-%: pyproject.toml $(STAMP)
	$(EXTRA) $* | xargs -d '\n' $(PY) -m pip install --quiet --disable-pip-version-check
	touch $@

# The release files in dist/: the sdist and a manylinux wheel (auditwheel repair:
# the wheel's platform tag names the oldest glibc it runs on). The wheel carries
# the compiled kernels, so it installs and runs them without a compiler.
dist: $(VENV)/.extra-dist
	rm -rf dist build/wheel
	$(PY) -m build --sdist --wheel --outdir build/wheel .
	PATH="$(abspath $(VENV))/bin:$$PATH" $(VENV)/bin/auditwheel repair --wheel-dir dist build/wheel/*.whl
	cp build/wheel/*.tar.gz dist/
	ls -l dist

# The built wheel installed into a fresh venv with CC=false, checked to run its C
# kernels (tests/test_dist.py; about a minute: numpy is installed into the venv).
test-dist: dist
	VOXLINE_DIST_DIR=dist $(PY) -m pytest -q tests/test_dist.py

# docs/ci.md's CI recipes run here on the examples (two full checker runs, minutes).
test-ci: $(STAMP)
	bash docs/ci/local.sh

# The API reference (Sphinx autodoc + napoleon) into build/docs; warnings are errors.
docs: $(VENV)/.extra-docs
	$(VENV)/bin/sphinx-build -W --keep-going -q -b html docs/api build/docs

# The Coq proof of central symmetry and the middle voxel (proofs/coq): coqc, installed
# when missing and possible (root + apt-get), else a visible warning and this step skipped.
test-coq:
	VOXLINE_REQUIRE_COQ=$${VOXLINE_REQUIRE_COQ-1} bash proofs/coq/check.sh

# The whole mutation suite (proofs/plants.py): every planted bug turns its lemma sat,
# every meaning-preserving edit keeps every lemma's verdict. make test runs a subset.
test-plants: $(STAMP)
	VOXLINE_PLANTS=all $(PY) -m pytest -q -p no:xdist tests/test_proofs_plants.py tests/test_real_spec_plants.py

# The hostile-input suite with its slow cases (every signal to every long
# command, floods, hangs): tests/hostile/README.md. make test runs the quick ones.
test-hostile: $(STAMP)
	VOXLINE_HOSTILE=all VOXLINE_HOSTILE_SLOW=1 VOXLINE_FULL=1 $(PY) -m pytest -q tests/hostile

# Every command line of README.md and docs/*.md run, the long ones too (full prove, bench,
# default checker runs: most of an hour); make test runs only the quick ones.
test-docs-cli: $(STAMP)
	VOXLINE_DOCS_CLI=all $(PY) -m pytest -q tests/test_docs.py -k command_line

# Whole default checker runs on every planted defect (tests/test_check_planted.py): each is
# a full `voxline check`, minutes on a loaded 2-core machine, so not in `make test`.
.PHONY: test-planted
test-planted: $(STAMP)
	VOXLINE_PLANTED=all $(PY) -m pytest -q $(PYTEST_XDIST) tests/test_check_planted.py

# The C kernel under AddressSanitizer + UndefinedBehaviorSanitizer: a separate
# copy of the package built into build/sanitize (-fno-wrapv: signed overflow is
# reported, not defined away), loaded ahead of the editable install
# (--import-mode=append, and the pytest script, which does not put the working
# directory first on sys.path), running the native-path differential tests.
SANITIZE_DIR   := build/sanitize
SANITIZE_FLAGS := -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -fno-wrapv -g
test-sanitize: $(STAMP)
	rm -rf $(SANITIZE_DIR)
	CFLAGS="$(SANITIZE_FLAGS)" LDFLAGS="$(SANITIZE_FLAGS)" VOXLINE_REQUIRE_NATIVE=1 \
	  $(PY) -m pip install --quiet --no-deps --target $(SANITIZE_DIR) .
	PYTHONPATH=$(SANITIZE_DIR) VOXLINE_REQUIRE_NATIVE=1 VOXLINE_EXHAUSTIVE_R=24 \
	  VOXLINE_EXPECT_NATIVE_FROM=$(abspath $(SANITIZE_DIR)) \
	  LD_PRELOAD="$$(gcc -print-file-name=libasan.so) $$(gcc -print-file-name=libubsan.so)" \
	  ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
	  $(VENV)/bin/pytest -q -p no:cacheprovider --import-mode=append --capture=sys -k native \
	  $(PYTEST_XDIST) \
	  tests/test_fast_native.py tests/test_fast_differential.py tests/test_fast_exhaustive.py \
  tests/test_clip_fast.py tests/test_raster.py tests/test_fast_native_lanes.py \
  tests/test_walk_fast.py tests/test_volume_fast.py tests/test_volume_family.py \
  tests/test_real_fast.py

# The paper's Table 2 on this machine up to x = 500 (several minutes). The set-up
# installs the bench extra: matplotlib for --plot, scikit-image for the line_nd peer.
bench: $(STAMP)
	mkdir -p build
	$(PY) -m voxline bench --x 100 200 500 --json build/bench.json --plot build/bench.png

# Re-check every z3 lemma and rewrite the committed records (proofs/README.md).
prove: $(STAMP)
	$(PY) -m voxline prove --out proofs/artifacts

# Frama-C/WP on the C kernels (proofs/c/README.md): rewrites proofs/c/records/*.json
# (apt-get install -y frama-c-base z3; Why3 finds z3 with `why3 config detect`).
prove-c:
	test -f $$HOME/.why3.conf || why3 config detect > /dev/null
	python3 proofs/c/prove.py

# The C mutation test: each planted bug in a copy of the kernels makes WP fail.
test-plants-c:
	test -f $$HOME/.why3.conf || why3 config detect > /dev/null
	python3 proofs/c/plants.py

lint: $(STAMP)
	$(VENV)/bin/ruff check .

clean:
	rm -rf $(VENV) build dist *.egg-info .pytest_cache .hypothesis

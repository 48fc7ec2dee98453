PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed
DOCS_STAMP := $(VENV)/.installed-docs

.PHONY: venv test docs regenerate bench run clean

venv: $(STAMP)

# Made once, and reinstalled whenever pyproject.toml (the dependencies) changes.
$(STAMP): pyproject.toml
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e '.[test,fem,fem3d,dask,derive]'
	touch $(STAMP)

test: $(STAMP)
	$(BIN)/python -m ruff check .
	# one BLAS thread per worker: the workers already fill the cores, and a second thread
	# per small matrix solve only spins (the suite took 10% longer with it on 2 cores)
	# a hash seed other than regenerate's 0: the drift check then also proves the seed does not matter
	PYTHONHASHSEED=12345 OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 $(BIN)/python -m pytest -q -n auto --dist loadgroup

# The site from docs/ and the docstrings, into docs/_build/html; every warning an error. -E
# rereads every page: an incremental build would not repeat the warnings of unchanged ones.
docs: $(DOCS_STAMP)
	$(BIN)/python -m sphinx -E -W --keep-going -q -b html docs docs/_build/html

$(DOCS_STAMP): $(STAMP)
	$(BIN)/python -m pip install --quiet -e '.[test,fem,fem3d,dask,derive,docs]'
	touch $(DOCS_STAMP)

regenerate: $(STAMP)
	PYTHONHASHSEED=0 $(BIN)/python -m beamgen.codegen.regenerate

bench: $(STAMP)
	$(BIN)/python -m pip install --quiet -e '.[test,fem,fem3d,dask,derive,bench]'
	$(BIN)/python benchmarks/run.py
	OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 $(BIN)/python benchmarks/search_floor.py
	OMP_NUM_THREADS=1 MKL_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1 $(BIN)/python benchmarks/plate_vs_fem3d.py
	$(BIN)/python benchmarks/fem_study.py
	$(BIN)/python benchmarks/fem_count.py

clean:
	rm -rf $(VENV) .pytest_cache docs/_build

run: $(STAMP)
	$(BIN)/beamgen solve --modes 24 --paper-table --verify

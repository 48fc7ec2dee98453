PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: venv test regenerate bench run clean

venv: $(STAMP)

# Built once; after changing the dependencies in pyproject.toml run `make clean venv`.
$(STAMP):
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e '.[test]'
	touch $(STAMP)

test: $(STAMP)
	$(BIN)/python -m pytest -q

regenerate: $(STAMP)
	PYTHONHASHSEED=0 $(BIN)/python -m beamgen.codegen.regenerate

bench: $(STAMP)
	$(BIN)/python -m pip install --quiet -e '.[test,bench]'
	$(BIN)/python benchmarks/run.py

clean:
	rm -rf $(VENV) .pytest_cache

run: $(STAMP)
	$(BIN)/beamgen solve --modes 24 --paper-table

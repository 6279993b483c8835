# make demo  — set up and run the built-in simulated survey
# make test  — set up and run every check (ruff, mypy, pytest)
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: setup system demo test lint typecheck pytest bench clean

setup: system $(STAMP)

system:
	@scripts/setup-system.sh

$(STAMP): pyproject.toml
	@test -f $(BIN)/python || scripts/check-disk.sh $(VENV)
	@test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	@$(BIN)/python -m pip install -q --upgrade pip
	@$(BIN)/python -m pip install -q -e '.[agent,host,dev]'
	@touch $(STAMP)

demo: setup
	$(BIN)/roverscan demo

lint: setup
	$(BIN)/ruff check host tests bench
	$(BIN)/ruff format --check host tests bench

typecheck: setup
	$(BIN)/mypy

pytest: setup
	@$(BIN)/python -m pytest; rc=$$?; if [ $$rc -eq 5 ]; then echo "no tests collected"; exit 0; fi; exit $$rc

test: lint typecheck pytest

bench: setup
	$(BIN)/python bench/corridor_demo.py

clean:
	rm -rf $(VENV) survey-out .pytest_cache .mypy_cache .ruff_cache

# Quick start:  make demo  (set up, then generate and validate C for the shipped UR5-like arm)
#               make test  (set up, then run every test)
PYTHON ?= python3
VENV   ?= .venv
BIN     = $(VENV)/bin
STAMP   = $(VENV)/.installed

.PHONY: demo test venv clean generate check-generated firmware budget

$(STAMP): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e '.[test]'
	touch $(STAMP)

venv: $(STAMP)

demo: $(STAMP)
	$(BIN)/tripgen info tripgen/robots/ur5.urdf
	$(BIN)/tripgen generate tripgen/robots/ur5.urdf --name ur5 --out build/demo/ur5 --validate

test: $(STAMP)
	$(BIN)/python -m pytest -q

# regenerate the committed C of the example robots / fail if it is stale
generate: $(STAMP)
	$(BIN)/python -m tripgen.robots.examples generated

check-generated: $(STAMP)
	$(BIN)/python -m tripgen.robots.examples generated --check

# the generated C on the host (ASan/UBSan, valgrind) and on Cortex-M4F/M7 under qemu
firmware: $(STAMP)
	$(BIN)/python firmware_tests/build.py all

# code size, stack and instructions per call on the M4F and M7 -> firmware_tests/BUDGET.md
budget: $(STAMP)
	cd firmware_tests && ../$(BIN)/python budget.py

clean:
	rm -rf $(VENV) build *.egg-info

# Quick start:  make demo  (set up, then generate and validate C for the shipped UR5-like arm)
#               make test  (set up, then run every test)
PYTHON ?= python3
VENV   ?= .venv
BIN     = $(VENV)/bin
STAMP   = $(VENV)/.installed

.PHONY: demo test test-quick venv clean generate check-generated firmware fuzz budget misra bench bench-smoke

$(STAMP): pyproject.toml Makefile
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	@# setuptools' note that an install is editable is information, not a warning about the project
	PYTHONWARNINGS="ignore:Editable installation" $(BIN)/python -m pip install --quiet -e '.[test]'
	@# an editable install installs no package config: this one finds the venv's program and
	@# the checkout's glue, so find_package(tripgen) works with -DCMAKE_PREFIX_PATH=<clone>/.venv
	@# an editable install's finder comes after the folders on sys.path, so a clone named tripgen
	@# beside a script would be imported as an empty namespace package: this .pth (read after
	@# setuptools' own, by name) puts the finder first
	echo "import sys; [sys.meta_path.insert(0, sys.meta_path.pop(sys.meta_path.index(f))) for f in list(sys.meta_path) if getattr(f, '__module__', '').startswith('__editable___tripgen_')]" \
	    > $$($(BIN)/python -c 'import sysconfig; print(sysconfig.get_path("purelib"))')/tripgen_finder_first.pth
	mkdir -p $(VENV)/share/tripgen/cmake
	sed 's|"$${CMAKE_CURRENT_LIST_DIR}/tripgen.cmake"|"$(CURDIR)/templates/glue/tripgen.cmake"|' \
	    templates/glue/tripgenConfig.cmake > $(VENV)/share/tripgen/cmake/tripgenConfig.cmake
	touch $(STAMP)

venv: $(STAMP)

demo: $(STAMP)
	$(BIN)/tripgen info tripgen/robots/ur5.urdf
	$(BIN)/tripgen generate tripgen/robots/ur5.urdf --name ur5 --out build/demo/ur5 --validate

# one worker per core: the firmware, fuzz and validation tests are independent compiles
test: $(STAMP)
	$(BIN)/python -m pytest -q -n auto

# the quick tier: every test not marked slow (no firmware builds, qemu, cppcheck, wheels, corpora)
test-quick: $(STAMP)
	$(BIN)/python -m pytest -q -n auto -m "not slow"

# regenerate the committed C of the example robots / fail if it is stale
generate: $(STAMP)
	$(BIN)/python -m tripgen.robots.examples generated
	$(BIN)/python -m tripgen.codegen.api_doc docs/c-api.md

check-generated: $(STAMP)
	$(BIN)/python -m tripgen.robots.examples generated --check
	$(BIN)/python -m tripgen.codegen.api_doc docs/c-api.md --check

# the generated C on the host (ASan/UBSan, valgrind) and on Cortex-M4F/M7 under qemu
firmware: $(STAMP)
	$(BIN)/python firmware_tests/build.py all

# the fuzzing harness, longer than the test suite runs it
fuzz: $(STAMP)
	$(BIN)/python firmware_tests/build.py fuzz --calls 2000000

# code size, stack and instructions per call on the M4F and M7 -> firmware_tests/BUDGET.md
budget: $(STAMP)
	cd firmware_tests && ../$(BIN)/python budget.py

# cppcheck's MISRA C:2012 addon on generated/ and the firmware kit -> firmware_tests/MISRA.md
# (apt-get install cppcheck; the tests run it with --check)
misra: $(STAMP)
	$(BIN)/python firmware_tests/misra.py

clean:
	rm -rf $(VENV) build *.egg-info

# tripgen beside TriP 1.0.4, ikpy and Pinocchio -> benchmarks/RESULTS.md, benchmarks/ik_times.png,
# benchmarks/python_side.md (FK and Jacobian calls from Python) and benchmarks/wrappers.md (each
# tripgen.load call beyond its raw cffi call, beside EAIK's, ik-geo's and Pinocchio's),
# in a separate venv (the peers never enter tripgen's own dependencies; trip-kinematics pins an
# old numpy, hence --no-deps plus the two packages it really imports)
BENCH_VENV ?= .venv-bench
BENCH_SETUP = $(PYTHON) -m venv $(BENCH_VENV) \
	&& $(BENCH_VENV)/bin/python -m pip install --quiet --upgrade pip \
	&& PYTHONWARNINGS="ignore:Editable installation" $(BENCH_VENV)/bin/python -m pip install --quiet -e '.[bench]' \
	&& $(BENCH_VENV)/bin/python -m pip install --quiet --no-deps trip-kinematics==1.0.4 \
	&& $(BENCH_VENV)/bin/python -m pip install --quiet importlib_metadata defusedxml

bench:
	$(BENCH_SETUP)
	$(BENCH_VENV)/bin/python benchmarks/peers.py --out benchmarks/RESULTS.md --plot benchmarks/ik_times.png
	$(BENCH_VENV)/bin/python benchmarks/python_side.py --out benchmarks/python_side.md
	$(BENCH_VENV)/bin/python benchmarks/wrappers.py --out benchmarks/wrappers.md
	$(BENCH_VENV)/bin/python benchmarks/scale_c.py --out benchmarks/SCALE.md
	$(BENCH_VENV)/bin/python benchmarks/closed_form_c.py --n 10000 --dense 1000 --out benchmarks/closed_form_c.md
	$(BENCH_VENV)/bin/python benchmarks/closed_form_edges.py --n 800 --uniform 10000 --classes --out benchmarks/closed_form_edges.md
	$(BENCH_VENV)/bin/python benchmarks/ik_c.py --out benchmarks/ik_c.md
	$(BENCH_VENV)/bin/python benchmarks/ik_cost.py --n 1000 --out benchmarks/ik_cost.md
	$(BENCH_VENV)/bin/python benchmarks/ik_python.py --out benchmarks/ik_python.md
	$(BENCH_VENV)/bin/python benchmarks/trip_sequential.py --out benchmarks/trip_sequential.md

# the same with tiny counts, into a temporary folder (figures meaningless; CI runs every script's
# --smoke in tests/test_bench_smoke.py)
bench-smoke:
	$(BENCH_SETUP)
	out=$$(mktemp -d) && $(BENCH_VENV)/bin/python benchmarks/peers.py --smoke --n 20 --fk-calls 200 \
		--out $$out/RESULTS.md --plot $$out/ik_times.png \
		&& $(BENCH_VENV)/bin/python benchmarks/wrappers.py --smoke --out $$out/wrappers.md \
		&& echo "smoke results in $$out"

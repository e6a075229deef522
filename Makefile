# Entry points (README): `make simulate` runs the main job, `make test` every check.
SHELL := /bin/bash
VENV ?= .venv
PY := $(VENV)/bin/python
# The wheel the Python tests use is built with the tests' own profile (dev: opt-level 1, the
# dependencies at 3) in the shared target directory, so it reuses what `cargo test` built (on a
# fresh machine a release wheel in a directory of its own cost a third full build, ~15 min);
# from Python its calls run as fast (measured: the Python suite 4.6 s either way).
# `make python PY_PROFILE=release` builds a release wheel.
# The wheel links Debian's OpenCV (uvs-vision) and is installed here, not shipped: auditwheel's
# repair (copying the system libraries into it) is skipped.
PY_PROFILE ?= dev
WHEELS := target/wheels

.PHONY: setup simulate demo test lint test-rust test-fuzz test-python test-e2e python bench clean

setup:
	@scripts/setup.sh

# --force: `make simulate` run twice replaces the previous run of the default scenario.
simulate: setup
	cargo build --release -p uvs-cli
	./target/release/uvs-cli simulate --scenario default --force
	@echo "make simulate: results in runs/ (run.mcap, summary.json, plots/); see README, Command line"

lint: setup
	cargo fmt --all -- --check
	cargo clippy --workspace --all-targets -- -D warnings

test-rust: setup
	cargo test

# The bounded fuzzers (crates/uvs-cli/tests/fuzz.rs): scenario files, URDFs, MCAP logs. Their own
# step so that --nocapture prints how many cases each ran; UVS_FUZZ_CASES=N runs N times as many.
test-fuzz: setup
	cargo test --test fuzz -- --nocapture

python: setup
	rm -rf $(WHEELS)
	$(VENV)/bin/maturin build --profile $(PY_PROFILE) -q --auditwheel skip -m crates/uvs-py/Cargo.toml -o $(WHEELS)
	$(VENV)/bin/pip install -q --force-reinstall --no-deps $(WHEELS)/*.whl

test-python: python
	$(PY) -m pytest -q tests/python

# End to end: the uvs-cli binary (debug build), its MCAP read back by the Python mcap package.
# `cargo test --no-run` (the default members, as `make test-rust`) builds target/debug/uvs-cli
# with the features `make test-rust` resolved, so in `make test` it is already there;
# `cargo build -p uvs-cli` resolves features for that package alone and rebuilt a dozen crates
# (2.5 min on a fresh machine).
test-e2e: setup
	cargo test --no-run
	$(PY) -m pytest -q tests/e2e

test: lint test-rust test-fuzz test-python test-e2e

bench: setup
	cargo bench -p uvs-core --bench core
	cargo bench -p uvs-sim --bench episode
	cargo bench -p uvs-vision --bench vision

clean:
	cargo clean
	rm -rf $(VENV)

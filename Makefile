# Entry points (README): `make simulate` runs the main job, `make test` every check.
SHELL := /bin/bash
VENV ?= .venv
PY := $(VENV)/bin/python
# maturin gets its own target directory so cargo and maturin builds do not invalidate each other.
PY_TARGET := target/py
WHEELS := $(PY_TARGET)/wheels

.PHONY: setup simulate demo test lint test-rust test-python python bench clean

setup:
	@scripts/setup.sh

simulate: setup
	cargo build --release -p uvs-cli
	./target/release/uvs-cli demo

lint: setup
	cargo fmt --all -- --check
	cargo clippy --workspace --all-targets -- -D warnings

test-rust: setup
	cargo test

python: setup
	rm -rf $(WHEELS)
	CARGO_TARGET_DIR=$(PY_TARGET) $(VENV)/bin/maturin build --release -q -m crates/uvs-py/Cargo.toml -o $(WHEELS)
	$(VENV)/bin/pip install -q --force-reinstall --no-deps $(WHEELS)/*.whl

test-python: python
	$(PY) -m pytest -q tests/python

test: lint test-rust test-python

bench: setup
	cargo bench -p uvs-core --bench core

clean:
	cargo clean
	rm -rf $(VENV)

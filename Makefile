# impulso: the commands of the README. `make test` builds everything from scratch and runs every test.
PY      ?= python3
VENV    := .venv
BIN     := $(VENV)/bin
STAMP   := $(VENV)/.deps-stamp
CORE_SRC := $(shell find crates -name '*.rs' -o -name Cargo.toml) Cargo.lock pyproject.toml
BUILT   := $(VENV)/.core-stamp
WHEELS  := target/wheels
HOST    ?= 127.0.0.1
PORT    ?= 8000
# maturin installs through pip, which lists every requirement it already has: keep that quiet.
export PIP_QUIET := 1

.PHONY: all venv test-deps build wheel test lint-python lint-rust test-rust test-python test-web docs notebooks schema schema-check layouts run thesis bench lock clean

all: build

# What running needs (pyproject.toml's dependencies and its server and campaign extras), then
# what the tests, the site and the notebooks add (its test, docs and other extras):
# tests/unit/test_makefile.py holds these lists to pyproject.toml's.
RUN_DEPS  := maturin numpy pydantic pyyaml pyarrow matplotlib typer rich pyerfa sgp4 \
             fastapi uvicorn sse-starlette fastapi-offline "dask[distributed]"
TEST_DEPS := pytest pytest-timeout hypothesis scipy httpx playwright import-linter ppigrf ruff \
             pandas polars xarray astropy \
             mkdocs mkdocs-material mkdocstrings mkdocstrings-python mkdocs-jupyter nbclient nbformat ipykernel
TEST_STAMP := $(VENV)/.test-deps-stamp

$(STAMP): constraints.txt pyproject.toml
	test -x $(BIN)/python || $(PY) -m venv $(VENV)
	$(BIN)/python -m pip install -q --upgrade pip
	$(BIN)/python -m pip install -q -c constraints.txt $(RUN_DEPS)
	touch $@

$(TEST_STAMP): $(STAMP)
	$(BIN)/python -m pip install -q -c constraints.txt $(TEST_DEPS)
	touch $@

venv: $(STAMP)

test-deps: $(TEST_STAMP)

# Release build of the Rust core into the virtualenv (editable: python/ is imported in place).
$(BUILT): $(STAMP) $(CORE_SRC)
	$(BIN)/maturin develop --release -q
	touch $@

build: $(BUILT)

# The wheel in target/wheels, front end included (pyproject.toml's [tool.maturin] include): the
# release core is reused from target/, so after `make build` this takes seconds.
wheel: $(STAMP)
	$(MAKE) -C web build
	rm -f $(WHEELS)/impulso-*.whl
	$(BIN)/maturin build --release -q --interpreter $(BIN)/python --out $(WHEELS)

# The wheel before the Python tests: tests/packaging installs it and serves the page from it;
# the site before them too: tests/docs reads site/ (IMPULSO_SITE) instead of building it again.
test: export IMPULSO_SITE := $(CURDIR)/site
test: build test-deps lint-python lint-rust test-rust schema-check wheel docs test-python test-web

# Python style: ruff's rules and its formatter ([tool.ruff] in pyproject.toml) over the package,
# tests, benches, examples and the docs' scripts.
lint-python: test-deps
	$(BIN)/ruff check .
	$(BIN)/ruff format --check .

test-rust:
	cargo test --release -p impulso-core

# The Rust code as CI holds it: formatted, and no clippy finding in either crate.
lint-rust:
	cargo fmt --all --check
	cargo clippy --all-targets --workspace -- -D warnings

test-python: build test-deps
	$(BIN)/python -m pytest -q tests

test-web:
	@if [ -f web/package.json ]; then $(MAKE) -C web test; fi

# The documentation site into site/ (mkdocs.yml): warnings are errors, nothing from a CDN.
docs: build test-deps
	NO_MKDOCS_2_WARNING=1 $(BIN)/mkdocs build --strict --quiet

# Run the notebooks of examples/ and store their outputs (the site shows them; the tests run them).
notebooks: build test-deps
	$(BIN)/python tests/docs/execute_notebooks.py --write

schema: build
	$(BIN)/python -m impulso.scenario.schema_export schema
	$(BIN)/python -m impulso.campaign.schema_export schema
	$(BIN)/python -m impulso.server.openapi_export schema
	cargo run --release -q -p impulso-core --bin problem-schema -- schema
	$(MAKE) -C web gen

schema-check: build
	$(BIN)/python -m impulso.scenario.schema_export --check schema
	$(BIN)/python -m impulso.campaign.schema_export --check schema
	$(BIN)/python -m impulso.server.openapi_export --check schema
	cargo run --release -q -p impulso-core --bin problem-schema -- --check schema

# docs/layouts/: a page and a picture per preset, and cube8's closed forms (tests/unit/test_layout_docs.py
# fails when they are stale).
layouts: build
	$(BIN)/python docs/layouts/generate.py docs/layouts

# The web app on http://$(HOST):$(PORT) (builds the front end first): make run PORT=8080.
run: build
	$(MAKE) -C web build
	$(BIN)/impulso serve --host $(HOST) --port $(PORT)

# The thesis scenario from the command line, results in out/thesis.
thesis: build
	mkdir -p out
	$(BIN)/impulso new --preset thesis > out/thesis.yaml
	$(BIN)/impulso run out/thesis.yaml --out out/thesis

bench: build test-deps
	$(BIN)/python benches/day_vs_c.py
	cargo bench -p impulso-core --bench day
	cargo bench -p impulso-core --bench engine_overhead
	cargo bench -p impulso-core --bench control_hold
	cargo bench -p impulso-core --bench allocation
	cargo bench -p impulso-core --bench control_mpc
	cargo bench -p impulso-core --bench gravity_field
	cargo bench -p impulso-core --bench atmosphere
	$(BIN)/python benches/environment_day.py
	$(BIN)/python benches/thesis_end_to_end.py
	$(BIN)/python benches/day_memory.py
	$(BIN)/python benches/sil_roundtrip.py
	$(BIN)/python benches/control_cases.py
	$(BIN)/python benches/batch_vs_c.py
	$(BIN)/python benches/campaign.py
	$(MAKE) -C web build
	$(BIN)/python benches/web_click_to_result.py
	$(BIN)/python benches/web_plot_render.py

lock:
	$(BIN)/python -m pip freeze --exclude-editable | grep -v '^impulso' > constraints.txt.new
	( echo "# Pinned Python dependencies (a constraints file: pip install -c constraints.txt). Regenerate with 'make lock'."; cat constraints.txt.new ) > constraints.txt
	rm constraints.txt.new

clean:
	rm -rf target $(VENV) web/node_modules python/impulso/server/static

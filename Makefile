# Quaternion Playground. The two commands of the README:
#   make serve   build everything and serve the page (prints its URL)
#   make test    every check: fmt, clippy, the algebra suite natively and in headless Chromium,
#                the JS API tests and the page's end-to-end test
# Both install what is missing first (scripts/setup.sh), idempotently.

SHELL := /bin/bash
# wasm-opt from the npm package binaryen: wasm-pack uses the one it finds on PATH.
CARGO_BIN := $(if $(CARGO_HOME),$(CARGO_HOME),$(HOME)/.cargo)/bin
export PATH := $(CURDIR)/web/node_modules/.bin:$(CARGO_BIN):$(PATH)

HOST ?= 127.0.0.1
PORT ?= 5173

.PHONY: setup pkg build serve test lint test-native test-wasm test-js test-e2e bench clean scorm

setup:
	@bash scripts/setup.sh

# The WASM package the JS tests import, the whole JS API: web/pkg (release build, wasm-opt -Os);
# then one light module per scene for the pages: web/pkg-scenes/<id> (scripts/build-scenes.sh).
pkg: setup
	@echo "build: wasm-pack build --target web --out-dir web/pkg --release"
	@wasm-pack --quiet build --target web --out-dir web/pkg --release
	@printf 'build: web/pkg/quaternion_playground_bg.wasm is %s bytes, %s gzipped\n' \
		"$$(wc -c < web/pkg/quaternion_playground_bg.wasm)" "$$(gzip -9c web/pkg/quaternion_playground_bg.wasm | wc -c)"
	@echo "build: one module per scene (scripts/build-scenes.sh): web/pkg-scenes/<id>"
	@bash scripts/build-scenes.sh

# The static build: dist/ (the app, embed.html, course.html, quat-playground.js, hashed assets).
build: pkg
	@cd web && npx vite build
	@printf 'build: dist/ is %s bytes in %s files, %s bytes gzipped (gzip -9, file by file)\n' \
		"$$(find dist -type f -exec cat {} + | wc -c)" "$$(find dist -type f | wc -l)" \
		"$$(find dist -type f -exec sh -c 'gzip -9c "$$1" | wc -c' _ {} \; | awk '{s += $$1} END {print s}')"

# A SCORM 2004 package of an exercise set: dist-scorm/quaternion-exercises.zip (scripts/scorm.sh).
#   make scorm SET=product,axis-angle,slerp SEED=42
SET ?= product,axis-angle,rotate,between-vectors,matrix,slerp,euler,gimbal
SEED ?= 1
scorm: build
	@bash scripts/scorm.sh "$(SET)" "$(SEED)"

serve: pkg
	@echo "serve: the page is at http://$(HOST):$(PORT)/ (Ctrl-C stops the server)"
	@cd web && npx vite --host $(HOST) --port $(PORT) --strictPort

test: setup
	@bash scripts/test.sh

# The Rust (fmt, clippy natively and for wasm32) and the page's JavaScript, type-checked by tsc
# against the TypeScript declarations wasm-bindgen generates for the core (web/jsconfig.json).
lint: pkg
	cargo fmt --check
	cargo clippy --all-targets -- -D warnings
	cargo clippy --target wasm32-unknown-unknown --all-targets -- -D warnings
	cd web && npx tsc -p jsconfig.json

test-native: setup
	cargo test

test-wasm: setup
	wasm-pack test --headless --chrome

test-js: pkg
	node --test tests/js/

test-e2e: build
	node --test tests/e2e/

# The benchmark (not part of `make test`): release build, native timings, then the browser run
# (bench/run.mjs) writes bench/results.json and bench/results.md, with the cold loads of the
# built page (bench/load.mjs: every scene, index.html and embed.html, unthrottled and slow 4G).
# About 6 to 8 minutes on a quiet machine.
bench: pkg
	@echo "bench: cargo bench --bench native (release, native glam)"
	@cargo bench --quiet --bench native -- --json bench/native.json
	@echo "bench: node bench/run.mjs (headless Chromium)"
	@node bench/run.mjs

clean:
	cargo clean
	rm -rf web/pkg web/pkg-scenes web/dist dist

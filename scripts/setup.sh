#!/usr/bin/env bash
# Installs what the build and the tests need, idempotently, saying what it does.
# Safe to run again: each step checks first and skips what is already there.
set -euo pipefail
cd "$(dirname "$0")/.."

# The wasm-bindgen CLI must equal the crate version pinned with `=` in Cargo.toml.
WB_VERSION=$(sed -n 's/^wasm-bindgen = { *version = "=\([0-9.]*\)".*/\1/p; s/^wasm-bindgen = "=\([0-9.]*\)"/\1/p' Cargo.toml | head -n1)
if [ -z "$WB_VERSION" ]; then
  echo "setup: could not read the pinned wasm-bindgen version from Cargo.toml" >&2
  exit 1
fi

say() { printf '\033[1msetup:\033[0m %s\n' "$*"; }
export PATH="${CARGO_HOME:-$HOME/.cargo}/bin:$PATH"

if rustup target list --installed | grep -qx wasm32-unknown-unknown; then
  say "rust target wasm32-unknown-unknown: present"
else
  say "adding rust target wasm32-unknown-unknown"
  rustup target add wasm32-unknown-unknown
fi

if command -v rustfmt >/dev/null && command -v cargo-clippy >/dev/null; then
  say "rustfmt and clippy: present"
else
  say "adding rustfmt and clippy"
  rustup component add rustfmt clippy
fi

if command -v wasm-pack >/dev/null; then
  say "wasm-pack: present ($(wasm-pack --version))"
else
  say "installing wasm-pack with cargo (about 2.5 minutes)"
  cargo install wasm-pack
fi

if command -v wasm-bindgen >/dev/null && [ "$(wasm-bindgen --version | awk '{print $2}')" = "$WB_VERSION" ] \
   && command -v wasm-bindgen-test-runner >/dev/null; then
  say "wasm-bindgen-cli $WB_VERSION: present"
else
  say "installing wasm-bindgen-cli $WB_VERSION with cargo (about 7 minutes)"
  cargo install wasm-bindgen-cli --version "$WB_VERSION" --force
fi

if [ -x /usr/bin/chromium ] && [ -x /usr/bin/chromedriver ]; then
  say "chromium and chromedriver: present ($(/usr/bin/chromium --version 2>/dev/null | head -n1))"
else
  say "installing Debian's chromium and chromium-driver"
  if [ "$(id -u)" = 0 ]; then SUDO=""; else SUDO="sudo"; fi
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq chromium chromium-driver
fi

# Firefox ESR for the browser tests that run in Firefox too (tests/e2e/firefox.mjs drives it
# through WebDriver BiDi with puppeteer-core): Debian's package, like chromium above.
if [ -x /usr/bin/firefox-esr ]; then
  say "firefox-esr: present ($(/usr/bin/firefox-esr --version 2>/dev/null | head -n1))"
else
  say "installing Debian's firefox-esr"
  if [ "$(id -u)" = 0 ]; then SUDO=""; else SUDO="sudo"; fi
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq firefox-esr
fi

# g++ and the header-only test frameworks and GLM that tests/cpp/run.sh compiles the exported
# C++ test files with: Debian's g++, doctest-dev, catch2, libgtest-dev and libglm-dev.
if command -v g++ >/dev/null && [ -f /usr/include/doctest/doctest.h ] && [ -f /usr/include/catch2/catch.hpp ] \
   && [ -f /usr/include/gtest/gtest.h ] && [ -f /usr/include/glm/glm.hpp ]; then
  say "g++, doctest, catch2, googletest and glm: present ($(g++ --version | head -n1))"
else
  say "installing Debian's g++, doctest-dev, catch2, libgtest-dev and libglm-dev"
  if [ "$(id -u)" = 0 ]; then SUDO=""; else SUDO="sudo"; fi
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq g++ doctest-dev catch2 libgtest-dev libglm-dev
fi

if [ -d web/node_modules ] && [ web/node_modules/.package-lock.json -nt web/package-lock.json ] \
   && [ -x web/node_modules/.bin/wasm-opt ]; then
  say "web/ npm packages: present"
else
  say "installing web/ npm packages (vite, binaryen for wasm-opt, playwright-core, puppeteer-core)"
  (cd web && if [ -f package-lock.json ]; then npm ci --no-audit --no-fund; else npm install --no-audit --no-fund; fi)
fi
say "done"

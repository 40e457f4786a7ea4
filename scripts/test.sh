#!/usr/bin/env bash
# Runs every check of `make test` in order and ends with a summary per target:
# the same algebra suite natively and in headless Chromium, the JS API, the page.
set -uo pipefail
cd "$(dirname "$0")/.."
export PATH="$PWD/web/node_modules/.bin:${CARGO_HOME:-$HOME/.cargo}/bin:$PATH"

logs=$(mktemp -d)
failed_stages=()
declare -A passed failed

run() {
  local name=$1
  shift
  printf '\n\033[1m== %s: %s\033[0m\n' "$name" "$*"
  if ! "$@" 2>&1 | tee "$logs/$name.log"; then
    failed_stages+=("$name")
  fi
}

# Counts from cargo's and wasm-bindgen-test's "test result: ok. N passed; M failed" lines.
count_cargo() {
  passed[$1]=$(grep -Eo '[0-9]+ passed' "$logs/$1.log" | awk '{s += $1} END {print s + 0}')
  failed[$1]=$(grep -Eo '[0-9]+ failed' "$logs/$1.log" | awk '{s += $1} END {print s + 0}')
}

# Counts from node's test runner: "# pass N" and "# fail M".
count_node() {
  passed[$1]=$(grep -E '^# pass [0-9]+' "$logs/$1.log" | awk '{s += $3} END {print s + 0}')
  failed[$1]=$(grep -E '^# fail [0-9]+' "$logs/$1.log" | awk '{s += $3} END {print s + 0}')
}

run format cargo fmt --check
run clippy cargo clippy --all-targets -- -D warnings
run clippy-wasm cargo clippy --target wasm32-unknown-unknown --all-targets -- -D warnings
run native cargo test
count_cargo native
run chromium wasm-pack test --headless --chrome
count_cargo chromium
run package make --no-print-directory pkg
# The page's JavaScript type-checked against the core's generated declarations (make lint).
run types bash -c 'cd web && tsc -p jsconfig.json'
# The static build that tests/e2e/embed.test.mjs serves from a sub-folder, as a course site would.
run build make --no-print-directory build
run js node --test tests/js/
count_node js
# The exported C++ test files compiled with g++ and run: correct and five broken implementations.
run cpp bash tests/cpp/run.sh
count_cargo cpp
run page node --test tests/e2e/
count_node page

printf '\n\033[1m== summary\033[0m\n'
printf '%-10s %8s %8s  %s\n' target passed failed "what"
printf '%-10s %8s %8s  %s\n' native "${passed[native]}" "${failed[native]}" "cargo test: the algebra suite (tests/*.rs), natively"
printf '%-10s %8s %8s  %s\n' chromium "${passed[chromium]}" "${failed[chromium]}" "wasm-pack test --headless --chrome: the same suite in Chromium, plus canvas pixel tests"
printf '%-10s %8s %8s  %s\n' js "${passed[js]}" "${failed[js]}" "node --test tests/js: the JS API and the shared worked examples"
printf '%-10s %8s %8s  %s\n' cpp "${passed[cpp]}" "${failed[cpp]}" "tests/cpp/run.sh: exported C++ tests (g++) vs a correct and five broken implementations, GLM"
printf '%-10s %8s %8s  %s\n' page "${passed[page]}" "${failed[page]}" "node --test tests/e2e: every scene, links, embedding (dist/ from a sub-folder), bad input, axe-core"
total_passed=$(( passed[native] + passed[chromium] + passed[js] + passed[cpp] + passed[page] ))
total_failed=$(( failed[native] + failed[chromium] + failed[js] + failed[cpp] + failed[page] ))
if [ ${#failed_stages[@]} -gt 0 ]; then
  echo "failed stages: ${failed_stages[*]}"
  [ "$total_failed" -gt 0 ] || total_failed=${#failed_stages[@]}
fi
echo "${total_passed} passed, ${total_failed} failed"
[ ${#failed_stages[@]} -eq 0 ] && [ "$total_failed" -eq 0 ]

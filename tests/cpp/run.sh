#!/usr/bin/env bash
# The exported C++ test files, compiled with g++ and run (scripts/test.sh, stage "cpp"):
#  - the doctest file for the VGP334 course library against a correct implementation written
#    here from the lecture (tests/cpp/vgp334_correct.h): every case must pass;
#  - the same file against five deliberately broken implementations: each must fail at least
#    one case, and the first failing case is printed;
#  - the Catch2 and GoogleTest files against the correct implementation, and the GLM file
#    against GLM itself (an independent implementation of the same formulas), if installed.
# Prints cargo's summary line, "test result: ok. N passed; M failed", for the stage count.
set -uo pipefail
cd "$(dirname "$0")/../.."
out=target/export
mkdir -p "$out"
passed=0
failed=0
pass() { passed=$((passed + 1)); echo "ok   $*"; }
fail() { failed=$((failed + 1)); echo "FAIL $*"; }

cargo build --quiet --example export_tests || { echo "test result: FAILED. 0 passed; 1 failed"; exit 1; }
export_file() { ./target/debug/examples/export_tests "$@"; }

CXX=${CXX:-g++}
CXXFLAGS=(-std=c++17 -O0 -Wall -Wextra -Itests/cpp)
export_file cpp doctest vgp334 1 > "$out/test_vgp334_doctest.cpp"
"$CXX" "${CXXFLAGS[@]}" -c tests/cpp/doctest_main.cpp -o "$out/doctest_main.o"

vgp334() {  # vgp334 NAME [DEFINE]: compiles the doctest file against vgp334_correct.h
  "$CXX" "${CXXFLAGS[@]}" -DQP_NO_TEST_MAIN -DQP_LIBRARY_HEADER='"vgp334_correct.h"' ${2:+-D$2} \
    "$out/test_vgp334_doctest.cpp" "$out/doctest_main.o" -o "$out/$1"
}

if vgp334 correct && "$out/correct" > "$out/correct.log" 2>&1; then
  pass "doctest, vgp334, correct implementation: $(grep -o 'test cases: *[0-9]*' "$out/correct.log")"
else
  fail "doctest, vgp334, correct implementation"; cat "$out/correct.log"
fi

for broken in QP_BROKEN_QP QP_BROKEN_FULL_ANGLE QP_BROKEN_UNTRANSPOSED QP_BROKEN_CONJUGATE_INVERSE QP_BROKEN_SLERP_NO_DOT; do
  if ! vgp334 "$broken" "$broken"; then
    fail "$broken: does not compile"; continue
  fi
  "$out/$broken" > "$out/$broken.log" 2>&1
  rc=$?
  first=$(grep -m1 'TEST CASE:' "$out/$broken.log" | sed 's/^TEST CASE: *//')
  count=$(grep -c 'TEST CASE:' "$out/$broken.log")
  if [ "$rc" -ne 0 ] && [ -n "$first" ]; then
    pass "$broken fails $count cases, first: $first"
  else
    fail "$broken passed every case (exit $rc): the tests cannot see this mistake"
  fi
done

export_file cpp catch2 vgp334 7 > "$out/test_vgp334_catch2.cpp"
if [ -f /usr/include/catch2/catch.hpp ] || [ -f /usr/include/catch2/catch_test_macros.hpp ]; then
  if "$CXX" "${CXXFLAGS[@]}" -DQP_LIBRARY_HEADER='"vgp334_correct.h"' "$out/test_vgp334_catch2.cpp" -o "$out/catch2" \
     && "$out/catch2" > "$out/catch2.log" 2>&1; then
    pass "catch2, vgp334, correct implementation: $(grep -Eo 'All tests passed.*' "$out/catch2.log")"
  else
    fail "catch2, vgp334, correct implementation"; tail -30 "$out/catch2.log"
  fi
else
  echo "skip catch2: not installed (scripts/setup.sh installs Debian's catch2)"
fi

export_file cpp gtest vgp334 11 > "$out/test_vgp334_gtest.cpp"
if [ -f /usr/include/gtest/gtest.h ]; then
  if "$CXX" "${CXXFLAGS[@]}" -DQP_LIBRARY_HEADER='"vgp334_correct.h"' "$out/test_vgp334_gtest.cpp" -o "$out/gtest" -lgtest -pthread \
     && "$out/gtest" > "$out/gtest.log" 2>&1; then
    pass "gtest, vgp334, correct implementation: $(grep -E '^\[  PASSED  \]' "$out/gtest.log")"
  else
    fail "gtest, vgp334, correct implementation"; tail -30 "$out/gtest.log"
  fi
else
  echo "skip gtest: not installed (scripts/setup.sh installs Debian's libgtest-dev)"
fi

export_file cpp doctest glm 3 > "$out/test_glm_doctest.cpp"
if [ -f /usr/include/glm/glm.hpp ]; then
  if "$CXX" "${CXXFLAGS[@]}" -DQP_NO_TEST_MAIN "$out/test_glm_doctest.cpp" "$out/doctest_main.o" -o "$out/glm" \
     && "$out/glm" > "$out/glm.log" 2>&1; then
    pass "doctest, glm, against GLM itself: $(grep -o 'test cases: *[0-9]*' "$out/glm.log")"
  else
    fail "doctest, glm, GLM itself"; grep -A8 'TEST CASE' "$out/glm.log" | head -60
  fi
else
  echo "skip glm: not installed (scripts/setup.sh installs Debian's libglm-dev)"
fi

if [ "$failed" -eq 0 ]; then
  echo "test result: ok. $passed passed; $failed failed"
else
  echo "test result: FAILED. $passed passed; $failed failed"
  exit 1
fi

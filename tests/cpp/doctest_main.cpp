// doctest's runner, compiled once by tests/cpp/run.sh and linked with each exported file.
#define DOCTEST_CONFIG_IMPLEMENT_WITH_MAIN
#include <doctest/doctest.h>

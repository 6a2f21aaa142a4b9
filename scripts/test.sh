#!/usr/bin/env bash
# Sets up and builds ssaobench, then runs the whole test suite (CTest with
# GoogleTest). Tests that need ../shared skip with a message when it is absent.
# Then the fuzz harnesses: each corpus replayed and a fixed, seeded run each
# (scripts/fuzz.sh; a clang build of its own in build-fuzz/).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
scripts/setup.sh
ctest --test-dir build --output-on-failure -j "$(nproc 2>/dev/null || echo 2)"
scripts/fuzz.sh

#!/usr/bin/env bash
# Fails when a Catch2 test name cannot pass through ctest intact (see tests/CMakeLists.txt).
status=0
for exe in "$@"; do
  bad=$("$exe" --list-test-names-only | grep -E '[][;"]|^[[:space:]-]' || true)
  if [ -n "$bad" ]; then
    echo "$(basename "$exe"): test names ctest would cut or misread:"
    echo "$bad"
    status=1
  fi
done
exit $status

#!/usr/bin/env python3
"""Checks that every registered CTest test runs in the pinned test environment.

Usage: check_test_environment.py CTEST BUILD_DIR NAME=VALUE...

Lists the tests with `ctest --show-only=json-v1` (nothing runs) and fails, naming the test and
the variable, for each test whose ENVIRONMENT does not end up giving every NAME its VALUE (the
last assignment of a name wins, as in CTest). Why a check: a test registered without the
environment still passes on a machine whose only driver is lavapipe, so nothing else would
notice it running on another driver, or without validation, elsewhere.
"""
import json
import subprocess
import sys


def main() -> int:
    ctest, build_dir, *pairs = sys.argv[1:]
    expected = dict(p.split("=", 1) for p in pairs)
    listing = subprocess.run([ctest, "--show-only=json-v1"], cwd=build_dir, check=True, capture_output=True,
                             text=True).stdout
    tests = json.loads(listing)["tests"]
    problems = []
    for test in tests:
        env = {}
        for prop in test.get("properties", []):
            if prop["name"] == "ENVIRONMENT":
                for item in prop["value"]:
                    name, _, value = item.partition("=")
                    env[name] = value
        for name, value in expected.items():
            if env.get(name) != value:
                problems.append(f"{test['name']}: {name} is {env.get(name, 'not set')!r}, expected {value!r}")
    # Discovered GoogleTest names only appear once their binaries are built; without any the
    # check would pass on an empty list.
    discovered = [t["name"] for t in tests if "." in t["name"]]
    if not discovered:
        problems.append("no GoogleTest tests are registered (were the test binaries built?)")
    for p in problems:
        print(p)
    print(f"{len(tests)} tests ({len(discovered)} discovered GoogleTest tests) checked, {len(problems)} problem(s)")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())

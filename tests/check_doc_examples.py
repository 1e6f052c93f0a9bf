#!/usr/bin/env python3
"""Checks that a document quotes source files whole and unchanged.

Usage: check_doc_examples.py DOC.md FILE...

Each FILE's text (leading and trailing blank lines aside) must be one of DOC's fenced code
blocks, so a worked example cannot drift from the code it shows: a change to the code
fails this check until the document is updated with it.
"""
import re
import sys


def main() -> int:
    doc, *files = sys.argv[1:]
    with open(doc, encoding="utf-8") as f:
        blocks = {b.strip() for b in re.findall(r"^```[a-z]*\n(.*?)^```", f.read(), re.S | re.M)}
    missing = []
    for path in files:
        with open(path, encoding="utf-8") as f:
            if f.read().strip() not in blocks:
                missing.append(path)
    for path in missing:
        print(f"{doc}: no code block equals {path}; copy the file into the document again")
    print(f"{len(files) - len(missing)} of {len(files)} files quoted unchanged in {doc}")
    return 1 if missing else 0


if __name__ == "__main__":
    sys.exit(main())

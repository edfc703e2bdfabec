#!/usr/bin/env python3
"""Fails when a C++ function in core/, sim/ or server/ is longer than the limit.

A function's length is its definition from its first to its last line, as universal-ctags
finds them (lambdas count towards the function they are written in).

usage: check_function_length.py [--limit N] [--root DIR]
"""
import argparse
import json
import os
import shutil
import subprocess
import sys

FOLDERS = ["core", "sim", "server"]


def functions(root):
    """(path, name, first line, last line) of every C++ function defined in FOLDERS."""
    ctags = shutil.which("ctags")
    if ctags is None:
        sys.exit("check_function_length: universal-ctags not found (scripts/install-deps.sh installs it)")
    out = subprocess.run([ctags, "--output-format=json", "--fields=+ne", "--kinds-C++=f", "--languages=C++",
                          "--exclude=node_modules", "-R", "-o", "-"] + FOLDERS,
                         cwd=root, check=True, capture_output=True, text=True).stdout
    for line in out.splitlines():
        tag = json.loads(line)
        if tag.get("_type") != "tag" or "end" not in tag:
            continue
        if tag["name"].startswith("__anon"):  # a lambda: part of the function around it
            continue
        scope = tag.get("scope", "")
        name = scope + "::" + tag["name"] if scope else tag["name"]
        yield tag["path"], name, tag["line"], tag["end"]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--limit", type=int, default=60)
    parser.add_argument("--root", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
    args = parser.parse_args()
    failing = []
    for path, name, first, last in sorted(functions(args.root)):
        length = last - first + 1
        if length <= args.limit:
            continue
        failing.append(f"{path}:{first}: {name} is {length} lines (limit {args.limit})")
    for entry in failing:
        print("too long: " + entry)
    if failing:
        print(f"{len(failing)} function(s) over {args.limit} lines: split them (one job each)")
        return 1
    print(f"every function in {', '.join(FOLDERS)} is at most {args.limit} lines")
    return 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""The figures of docs/*.md, produced by the commands that print them.

A figure in a page is a fenced block after a marker naming its command:

    <!-- figure exact: build/bin/haptic bench validate -->
    ```text
    ...what the command printed...
    ```

or, for a command that prints markdown (a table), its lines as they are:

    <!-- figure exact markdown: build/bin/haptic claims definitions -->
    ...
    <!-- end figure -->

`exact` figures are deterministic (the same build prints the same text on
any machine): --check runs the command and fails on any difference.
`measured` figures are timings of this machine: --check only makes sure the
command still exists (its subcommand's --help runs), --write reruns it.
Commands run from the repository's root; lines matching a marker's
`ignore=REGEX` (wall times inside an exact figure) are left out of the
comparison and kept from the run.

    tools/figures.py --write [PAGE...]          rerun every figure and rewrite the pages
    tools/figures.py --write --exact [PAGE...]  only the exact ones
    tools/figures.py --check [PAGE...]          the tests (docs.figures.PAGE)
"""
import argparse
import difflib
import os
import pathlib
import re
import shlex
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
MARKER = re.compile(r"^<!-- figure (exact|measured)( markdown)?: (.*?)(?: ignore=(\S+))? -->$")
END = "<!-- end figure -->"


def figures(text):
    """(kind, command, ignore, first line of the body, end line) for each figure: the body is
    a ``` block after the marker, or (markdown figures) the lines up to <!-- end figure -->."""
    lines = text.split("\n")
    out = []
    i = 0
    while i < len(lines):
        m = MARKER.match(lines[i].strip())
        if m:
            markdown = m.group(2) is not None
            if not markdown and (i + 1 >= len(lines) or not lines[i + 1].startswith("```")):
                raise SystemExit(f"figure at line {i + 1}: the marker must be followed by a ``` block")
            begin = i + 1 if markdown else i + 2
            end = begin
            while end < len(lines) and not (lines[end].strip() == END if markdown else lines[end].startswith("```")):
                end += 1
            if end >= len(lines):
                raise SystemExit(f"figure at line {i + 1}: the figure is not closed")
            out.append((m.group(1), m.group(3), m.group(4), begin, end))
            i = end
        i += 1
    return lines, out


def under_test(command):
    # $HAPTIC, $HAPTIC_PYTHONPATH: the binary and the Python module of the build under test (the pages say
    # build/bin/haptic and build/python).
    command = command.replace("build/bin/haptic", os.environ.get("HAPTIC", "build/bin/haptic"))
    return command.replace("PYTHONPATH=build/python", "PYTHONPATH=" + os.environ.get("HAPTIC_PYTHONPATH", "build/python"))


def run(command):
    command = under_test(command)
    result = subprocess.run(command, shell=True, cwd=ROOT, capture_output=True, text=True)
    if result.returncode != 0:
        raise SystemExit(f"figure command failed ({result.returncode}): {command}\n{result.stderr}")
    return result.stdout.rstrip("\n").split("\n")


def kept(lines, ignore):
    return [l.rstrip() for l in lines if not (ignore and re.search(ignore, l))]


def command_exists(command):
    command = under_test(command)
    words = shlex.split(command.split("|")[0])
    binary, rest = words[0], [w for w in words[1:] if not w.startswith("-")]
    probe = [binary] + rest[:1] + ["--help"]
    return subprocess.run(probe, cwd=ROOT, capture_output=True).returncode == 0


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("pages", nargs="*", help="pages (default: every docs/*.md)")
    action = parser.add_mutually_exclusive_group(required=True)
    action.add_argument("--check", action="store_true")
    action.add_argument("--write", action="store_true")
    parser.add_argument("--exact", action="store_true", help="with --write: only the exact figures")
    args = parser.parse_args()
    pages = [pathlib.Path(p).resolve() for p in args.pages] or sorted((ROOT / "docs").glob("*.md")) + [ROOT / "README.md"]
    failures = 0
    for page in pages:
        lines, found = figures(page.read_text())
        for kind, command, ignore, begin, end in reversed(found):
            where = f"{page.relative_to(ROOT)}:{begin}"
            if args.check:
                if kind == "measured":
                    if not command_exists(command):
                        print(f"{where}: the command of a measured figure no longer runs: {command}")
                        failures += 1
                    continue
                now = kept(run(command), ignore)
                doc = kept(lines[begin:end], ignore)
                if now != doc:
                    failures += 1
                    print(f"{where}: the figure differs from what `{command}` prints now "
                          f"(tools/figures.py --write --exact {page.relative_to(ROOT)}):")
                    sys.stdout.writelines(d + "\n" for d in difflib.unified_diff(doc, now, "docs", "now", lineterm=""))
            elif kind == "exact" or not args.exact:
                lines[begin:end] = [l.rstrip() for l in run(command)]
        if args.write:
            page.write_text("\n".join(lines))
    if args.check:
        print(f"{failures} figure(s) out of date" if failures else "every figure is what its command prints")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""Line and branch coverage per pipeline stage, from clang source-based coverage (llvm-cov export).

    coverage_report.py --profdata FILE --source DIR [--stage STAGE] [--json] BINARY...

A stage's files are src/STAGE/ and include/metree/STAGE.hpp, include/metree/STAGE/; every stage found in
src/ is reported unless --stage picks one. Only files linked into one of the BINARYs have coverage data;
the table says how many of the stage's .cpp files were linked. Prints a Markdown table (or JSON with --json)."""
import argparse
import json
import pathlib
import subprocess
import sys

LLVM_COV = "llvm-cov-14"


def stage_of(file_name, source):
    try:
        relative = pathlib.Path(file_name).resolve().relative_to(source)
    except ValueError:
        return None
    parts = relative.parts
    if len(parts) >= 2 and parts[0] == "src":
        return parts[1]
    if len(parts) >= 3 and parts[:2] == ("include", "metree"):
        return parts[2].removesuffix(".hpp")
    return None


def stage_sources(source, stage):
    """The .cpp files of src/STAGE/: a file that no binary links has no coverage data at all."""
    return len(list((source / "src" / stage).rglob("*.cpp")))


def file_summaries(profdata, binaries):
    arguments = [LLVM_COV, "export", "-summary-only", f"-instr-profile={profdata}", binaries[0]]
    arguments += [f"-object={binary}" for binary in binaries[1:]]
    exported = json.loads(subprocess.run(arguments, check=True, capture_output=True, text=True).stdout)
    return exported["data"][0]["files"]


def per_stage(files, source, only):
    totals = {}
    for entry in files:
        stage = stage_of(entry["filename"], source)
        if stage is None or (only and stage != only):
            continue
        total = totals.setdefault(stage, {"lines": [0, 0], "branches": [0, 0], "files": 0, "sources": [0, stage_sources(source, stage)]})
        total["files"] += 1
        total["sources"][0] += entry["filename"].endswith(".cpp")
        for kind in ("lines", "branches"):
            total[kind][0] += entry["summary"][kind]["covered"]
            total[kind][1] += entry["summary"][kind]["count"]
    return totals


def percent(covered, count):
    return f"{100 * covered / count:.1f}%" if count else "n/a"


def markdown(totals):
    rows = ["| stage | .cpp files linked | lines | line coverage | branches | branch coverage |", "|---|---|---|---|---|---|"]
    for stage in sorted(totals):
        t = totals[stage]
        (lc, ln), (bc, bn), (linked, sources) = t["lines"], t["branches"], t["sources"]
        rows.append(f"| {stage} | {linked}/{sources} | {lc}/{ln} | {percent(lc, ln)} | {bc}/{bn} | {percent(bc, bn)} |")
    return "\n".join(rows)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--profdata", required=True)
    parser.add_argument("--source", required=True, type=pathlib.Path)
    parser.add_argument("--stage")
    parser.add_argument("--json", action="store_true")
    parser.add_argument("binaries", nargs="+")
    options = parser.parse_args()
    totals = per_stage(file_summaries(options.profdata, options.binaries), options.source.resolve(), options.stage)
    print(json.dumps(totals, sort_keys=True) if options.json else markdown(totals))
    return 0 if totals else 1


if __name__ == "__main__":
    sys.exit(main())

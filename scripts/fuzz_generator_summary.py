#!/usr/bin/env python3
"""The tables of docs/generate.md ("Campaign") from the reports of scripts/fuzz-generator.sh: one row per
tool and switches (and fault class), with the counts of each outcome.

    scripts/fuzz_generator_summary.py valid|invalid [REPORT_DIR ...]   (default: build/fuzz-generator/*)
    scripts/fuzz_generator_summary.py --write-docs [REPORT_DIR ...]

`valid` tabulates the campaigns on valid devices, `invalid` those with --invalid CLASS; --write-docs puts
both tables into docs/generate.md, between its campaign-valid and campaign-invalid markers."""
import io
import json
import pathlib
import statistics
import subprocess
import sys
import tempfile
from contextlib import redirect_stdout

ROOT = pathlib.Path(__file__).resolve().parent.parent


def load(directories):
    reports = []
    for d in directories:
        path = pathlib.Path(d) / "report.json"
        if path.is_file():
            reports.append(json.loads(path.read_text()))
    return reports


def count(rows, outcome):
    return sum(r["outcome"] == outcome for r in rows)


def valid_row(report):
    rows = report["rows"]
    regions = statistics.median(r["device_regions"] for r in rows)
    points = [r["points"] for r in rows if "points" in r]
    broken = [r for r in rows if r["outcome"] == "promise broken"]
    classes = sorted({c.split(":")[0] for r in broken for c in r["broken_promises"]})
    crashes = count(rows, "crash") + count(rows, "time-out")
    other = len(rows) - count(rows, "admissible") - count(rows, "kept its promises") - len(broken) - crashes
    cells = [f"{report['tool']} `{report['switches']}`", f"{len(rows)} x {regions:g}", str(count(rows, "admissible")),
             str(count(rows, "kept its promises")), f"**{len(broken)}** ({', '.join(classes)})" if broken else "0",
             str(crashes), str(other), f"{statistics.median(points):.0f}, {max(points)}" if points else "-",
             f"{sum(r.get('tool_seconds', 0) for r in rows):.1f}"]
    return "| " + " | ".join(cells) + " |"


def invalid_row(report):
    rows = report["rows"]
    accepted_ok = count(rows, "accepted invalid input (admissible)")
    accepted_not = count(rows, "accepted invalid input (not admissible)")
    cells = [f"`{report['invalid']}`", f"{report['tool']} `{report['switches']}`", str(len(rows)),
             f"**{count(rows, 'crash')}**" if count(rows, "crash") else "0", str(count(rows, "time-out")),
             str(count(rows, "refused")), str(count(rows, "failed with a mesh")), f"{accepted_ok} / {accepted_not}",
             str(count(rows, "not writable in the tool's format"))]
    return "| " + " | ".join(cells) + " |"


def print_table(kind, reports):
    if kind == "valid":
        print("| tool, switches | devices x regions | admissible | kept its promises, not admissible | promise broken | "
              "crashes, time-outs | other | points (median, largest) | tool seconds, all |")
        print("|---|---|---|---|---|---|---|---|---|")
        for r in sorted((r for r in reports if not r.get("invalid")), key=lambda r: (r["tool"], len(r["rows"]), r["switches"])):
            print(valid_row(r))
    else:
        print("| class | tool, switches | devices | crash | time-out | refused | refused but wrote a mesh | "
              "accepted: admissible / not | cannot be written |")
        print("|---|---|---|---|---|---|---|---|---|")
        for r in sorted((r for r in reports if r.get("invalid")), key=lambda r: (r["invalid"], r["tool"])):
            print(invalid_row(r))


def write_docs(reports):
    for kind in ("valid", "invalid"):
        text = io.StringIO()
        with redirect_stdout(text):
            print_table(kind, reports)
        with tempfile.NamedTemporaryFile("w", suffix=".md") as table:
            table.write(text.getvalue())
            table.flush()
            subprocess.run([sys.executable, str(ROOT / "scripts" / "replace_marked.py"), str(ROOT / "docs" / "generate.md"),
                            f"campaign-{kind}", table.name], check=True)
    print("fuzz_generator_summary: wrote the tables into docs/generate.md")


def main():
    if len(sys.argv) < 2 or sys.argv[1] not in ("valid", "invalid", "--write-docs"):
        sys.exit(__doc__)
    directories = sys.argv[2:] or sorted(str(p) for p in (ROOT / "build" / "fuzz-generator").iterdir() if p.is_dir())
    reports = load(directories)
    if sys.argv[1] == "--write-docs":
        write_docs(reports)
    else:
        print_table(sys.argv[1], reports)


if __name__ == "__main__":
    main()

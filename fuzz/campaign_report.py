#!/usr/bin/env python3
"""The records and the table of fuzz campaigns (fuzz/campaign.sh; not meant to be run alone).

    campaign_report.py record WORK STAGE CPU_BUDGET   one harness' figures as JSON (fuzz/campaigns/STAGE.json)
    campaign_report.py table RECORDS_DIR              the table of all records, for docs/fuzzing.md"""
import datetime
import json
import os
import pathlib
import platform
import re
import sys

HARNESS_ORDER = ["element", "kernel", "geometry", "generate", "forest", "balance", "tessellate", "voronoi",
                 "check", "io", "solve"]


def read(path, default=""):
    try:
        return pathlib.Path(path).read_text()
    except OSError:
        return default


def final_stat(log, name):
    found = re.findall(rf"^stat::{name}:\s*(\d+)", log, re.M)
    return int(found[-1]) if found else 0


def runs_of(d):
    """(wall, user, system, status) of every libFuzzer run of the harness."""
    runs = []
    for line in read(d / "runs").splitlines():
        fields = line.split()
        if len(fields) == 4:
            runs.append((float(fields[0]), float(fields[1]), float(fields[2]), int(fields[3])))
    return runs


def record(work, stage, budget):
    d = work / stage
    runs = runs_of(d)
    executions = sum(final_stat(read(d / f"fuzz.{i}.log"), "number_of_executed_units") for i in range(len(runs)))
    before, after = (read(d / "corpus_sizes", "0 0").split() + ["0", "0"])[:2]
    artifacts = sorted(os.listdir(d / "artifacts")) if (d / "artifacts").is_dir() else []
    findings = [str(d / "artifacts" / n) for n in artifacts if not n.startswith("slow-unit-")]
    status = runs[-1][3] if runs else None
    if status not in (0, None) and not findings:
        findings.append(f"exit status {status} without an artifact (see {d / f'fuzz.{len(runs) - 1}.log'})")
    coverage = json.loads(read(d / "coverage.json", "{}") or "{}").get(stage, {})
    return {
        "stage": stage, "date": datetime.date.today().isoformat(),
        "machine": f"{platform.machine()}, {os.cpu_count()} cores",
        "cpu_budget_s": budget, "cpu_s": round(sum(r[1] + r[2] for r in runs)), "wall_s": round(sum(r[0] for r in runs)),
        "runs": len(runs), "executions": executions, "corpus_before": int(before), "corpus_after": int(after),
        "findings": findings, "slow_units": sum(n.startswith("slow-unit-") for n in artifacts),
        "coverage": {"sources": coverage.get("sources", [0, 0]), "lines": coverage.get("lines", [0, 0]),
                     "branches": coverage.get("branches", [0, 0])},
    }


def percent(pair):
    covered, count = pair
    return f"{100 * covered / count:.1f}% ({covered}/{count})" if count else "n/a"


def table(records_dir):
    records = [json.loads(p.read_text()) for p in sorted(records_dir.glob("*.json"))]
    records.sort(key=lambda r: HARNESS_ORDER.index(r["stage"]) if r["stage"] in HARNESS_ORDER else len(HARNESS_ORDER))
    print("The last campaign of each harness (`fuzz/campaigns/<stage>.json`). CPU s is the harness' own time, "
          "from one libFuzzer run that a watchdog stops at the budget (campaigns before 25 December 2026: one or "
          "more runs on the growing corpus, replays included); exec/s is per CPU second.\n")
    print("| harness | date | CPU s (budget) | runs | executions | exec/s | corpus before | corpus after | findings "
          "| slow units | stage .cpp linked | stage lines | stage branches |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    findings = []
    for r in records:
        rate = f"{r['executions'] / r['cpu_s']:,.0f}" if r["cpu_s"] else "?"
        cells = [r["stage"], r["date"], f"{r['cpu_s']:,} ({r['cpu_budget_s']:,})", str(r["runs"]), f"{r['executions']:,}",
                 rate, str(r["corpus_before"]), str(r["corpus_after"]), str(len(r["findings"])), str(r["slow_units"]),
                 "{}/{}".format(*r["coverage"]["sources"]), percent(r["coverage"]["lines"]),
                 percent(r["coverage"]["branches"])]
        print("| " + " | ".join(cells) + " |")
        findings += [(r["stage"], f) for f in r["findings"]]
    print()
    machines = sorted({r["machine"] for r in records})
    print(f"Machine: {'; '.join(machines)}, shared with other work.\n")
    if findings:
        print("FINDINGS\n")
        for stage, finding in findings:
            print(f"- {stage}: `{finding}`")
    else:
        print("No findings: no crash, failed oracle, leak, time-out or out-of-memory in any harness. A slow unit is an "
              "input that took more than 10 s under the sanitizers; it is kept but not a finding.")


def main():
    if len(sys.argv) == 5 and sys.argv[1] == "record":
        print(json.dumps(record(pathlib.Path(sys.argv[2]), sys.argv[3], int(sys.argv[4])), indent=2))
    elif len(sys.argv) == 3 and sys.argv[1] == "table":
        table(pathlib.Path(sys.argv[2]))
    else:
        sys.exit(__doc__)


if __name__ == "__main__":
    main()

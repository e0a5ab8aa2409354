#!/usr/bin/env python3
"""The figures of a campaign from its work directory, for docs/fuzzing.md (fuzz/campaign.sh puts them
between the file's campaign markers; not meant to be run alone).

    campaign_report.py WORK HOURS SECONDS JOBS STAGE..."""
import datetime
import json
import os
import pathlib
import platform
import re
import sys



def read(path, default=""):
    try:
        return pathlib.Path(path).read_text()
    except OSError:
        return default


def final_stat(log, name):
    found = re.findall(rf"^stat::{name}:\s*(\d+)", log, re.M)
    return int(found[-1]) if found else None


def percent(pair):
    covered, count = pair
    return f"{100 * covered / count:.1f}% ({covered}/{count})" if count else "n/a"


def findings_of(artifacts):
    names = sorted(os.listdir(artifacts)) if artifacts.is_dir() else []
    return [n for n in names if not n.startswith("slow-unit-")], [n for n in names if n.startswith("slow-unit-")]


def row(work, stage):
    d = work / stage
    wall, user, system = (float(x) for x in (read(d / "time", "0 0 0").split()[-3:] or [0, 0, 0]))
    log = read(d / "fuzz.log")
    executions = final_stat(log, "number_of_executed_units")
    before, after = (read(d / "corpus_sizes", "? ?").split() + ["?", "?"])[:2]
    coverage = json.loads(read(d / "coverage.json", "{}") or "{}").get(stage, {})
    findings, slow = findings_of(d / "artifacts")
    status = read(d / "status", "?").strip()
    cells = [stage, f"{user + system:.0f}", f"{executions:,}" if executions is not None else "?",
             f"{executions / wall:,.0f}" if executions and wall else "?", before, after,
             str(len(findings)) + (f" (exit {status})" if status not in ("0", "?") else ""), str(len(slow)),
             "{}/{}".format(*coverage.get("sources", ["?", "?"])),
             percent(coverage.get("lines", [0, 0])), percent(coverage.get("branches", [0, 0]))]
    return "| " + " | ".join(cells) + " |", findings, status


def main():
    work, hours, seconds, jobs, stages = pathlib.Path(sys.argv[1]), sys.argv[2], sys.argv[3], sys.argv[4], sys.argv[5:]
    print(f"`fuzz/campaign.sh {hours}` on {datetime.date.today()}: {seconds} s of wall time per harness, "
          f"{jobs} at a time, on {platform.machine()} with {os.cpu_count()} cores shared with other work (CPU time below "
          "is the harness' own).\n")
    print("| harness | CPU s | executions | exec/s | corpus before | corpus after | findings | slow units | stage .cpp linked | stage lines | stage branches |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    all_findings = []
    for stage in stages:
        line, findings, status = row(work, stage)
        print(line)
        all_findings += [(stage, f) for f in findings]
        if status not in ("0", "?") and not findings:
            all_findings.append((stage, f"exit status {status} without an artifact (see {work / stage / 'fuzz.log'})"))
    print()
    if all_findings:
        print("FINDINGS\n")
        for stage, finding in all_findings:
            print(f"- {stage}: `{finding}` (in {work / stage / 'artifacts'})")
    else:
        print("No findings: no crash, failed oracle, leak, time-out or out-of-memory in any harness. A slow unit is an "
              "input that took more than 10 s under the sanitizers; it is kept but not a finding.")


if __name__ == "__main__":
    main()

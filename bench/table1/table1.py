#!/usr/bin/env python3
"""Table 1 of the paper, reproduced (bench/table1/README.md): Omega_oct (`--isotropic`) and Omega_me on the
CMOS device, Omega_me on ECL, LOCOS and MCT (examples/paper/), each meshed once by `metree mesh`; writes
Table 1's rows beside the paper's as Markdown. A benchmark, not a test: it asserts nothing about time.

  python3 bench/table1/table1.py --metree build/bench-table1/metree [--out docs/table1.md] [--coarse]

--coarse meshes every device with much larger sizes (seconds instead of minutes), so that a test can
check that the script still runs; its table is not Table 1.
"""
import argparse
import json
import os
import platform
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

SOURCE = Path(__file__).resolve().parents[2]

# The paper's Table 1 (SPARCstation 1+, 20 MB): points, elements, CPU s, memory MB, geometry s, loops,
# added points, added %.
PAPER = {
    "CMOS oct": (68820, 100033, 284, 13.7, None, 1, 5891, "9%"),
    "CMOS me": (13926, 13008, 165, 10.8, None, 3, 57, "0.004%"),
    "ECL": (16729, 20432, 825, 7.5, 546, 16, 5718, "51%"),
    "LOCOS": (16586, 23409, 554, 7.5, 198, 22, 8296, "100%"),
    "MCT": (31846, 41716, 860, 11.2, 41, 15, 5219, "19%"),
}

# (row, device file, extra options, extra options for --coarse)
RUNS = [
    ("CMOS oct", "cmos.toml", ["--isotropic"], ["--min-size", "0.5", "--max-asinh-difference", "8"]),
    ("CMOS me", "cmos.toml", [], ["--min-size", "0.5", "--max-asinh-difference", "8"]),
    ("ECL", "ecl.toml", [], ["--min-size", "0.5", "--max-asinh-difference", "8"]),
    ("LOCOS", "locos.toml", [], ["--min-size", "0.5", "--max-asinh-difference", "8"]),
    ("MCT", "mct.toml", [], ["--max-size", "2.5,5,100", "--max-asinh-difference", "8"]),
]


def mesh(metree, device, options, work, timeout):
    """Runs `metree mesh` once; returns its JSON summary with the child's CPU seconds and peak RSS, or the
    failure (exit status and last line of stderr)."""
    out = Path(work) / (device.stem + "-" + str(len(os.listdir(work))))
    # Table 1's meshes have at most 10^5 points; a run that passes 10^6 has diverged (docs/table1.md).
    command = [metree, "mesh", str(device), "-o", str(out), "--quiet", "--json", "--threads", "1", "--max-points", "1000000",
               *options]
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    start = time.perf_counter()
    try:
        r = subprocess.run(command, capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return {"failed": f"no result in {timeout} s"}
    wall = time.perf_counter() - start
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if r.returncode != 0:
        last = (r.stderr.strip().splitlines() or ["(no message)"])[-1]
        return {"failed": f"exit {r.returncode}: {last}"}
    summary = json.loads(r.stdout)
    summary["cpu_seconds"] = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    summary["wall_seconds"] = wall
    return summary


def number(value, digits=0):
    if value is None:
        return "-"
    return f"{value:,.{digits}f}" if isinstance(value, float) else f"{value:,}"


def row(name, s):
    paper = PAPER[name]
    if "failed" in s:
        return f"| {name} | {' | '.join(['-'] * 8)} | {s['failed']} |", None
    c, seconds = s["counts"], s["run"]["seconds"]
    inserted, refined = c.get("inserted_points"), c.get("smoothing_refinements")
    ours = (c["points"], c["elements"]["total"], s["cpu_seconds"], s["run"]["peak_memory_bytes"] / 2**20, seconds["fit"],
            c["smoothing_loops"], c["added_points"], f"{c['added_points_percent']:.1f}%")
    cells = []
    for k, (mine, theirs) in enumerate(zip(ours, paper)):
        digits = 1 if k in (2, 3, 4) else 0
        mine_text = mine if isinstance(mine, str) else number(mine, digits)
        theirs_text = theirs if isinstance(theirs, str) else number(theirs, 1)
        cells.append(f"{mine_text} ({theirs_text})")
    split = f"{number(inserted)} inserted, {number(refined)} refinements" if inserted is not None else ""
    return f"| {name} | {' | '.join(cells)} | {split} |", c["points"]


def machine():
    cpu = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")), "?")
    memory = next((int(l.split()[1]) // 2**20 for l in open("/proc/meminfo") if l.startswith("MemTotal")), 0)
    return f"{os.cpu_count()} cores, {cpu}, {memory} GiB, {platform.system()} {platform.release()}"


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--metree", required=True)
    p.add_argument("--out", help="write the table here (default: print it)")
    p.add_argument("--coarse", action="store_true", help="much larger sizes: a test of the script, not Table 1")
    p.add_argument("--timeout", type=float, default=3600, help="seconds per run (default 3600)")
    p.add_argument("--only", nargs="*", help="rows to run (default all)")
    a = p.parse_args()
    lines = ["| run | points | elements | CPU s | memory MB | geometry s | smoothing loops | added points | added % | smoothing |",
             "|---|---:|---:|---:|---:|---:|---:|---:|---:|---|"]
    points = {}
    with tempfile.TemporaryDirectory() as work:
        for name, file, options, coarse in RUNS:
            if a.only and name not in a.only:
                continue
            s = mesh(a.metree, SOURCE / "examples" / "paper" / file, options + (coarse if a.coarse else []), work, a.timeout)
            line, points[name] = row(name, s)
            lines.append(line)
            print(line, file=sys.stderr, flush=True)
    if points.get("CMOS oct") and points.get("CMOS me"):
        ratio = points["CMOS me"] / points["CMOS oct"]
        lines += ["", f"Omega_me / Omega_oct points on CMOS: {ratio:.3f} (paper: {13926 / 68820:.3f})"]
    lines += ["", f"Each cell: metree (the paper). Machine: {machine()}; metree with one thread.",
              "The paper's: a SUN SPARCstation 1+ with 20 MB of memory."]
    if a.coarse:
        lines.insert(0, "Coarse run (--coarse): not Table 1.\n")
    text = "\n".join(lines) + "\n"
    if a.out:
        Path(a.out).write_text(text)
    else:
        sys.stdout.write(text)


if __name__ == "__main__":
    main()

"""A differential campaign against another mesh generator (docs/generate.md, "Campaign"): `metree generate`
makes N random valid devices, TOOL meshes each under a time limit, and `metree check` judges every mesh
against what TOOL promised for its switches. Run through scripts/fuzz-generator.sh.

What each tool promises (and so what counts as its failure):
- every tool, every switch: a mesh it writes is conforming (no inverted cell, no hanging point, no partly
  covered face: metree check's conformity classes), and an exit status 0 comes with a mesh;
- TetGen -A and Gmsh (a Physical Volume per region): one region per device region;
- TetGen -D: a conforming Delaunay mesh, so no Delaunay violation beyond round-off.
Theorem 4 and Voronoi (box-method admissibility) are reported, never counted against a tool: neither
promises them.

With --invalid CLASS the devices carry one fault of that class (`metree generate --invalid`, which metree
refuses), and what is judged is the tool's input validation. A tool is expected to refuse such input with
an exit status that is not 0 and a message; a crash (a signal, or an abort: exit status above 128) or a
time-out breaks that. A mesh made of it is reported (with metree check's verdict), as accepted invalid
input; it is not counted as a broken promise, since neither tool promises to detect every class. A seed
whose faulty device the tool's format cannot hold is counted apart.
"""
import argparse
import json
import os
import re
import shlex
import subprocess
import sys
import time

parser = argparse.ArgumentParser()
parser.add_argument("tool", choices=["tetgen", "gmsh"])
parser.add_argument("count", type=int)
parser.add_argument("--switches", default=None, help="tetgen: -pq, -pqA, -pqAD2 ...; gmsh: '-3', '-3 -algo del3d'")
parser.add_argument("--metree", default=os.environ.get("METREE", "build/dev/metree"))
parser.add_argument("--out", default=None)
parser.add_argument("--first-seed", type=int, default=1)
parser.add_argument("--timeout", type=float, default=60)
parser.add_argument("--regions", type=int, default=3)
parser.add_argument("--tolerance", default="1e-9", help="metree check --tolerance: relative sphere violations below it are round-off")
parser.add_argument("--invalid", default=None, metavar="CLASS",
                    help="devices with one fault of CLASS (metree generate --invalid): overlap, open, non-planar, repeated-vertex")
args = parser.parse_args()
switches = args.switches or ("-pqA" if args.tool == "tetgen" else "-3")
name = re.sub(r"[^A-Za-z0-9]+", "_", f"{args.tool}{switches}" + (f"_invalid_{args.invalid}" if args.invalid else "")).strip("_")
out = args.out or os.path.join("build", "fuzz-generator", name)
os.makedirs(out, exist_ok=True)


def run(command, **kw):
    started = time.monotonic()
    try:
        done = subprocess.run(command, capture_output=True, text=True, timeout=args.timeout, **kw)
        return done.returncode, done.stdout + done.stderr, time.monotonic() - started
    except subprocess.TimeoutExpired:
        return None, "", time.monotonic() - started


class Not_writable(Exception):
    """The faulty device of a seed cannot be written in the tool's format (metree generate exits 2)."""


def generate(seed, fmt, path):
    invalid = ["--invalid", args.invalid] if args.invalid else []
    status, text, _ = run([args.metree, "generate", "--seed", str(seed), "--regions", str(args.regions), "--format", fmt, "-o", path] + invalid)
    if args.invalid and status == 2 and "cannot" in text:
        raise Not_writable(text.strip())
    if status != 0:
        sys.exit(f"fuzz_generator: metree generate --seed {seed} failed (a metree bug):\n{text}")


def device_regions(seed):
    toml = os.path.join(out, f"{seed}.toml")
    generate(seed, "toml", toml)
    with open(toml) as f:
        return sum(1 for line in f if line.strip() == "[[region]]")


def mesh(seed):
    """Runs the tool; returns (status, seconds, mesh file or None, its output)."""
    if args.tool == "tetgen":
        poly = os.path.join(out, f"{seed}.poly")
        generate(seed, "poly", poly)
        status, text, seconds = run(["tetgen"] + shlex.split(switches) + ["-Q", poly])
        ele = os.path.join(out, f"{seed}.1.ele")
        return status, seconds, ele if os.path.exists(ele) else None, text
    geo = os.path.join(out, f"{seed}.geo")
    generate(seed, "geo", geo)
    msh = os.path.join(out, f"{seed}.msh")
    status, text, seconds = run(["gmsh", geo] + shlex.split(switches) + ["-o", msh, "-v", "1"])
    return status, seconds, msh if os.path.exists(msh) else None, text


def class_name(c):
    """A hanging point that no cell uses is an orphan node, not a T-junction: it gets a class of its own
    when every one of them is listed as such."""
    if c["class"] == "conformity: hanging point":
        unused = sum("which no cell uses" in item["text"] for item in c.get("listed", []))
        if unused == c["count"]:
            return "conformity: point used by no cell"
    return c["class"]


def classes(report):
    found = {}
    for region in report["regions"]:
        for c in region["classes"]:
            if not c["round_off"]:
                name = class_name(c)
                found[name] = found.get(name, 0) + c["count"]
    return found


def judge_mesh(row, path, regions):
    """metree check's verdict on a mesh the tool wrote, and the promises it broke."""
    check_status, text, _ = run([args.metree, "check", "--json", "--tolerance", args.tolerance, path])
    if check_status not in (0, 1):
        row["outcome"] = "mesh unreadable"
        row["check_error"] = text.strip().splitlines()[-1] if text.strip() else ""
        return
    report = json.loads(text)
    found = classes(report)
    row.update(points=report["points"], cells=report["cells"], mesh_regions=len(report["regions"]), classes=found)
    if args.invalid:
        row["broken_promises"] = []
        row["outcome"] = "accepted invalid input (" + ("admissible" if report["admissible"] else "not admissible") + ")"
        return
    broken = [c for c in found if c.startswith("conformity")]
    if "D" in switches and args.tool == "tetgen":
        broken += [c for c in found if c.startswith("delaunay")]
    promised_regions = args.tool == "gmsh" or "A" in switches
    if promised_regions and row["mesh_regions"] != regions:
        broken.append(f"regions: {row['mesh_regions']} of {regions}")
    row["broken_promises"] = broken
    row["outcome"] = "promise broken" if broken else ("admissible" if report["admissible"] else "kept its promises")


def judge(seed):
    try:
        regions = device_regions(seed)
        status, seconds, path, text = mesh(seed)
    except Not_writable as e:
        return {"seed": seed, "outcome": "not writable in the tool's format", "note": e.args[0].splitlines()[-1]}
    row = {"seed": seed, "device_regions": regions, "tool_status": status, "tool_seconds": round(seconds, 3)}
    if status is None:
        row["outcome"] = "time-out"
    elif status < 0 or status > 128:
        row["outcome"] = "crash"
        lines = [line for line in text.strip().splitlines() if line.strip()]
        row["tool_said"] = lines[-1] if lines else ""
    elif status != 0:
        row["outcome"] = "refused" if path is None else "failed with a mesh"
    elif path is None:
        row["outcome"] = "exit 0 without a mesh"
    else:
        judge_mesh(row, path, regions)
    if args.invalid and row["outcome"] in ("crash", "time-out"):
        row["broken_promises"] = [f"{row['outcome']} on invalid input"]
    return row


rows = []
for seed in range(args.first_seed, args.first_seed + args.count):
    row = judge(seed)
    rows.append(row)
    print(f"fuzz_generator: seed {seed}: {row['outcome']}" + (f" ({', '.join(row.get('broken_promises', []))})" if row.get("broken_promises") else ""), flush=True)

with open(os.path.join(out, "report.json"), "w") as f:
    json.dump({"tool": args.tool, "switches": switches, "invalid": args.invalid, "rows": rows}, f, indent=1)
counts = {}
for row in rows:
    counts[row["outcome"]] = counts.get(row["outcome"], 0) + 1
not_promised = {}
for row in rows:
    for c in row.get("classes", {}):
        if c not in row.get("broken_promises", []):
            not_promised[c] = not_promised.get(c, 0) + 1
with open(os.path.join(out, "report.md"), "w") as f:
    fault = f", each with one fault of class {args.invalid}" if args.invalid else ""
    f.write(f"# {args.tool} {switches}: {len(rows)} devices (seeds {args.first_seed} to {args.first_seed + len(rows) - 1}, {args.regions} regions{fault})\n\n")
    f.write("| outcome | devices |\n|---|---|\n")
    for outcome, n in sorted(counts.items()):
        f.write(f"| {outcome} | {n} |\n")
    f.write("\nViolations found but not promised by the tool (devices with at least one):\n\n| class | devices |\n|---|---|\n")
    for c, n in sorted(not_promised.items()):
        f.write(f"| {c} | {n} |\n")
    f.write("\n| seed | outcome | tool s | points | cells | regions (device) | broken promises |\n|---|---|---|---|---|---|---|\n")
    for row in rows:
        f.write(f"| {row['seed']} | {row['outcome']} | {row.get('tool_seconds', '')} | {row.get('points', '')} | {row.get('cells', '')} | "
                f"{row.get('mesh_regions', '')} ({row.get('device_regions', '')}) | {'; '.join(row.get('broken_promises', []))} |\n")
print(f"fuzz_generator: {args.tool} {switches}" + (f" --invalid {args.invalid}" if args.invalid else "") + ": " + ", ".join(f"{n} {o}" for o, n in sorted(counts.items())) + f"; report in {out}/report.md")
# Findings are the tool's, not a failure of the campaign: exit 0 whenever every device was made and judged.

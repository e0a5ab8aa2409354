"""`metree` executes itself once with glibc.malloc.hugetlb=1 added to GLIBC_TUNABLES (docs/cli.md, "Memory:
transparent huge pages"), and the mesh is the same either way. Usage: huge_pages.py METREE DEVICE; exit 1
with a message on the first difference. What the process ran with is `run.malloc_tunables` of
`metree mesh --json`; whether the kernel offers huge pages is read here from its own setting."""
import json
import os
import subprocess
import sys
import tempfile


def kernel_offers_huge_pages():
    try:
        with open("/sys/kernel/mm/transparent_hugepage/enabled") as f:
            line = f.readline()
    except OSError:
        return False
    return "[" in line and "[never]" not in line


def mesh(metree, device, out, tunables):
    env = {k: v for k, v in os.environ.items() if k not in ("GLIBC_TUNABLES", "METREE_HUGE_PAGES_ASKED")}
    if tunables is not None:
        env["GLIBC_TUNABLES"] = tunables
    r = subprocess.run([metree, "mesh", device, "-o", out, "--json", "--quiet"], env=env, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"metree mesh with GLIBC_TUNABLES={tunables!r} exited {r.returncode}: {r.stderr}")
    files = {}
    for name in sorted(os.listdir(out)):
        with open(os.path.join(out, name), "rb") as f:
            files[name] = f.read()
    return json.loads(r.stdout)["run"]["malloc_tunables"], files


def main():
    metree, device = sys.argv[1], sys.argv[2]
    asked = ":glibc.malloc.hugetlb=1" if kernel_offers_huge_pages() else ""
    # (tunables given, tunables the run must report)
    cases = [(None, asked.lstrip(":")),
             ("glibc.malloc.tcache_count=7", "glibc.malloc.tcache_count=7" + asked),
             ("glibc.malloc.hugetlb=0", "glibc.malloc.hugetlb=0")]
    with tempfile.TemporaryDirectory() as work:
        meshes = []
        for k, (given, expected) in enumerate(cases):
            reported, files = mesh(metree, device, os.path.join(work, str(k)), given)
            if reported != expected:
                sys.exit(f"GLIBC_TUNABLES={given!r}: the run reports {reported!r}, expected {expected!r}")
            meshes.append(files)
        for k in range(1, len(meshes)):
            if meshes[k] != meshes[0]:
                sys.exit(f"GLIBC_TUNABLES={cases[k][0]!r} gave other files than {cases[0][0]!r}")
    print(f"huge pages {'asked' if asked else 'not offered by the kernel'}; {len(cases)} runs, the same files")


main()

"""bench/table1/table1.py --coarse keeps working: every row of Table 1 has figures (no failed run), the
points and elements are positive, the smoothing column says what Algorithm 3 inserted and refined, and
the CMOS ratio is printed. Nothing about time is asserted.

    table1_coarse.py METREE SOURCE_DIR OUTPUT"""
import re
import subprocess
import sys

metree, source, output = sys.argv[1:4]
subprocess.run([sys.executable, f"{source}/bench/table1/table1.py", "--metree", metree, "--coarse", "--out", output,
                "--timeout", "300"], check=True, stderr=subprocess.DEVNULL)
text = open(output).read()
rows = {line.split("|")[1].strip(): [c.strip() for c in line.split("|")[2:-1]]
        for line in text.splitlines() if line.startswith("| ") and not line.startswith("| run ")}
assert sorted(rows) == ["CMOS me", "CMOS oct", "ECL", "LOCOS", "MCT"], sorted(rows)
for name, cells in rows.items():
    assert len(cells) == 9, (name, cells)
    points, elements = (int(re.match(r"([\d,]+) \(", c).group(1).replace(",", "")) for c in cells[:2])
    assert points > 0 and elements > 0, (name, cells)
    assert re.fullmatch(r"[\d,]+ inserted, [\d,]+ refinements", cells[8]), (name, cells[8])
assert re.search(r"Omega_me / Omega_oct points on CMOS: \d+\.\d{3} \(paper: 0\.202\)", text), text
print(f"table1 --coarse: {len(rows)} rows with figures")

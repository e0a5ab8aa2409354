"""`metree explain leaf` on leaves whose Theorem 4 failure and Algorithm 3 insertion are worked out by hand
below (docs/tessellate.md, "One leaf, before and after"). Usage: explain_leaf.py METREE CASE; exit 1 with
a message when the JSON says anything else.

Positions are i + 3j + 9k for the offsets (i, j, k); position p sits at (i hx, j hy, k hz)."""
import json
import subprocess
import sys

# Each case: type, half-extents, key; the hull polygons failing Theorem 4 as (polygon, point inside,
# the diametral sphere's centre, squared radius, the point's squared distance from the centre); the rule
# and the points it inserts; optionally the final cells after, as vertex sets.
CASES = {
    # docs/table1.md, "CMOS with Omega_me does not settle": a brick 2 x 8 x 4 with the midpoints of three
    # of its y-edges, (0, 4, 0), (2, 4, 0) and (0, 4, 4). Its face x = 2 has the corners and (2, 4, 0);
    # the triangle (y, z) = (0, 4), (4, 0), (8, 4) there has circumcentre (4, 4) and radius 4, and the
    # opposite face's midpoint (0, 4, 4) lies at distance^2 2^2 = 4 < 16 from (2, 4, 4). Only a point in
    # the plane x = 2 can change that face, and of those only the fourth midpoint (2, 4, 4) removes the
    # triangle (a face centre (2, 4, 2) leaves the triangle (0, 4), (4, 2), (8, 4) with its centre at
    # z = 7, radius^2 25, which holds (0, 4, 4) at 4 + 9 = 13). With it the brick is two bricks 2 x 4 x 4.
    "thin_brick": {
        "type": "brick", "half_extents": "1,4,2", "key": "#.##.##.#.........#.##..#.#",
        "violations": [([5, 20, 26], 21, ["2", "4", "4"], "16", "4")],
        "rule": 1, "inserted": [23],
        "cells_after": [{0, 2, 3, 5, 18, 20, 21, 23}, {3, 5, 6, 8, 21, 23, 24, 26}],
    },
    # tests/tessellate/smoothing_test.cpp: the ECL slab 2 x 80 x 20 whose face x = 2 has the midpoints of
    # both z-edges, (2, 0, 10) and (2, 80, 10), and whose face x = 0 has neither. The face x = 0 is two
    # rectangles 40 x 20, each with circumradius^2 20^2 + 10^2 = 500, and each holds the opposite face's
    # z-edge midpoint at 2^2 + 20^2 = 404. Only points in the plane x = 0 mend that; each of its z-edge
    # midpoints mends one rectangle, its face centre (0, 40, 10) neither (the triangle (0, 0), (0, 20),
    # (40, 10) has its centre at y = 18.75, radius^2 451.5625, and holds (2, 0, 10) at 355.5625). So no
    # single point; of the pairs in that plane the two z-edge midpoints cost least (squared edge lengths
    # 400 + 400; the face centre counts its diagonal, 6400 + 400), and they make the face x = 0 like x = 2.
    "ecl_slab": {
        "type": "brick", "half_extents": "1,40,10", "key": "#.##.##.#..#.....#####.####",
        "violations": [([0, 3, 18, 21], 11, ["0", "20", "10"], "500", "404"),
                       ([3, 6, 21, 24], 17, ["0", "60", "10"], "500", "404")],
        "rule": 3, "inserted": [9, 15],
    },
    # The figure's prism (docs/figures/algorithm3.png), 2 x 2 x 2 (legs along x and y, extruded along z)
    # with the midpoint (1, 0, 0) of its x-leg at z = 0. The hypotenuse face is a rectangle 2 sqrt 2 x 2
    # with circumradius^2 2 + 1 = 3 about (1, 1, 1), and (1, 0, 0) lies at 0 + 1 + 1 = 2 < 3. The
    # hypotenuse midpoint (1, 1, 0) mends it: the new triangle (0, 0, 2), (2, 2, 2), (1, 1, 0) has its
    # centre at (1, 1, 3/2), radius^2 9/4, and (1, 0, 0) lies at 1 + 9/4 outside.
    "tall_prism": {
        "type": "prism", "half_extents": "1,1,1", "key": "###.....#.........#.#.....#",
        "violations": [([0, 8, 18, 26], 1, ["1", "1", "1"], "3", "2")],
        "rule": 1, "inserted": [4],
    },
    # The same pattern flatter, 4 x 4 x 2: the hypotenuse rectangle (circumradius^2 8 + 1 = 9 about
    # (2, 2, 1)) holds (2, 0, 0) at 4 + 1 = 5. The hypotenuse midpoint (2, 2, 0) alone is not enough: the top
    # triangle (0, 0, 2), (4, 0, 2), (4, 4, 2) has its diametral sphere about (2, 2, 2) with radius^2 8,
    # which holds (2, 2, 0) at 4 (in the tall prism: 4 > 2). The midpoint above it, (2, 2, 2), goes in too.
    "flat_prism": {
        "type": "prism", "half_extents": "2,2,1", "key": "###.....#.........#.#.....#",
        "violations": [([0, 8, 18, 26], 1, ["2", "2", "1"], "9", "5")],
        "rule": 3, "inserted": [4, 22],
    },
}


def fail(case, message):
    print(f"explain_leaf.py {case}: {message}")
    sys.exit(1)


def check_violation(case, got, expected):
    polygon, point, centre, radius2, distance2 = expected
    actual = (got["polygon"], got["point"], got["centre"]["exact"], got["squared_radius"]["exact"],
              got["squared_distance"]["exact"])
    if actual != expected:
        fail(case, f"violation {actual}, expected {expected}")
    doubles = (got["centre"]["double"], got["squared_radius"]["double"], got["squared_distance"]["double"])
    if doubles != ([float(c) for c in centre], float(radius2), float(distance2)):
        fail(case, f"the doubles {doubles} are not the exact values {centre}, {radius2}, {distance2}")


def main():
    metree, case = sys.argv[1], sys.argv[2]
    c = CASES[case]
    command = [metree, "explain", "leaf", "--type", c["type"], "--half-extents", c["half_extents"], "--key", c["key"]]
    r = subprocess.run(command, capture_output=True, text=True)
    if r.returncode != 0:
        fail(case, f"exit {r.returncode}: {r.stderr.strip()}")
    j = json.loads(r.stdout)
    before, a = j["before"], j["algorithm3"]
    if before["splittable"] or before["well_shaped"]:
        fail(case, "the leaf is said to be well-shaped or splittable")
    violations = before["theorem_4_violations"]
    if len(violations) != len(c["violations"]):
        fail(case, f"{len(violations)} Theorem 4 violations, expected {len(c['violations'])}: {violations}")
    for got, expected in zip(violations, c["violations"]):
        check_violation(case, got, expected)
    inserted = [p["position"] for p in a["inserted"]]
    if (a["rule"], inserted) != (c["rule"], c["inserted"]):
        fail(case, f"rule {a['rule']} inserts {inserted}, expected rule {c['rule']} inserting {c['inserted']}")
    after = a["after"]
    positions = [p["position"] for p in after["points"]]
    if sorted(positions) != sorted([p["position"] for p in before["points"]] + c["inserted"]):
        fail(case, f"the points after are {positions}")
    if not after["splittable"] or after["theorem_4_violations"]:
        fail(case, "the leaf after the insertion is not splittable")
    if "cells_after" in c and sorted(map(sorted, (x["vertices"] for x in after["cells"]))) != sorted(map(sorted, c["cells_after"])):
        fail(case, f"the cells after are {after['cells']}, expected {c['cells_after']}")
    print(f"explain_leaf.py {case}: rule {a['rule']} inserts {inserted}; splittable after")


main()

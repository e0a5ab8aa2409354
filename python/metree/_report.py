"""The report of metree.check and metree.check_file: what `metree check` prints, as objects."""

from dataclasses import dataclass
from fractions import Fraction
from typing import Optional

# The checkers by the first words of a finding's kind ("theorem 4 (boundary): point inside").
_CHECKERS = {"conformity": "conformity", "delaunay": "delaunay", "theorem 4": "theorem_4",
             "voronoi": "voronoi", "box data": "box_data"}


def _checker(kind):
    head = kind.split(":", 1)[0].split(" (", 1)[0]
    return _CHECKERS.get(head, head)


@dataclass(frozen=True)
class Finding:
    """One violation or box-data problem, as `metree check` lists it."""

    kind: str  #: "<checker>: <problem>", e.g. "delaunay: point inside"
    checker: str  #: "conformity", "delaunay", "theorem_4", "voronoi" or "box_data"
    region: Optional[int]  #: the region's number; None when it concerns the whole mesh
    region_name: Optional[str]
    text: str  #: the checker's sentence: the cells, faces and points involved
    relative_size: Optional[str]  #: exact "p/q" (sphere tests, box data), else None
    round_off: bool  #: at most the tolerance: decimal round-off, not a violation

    @property
    def relative_size_fraction(self):
        return None if self.relative_size is None else Fraction(self.relative_size)


class Violations(list):
    """The findings of one checker that are violations (not round-off), in the checkers' order."""

    def __init__(self, checker, findings):
        super().__init__(f for f in findings if f.checker == checker and not f.round_off)
        self.checker = checker
        self.round_off = [f for f in findings if f.checker == checker and f.round_off]

    @property
    def count(self):
        return len(self)

    def by_region(self):
        """{region name (None: the whole mesh): count}."""
        counts = {}
        for f in self:
            counts[f.region_name] = counts.get(f.region_name, 0) + 1
        return counts

    def __repr__(self):
        return f"<{self.checker}: {len(self)} violations, {len(self.round_off)} round-off>"


@dataclass(frozen=True)
class Region_summary:
    """One region of the checked mesh: its cells, its exact volume and, with box data, their sums."""

    name: str
    cells: int
    volume: float
    volume_exact: str
    box_volume: Optional[str]  #: exact sum of the supplied box volumes (volumes.csv), else None
    largest_coupling_difference: Optional[str]  #: exact relative, None when none differs
    largest_volume_difference: Optional[str]


# The report's plain values, as `metree check --json` names them.
_SCALARS = ("mesh", "points", "cells", "boundary_faces", "interface_faces", "tolerance", "admissible", "violations",
            "round_off", "box_data_compared", "cells_without_circumsphere")


class Report:
    """The verdict of metree's exact checkers on a mesh (docs/check.md, docs/python.md).

    admissible is `metree check`'s verdict (exit status 0); the violations of each checker are in
    conformity, delaunay, theorem_4, voronoi and box_data (list-like, each with .count, .round_off
    and .by_region()); to_json() is the text `metree check --json` prints. Its plain values are those
    of the JSON: mesh, points, cells, boundary_faces, interface_faces, tolerance (exact or None),
    admissible, violations, round_off (counts), box_data_compared, cells_without_circumsphere; regions
    is a list of Region_summary, findings every Finding.
    """

    def __init__(self, raw):
        self._json = raw["json"]
        for key in _SCALARS:
            setattr(self, key, raw[key])
        #: The checkers' own counts of violations, before the tolerance tells round-off apart.
        self.checker_violations = dict(raw["checker_violations"])
        self.regions = [Region_summary(**r) for r in raw["regions"]]
        names = [r.name for r in self.regions]
        self.findings = [
            Finding(kind=f["kind"], checker=_checker(f["kind"]), region=f["region"],
                    region_name=None if f["region"] is None else names[f["region"]], text=f["text"],
                    relative_size=f["relative_size"], round_off=f["round_off"])
            for f in raw["findings"]]
        for checker in ("conformity", "delaunay", "theorem_4", "voronoi", "box_data"):
            setattr(self, checker, Violations(checker, self.findings))

    def to_json(self):
        """The JSON text of `metree check --json` for this mesh (without the final newline)."""
        return self._json

    def __repr__(self):
        verdict = "admissible" if self.admissible else "not admissible"
        return (f"<metree.Report {self.mesh}: {verdict}, {self.violations} violations, {self.round_off} round-off; "
                f"conformity {self.conformity.count}, Delaunay {self.delaunay.count}, "
                f"Theorem 4 {self.theorem_4.count}, Voronoi {self.voronoi.count}, box data {self.box_data.count}>")

#!/usr/bin/env python3
"""Mutation testing of the checkers (docs/testing.md "Mutation score of the checker").

Makes systematic mutants of src/check/ (the fast checkers, the reference checkers in src/check/reference/
and the exact helpers in src/check/exact.cpp), one textual change each, rebuilds only the targets that
the check tests need, and runs `ctest -L check` and the check fuzz corpus replay (`fuzz.check.replay`)
on each. A mutant is killed when a test fails or times out; it survives when every test passes.

The mutant list is deterministic: the same sources give the same list, sorted by file and line, each
mutant with a stable id FILE:LINE:OPERATOR (with #K when one line has several of the same operator).

    python3 scripts/mutate.py --list                       # every mutant, nothing run
    python3 scripts/mutate.py --build build/mut --sample 200 --seed 21 --report out/mutants.md
    python3 scripts/mutate.py --build build/mut --only exact.cpp:69:eq-to-ne

The build directory is a configured Ninja tree with the tests (docs/testing.md gives the configuration:
a fixed RapidCheck seed, so that a mutant's verdict is reproducible, and -D_GLIBCXX_ASSERTIONS, so that
a mutant that indexes past a vector's end is killed instead of reading garbage). Survivors judged
equivalent are listed with the reason in scripts/mutate-equivalent.txt; the summary gives the score with
and without them. Python 3.11, standard library only.
"""
from __future__ import annotations

import argparse
import dataclasses
import os
import random
import re
import signal
import subprocess
import sys
import time
from collections import defaultdict
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
SOURCE_DIR = ROOT / "src" / "check"

# What `ctest -L check` and `fuzz.check.replay` run: the check stage's tests, the replay of the check
# fuzz corpus, and the CLI (io.clients.tetgen.fast_equals_reference carries the check label and runs
# `metree check`). Nothing else is rebuilt for a mutant.
TARGETS = ["metree_check_tests", "check_fuzzer_replay", "metree"]

# ---------------------------------------------------------------------------------------------------
# Lexing: the mutator works on tokens of lines whose comments and literals are blanked out, so that no
# mutant touches a comment, a string or a character literal.

TOKEN = re.compile(
    r"""(?P<ident>[A-Za-z_]\w*)
      | (?P<number>\d[\w.']*)
      | (?P<op><=>|<<=|>>=|->\*?|::|<<|>>|<=|>=|==|!=|&&|\|\||\+\+|--|[-+*/%^&|!~=<>?:]=?|[()\[\]{},;.])
    """,
    re.VERBOSE,
)


def blank_comments_and_literals(text: str) -> str:
    """The text with comments, string and character literals replaced by spaces (newlines kept)."""
    out = []
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i))
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            j = min(j + 1, n)
            # Keep the quotes so that the code around stays well formed for the lexer.
            out.append(c + " " * (j - i - 2) + c if j - i >= 2 else c)
            i = j
        else:
            out.append(c)
            i += 1
    return "".join(out)


@dataclasses.dataclass(frozen=True)
class Token:
    kind: str
    text: str
    start: int  # column in the line
    end: int


def tokens_of(line: str) -> list[Token]:
    return [Token(m.lastgroup, m.group(), m.start(), m.end()) for m in TOKEN.finditer(line)]


# ---------------------------------------------------------------------------------------------------
# Lines never mutated: preprocessor lines, statements that only assert or build a diagnostic (assert,
# static_assert, throw, and their continuation lines up to the closing semicolon), and lines with a
# string literal, which build the text of a diagnostic (describe, findings).

SKIPPED_STATEMENT = re.compile(r"\b(assert|static_assert|throw)\b")
STRING_LITERAL = re.compile(r'"')


def mutable_lines(blanked: str) -> list[tuple[int, str]]:
    """(line number, blanked line) of every line the mutator may touch."""
    result = []
    in_skipped_statement = False
    for number, line in enumerate(blanked.splitlines(), start=1):
        stripped = line.strip()
        if stripped.startswith("#"):
            continue
        if in_skipped_statement or SKIPPED_STATEMENT.search(line):
            in_skipped_statement = not stripped.endswith(";") and not stripped.endswith("}")
            continue
        if STRING_LITERAL.search(line):
            continue
        result.append((number, line))
    return result


# ---------------------------------------------------------------------------------------------------
# Deciding what a token is. Angle brackets of templates and casts are no comparisons; a `-` after an
# operand is binary, otherwise unary.

TYPE_LIKE = {"ident", "number"}
TYPE_OPS = {"::", ",", "*", "&", "<", ">", ">>", "(", ")"}


def template_brackets(tokens: list[Token]) -> set[int]:
    """Indices of the `<` and `>` (or `>>`) tokens that open and close template argument lists."""
    brackets: set[int] = set()
    for i, tok in enumerate(tokens):
        if tok.text != "<" or i == 0 or tokens[i - 1].kind != "ident" or i in brackets:
            continue
        depth, j, inside = 1, i + 1, [i]
        while j < len(tokens) and depth > 0:
            t = tokens[j]
            if t.kind not in TYPE_LIKE and t.text not in TYPE_OPS:
                break
            if t.text == "<":
                depth += 1
                inside.append(j)
            elif t.text in (">", ">>"):
                depth -= 1 if t.text == ">" else 2
                inside.append(j)
            j += 1
        if depth <= 0:
            brackets.update(inside)
    return brackets


def is_operand_end(tok: Token | None) -> bool:
    return tok is not None and (tok.kind in TYPE_LIKE or tok.text in (")", "]")) and tok.text not in KEYWORDS


KEYWORDS = {"return", "if", "else", "for", "while", "case", "const", "auto", "co_return", "operator"}


# ---------------------------------------------------------------------------------------------------
# The operators. Each yields (operator name, column start, column end, replacement) for one line.

RELATIONAL_FLIPS = {  # comparison flips: the opposite relation
    "<": ("lt-to-gt", ">"), ">": ("gt-to-lt", "<"), "<=": ("le-to-ge", ">="), ">=": ("ge-to-le", "<="),
    "==": ("eq-to-ne", "!="), "!=": ("ne-to-eq", "=="),
}
BOUNDARY_SHIFTS = {  # `<` for `<=` and back: the boundary case on the other side
    "<": ("lt-to-le", "<="), "<=": ("le-to-lt", "<"), ">": ("gt-to-ge", ">="), ">=": ("ge-to-gt", ">"),
}
# Sign changes of exact predicates' results (CGAL's enumerations) and of arithmetic.
SIGN_SWAPS = {
    "POSITIVE": "NEGATIVE", "NEGATIVE": "POSITIVE",
    "ON_POSITIVE_SIDE": "ON_NEGATIVE_SIDE", "ON_NEGATIVE_SIDE": "ON_POSITIVE_SIDE",
    "ON_BOUNDED_SIDE": "ON_UNBOUNDED_SIDE", "ON_UNBOUNDED_SIDE": "ON_BOUNDED_SIDE",
    "SMALLER": "LARGER", "LARGER": "SMALLER",
    "ON_ORIENTED_BOUNDARY": "ON_POSITIVE_SIDE", "ON_BOUNDARY": "ON_BOUNDED_SIDE",
}


def comparison_mutations(tokens, brackets):
    for i, tok in enumerate(tokens):
        if i in brackets or tok.text not in RELATIONAL_FLIPS:
            continue
        name, repl = RELATIONAL_FLIPS[tok.text]
        yield name, tok.start, tok.end, repl
        if tok.text in BOUNDARY_SHIFTS:
            name, repl = BOUNDARY_SHIFTS[tok.text]
            yield name, tok.start, tok.end, repl


def sign_mutations(tokens, brackets):
    for i, tok in enumerate(tokens):
        previous = tokens[i - 1] if i > 0 else None
        if tok.kind == "ident" and tok.text in SIGN_SWAPS:
            yield "sign-" + tok.text.lower().replace("_", "-"), tok.start, tok.end, SIGN_SWAPS[tok.text]
        elif tok.text in ("+", "-") and is_operand_end(previous):
            yield ("plus-to-minus", tok.start, tok.end, "-") if tok.text == "+" else ("minus-to-plus", tok.start, tok.end, "+")
        elif tok.text == "-" and not is_operand_end(previous) and i + 1 < len(tokens) and tokens[i + 1].kind in TYPE_LIKE | {"op"}:
            yield "drop-unary-minus", tok.start, tok.end, ""
        elif tok.text in ("+=", "-="):
            yield ("plus-eq-to-minus-eq", tok.start, tok.end, "-=") if tok.text == "+=" else ("minus-eq-to-plus-eq", tok.start, tok.end, "+=")


def condition_mutations(tokens):
    """Dropped conditions: one side of && or ||, a logical not, a whole if condition."""
    for i, tok in enumerate(tokens):
        if tok.text == "&&":
            yield "and-to-or", tok.start, tok.end, "||"
        elif tok.text == "||":
            yield "or-to-and", tok.start, tok.end, "&&"
        elif tok.text == "!" and i + 1 < len(tokens):
            yield "drop-not", tok.start, tok.end, ""
        elif tok.text == "if" and i + 1 < len(tokens) and tokens[i + 1].text == "(":
            close = matching_paren(tokens, i + 1)
            # Only conditions without an init-statement: `if (x; cond)` keeps its declaration.
            if close is not None and not any(t.text == ";" for t in tokens[i + 2:close]):
                yield "if-false", tokens[i + 1].end, tokens[close].start, "false"


def matching_paren(tokens, open_index):
    depth = 0
    for j in range(open_index, len(tokens)):
        if tokens[j].text == "(":
            depth += 1
        elif tokens[j].text == ")":
            depth -= 1
            if depth == 0:
                return j
    return None


def loop_mutations(tokens, brackets, line):
    """Off-by-one in counted loops: start one later, or stop one earlier (bound minus one)."""
    for i, tok in enumerate(tokens):
        if tok.text != "for" or i + 1 >= len(tokens) or tokens[i + 1].text != "(":
            continue
        close = matching_paren(tokens, i + 1)
        if close is None:
            continue
        semis = [j for j in range(i + 2, close) if tokens[j].text == ";"]
        if len(semis) != 2:
            continue  # range-for: no index to shift
        first, second = semis
        init = [j for j in range(i + 2, first) if tokens[j].text == "="]
        if init and init[-1] + 1 < first and tokens[init[-1] + 1].kind in TYPE_LIKE:
            start_tok = tokens[init[-1] + 1]
            yield "loop-start-plus-one", start_tok.start, tokens[first - 1].end, source_text(line, tokens, init[-1] + 1, first) + " + 1"
        bound = [j for j in range(first + 1, second) if tokens[j].text in ("<", "<=", "!=") and j not in brackets]
        if bound:
            b = bound[0]
            end = second
            for j in range(b + 1, second):  # the bound ends at a top-level && or ||
                if tokens[j].text in ("&&", "||"):
                    end = j
                    break
            if b + 1 < end:
                yield "loop-bound-minus-one", tokens[b + 1].start, tokens[end - 1].end, "(" + source_text(line, tokens, b + 1, end) + ") - 1"


def source_text(line, tokens, begin, end):
    """The line's text from token begin to the end of token end - 1."""
    return line[tokens[begin].start:tokens[end - 1].end]


# Arguments that are never interchangeable with another argument of the same call: swapping them only
# makes a mutant that does not compile.
CONTEXT_ARGUMENTS = {"mesh", "geometry", "report", "options", "threads", "mesh_"}
# Functions symmetric in their first two arguments: swapping them makes an equivalent mutant by
# construction, so none is made.
SYMMETRIC_FUNCTIONS = {"min", "max", "squared_distance", "collinear", "coplanar", "merged", "midpoint", "swap",
                       "meets", "gcd", "lcm"}


def is_plain_argument(tokens, begin, end):
    """An argument that is an expression of names, members, indices and numbers, not a declaration
    (two names in a row, or `Type& name`), a lambda, an iterator or a context object."""
    part = tokens[begin:end]
    if any(t.text in ("{", "=", "[&]", "begin", "end", "cbegin", "cend", "rbegin", "rend") for t in part):
        return False
    if len(part) == 1 and part[0].text in CONTEXT_ARGUMENTS:
        return False
    for x, y in zip(part, part[1:]):
        if x.kind == "ident" and y.kind == "ident":
            return False
    return not (len(part) >= 3 and part[-1].kind == "ident" and part[-2].text in ("&", "&&", "*") and part[-3].kind == "ident")


def swap_mutations(tokens, line):
    """Swapped arguments: the first two top-level arguments of a call, when both are plain."""
    for i, tok in enumerate(tokens):
        if tok.kind != "ident" or tok.text in KEYWORDS | SYMMETRIC_FUNCTIONS | {"for", "while", "switch", "sizeof", "return"}:
            continue
        if i + 1 >= len(tokens) or tokens[i + 1].text != "(" or (i > 0 and tokens[i - 1].kind == "ident"
                                                                   and tokens[i - 1].text not in KEYWORDS):
            continue  # `Type name(` declares a function or a variable
        close = matching_paren(tokens, i + 1)
        if close is None:
            continue
        args = split_arguments(tokens, i + 2, close)
        if len(args) < 2 or not all(is_plain_argument(tokens, a, b) for a, b in args[:2]):
            continue
        (a0, a1), (b0, b1) = args[0], args[1]
        first, second = source_text(line, tokens, a0, a1), source_text(line, tokens, b0, b1)
        if first == second:
            continue
        yield "swap-args", tokens[a0].start, tokens[b1 - 1].end, second + ", " + first


def split_arguments(tokens, begin, end):
    """(begin, end) token ranges of the top-level arguments between two parentheses."""
    args, depth, start = [], 0, begin
    for j in range(begin, end):
        t = tokens[j].text
        if t in ("(", "[", "{"):
            depth += 1
        elif t in (")", "]", "}"):
            depth -= 1
        elif t == "," and depth == 0:
            args.append((start, j))
            start = j + 1
    if start < end:
        args.append((start, end))
    return [a for a in args if a[0] < a[1]]


# ---------------------------------------------------------------------------------------------------
# Mutants.

@dataclasses.dataclass(frozen=True)
class Mutant:
    id: str
    path: Path  # absolute
    line: int  # 1-based
    start: int  # column range in the line
    end: int
    replacement: str
    original: str  # the original line, for the listing

    @property
    def file_label(self) -> str:
        return str(self.path.relative_to(SOURCE_DIR))

    def mutated_line(self) -> str:
        return self.original[:self.start] + self.replacement + self.original[self.end:]


def source_files() -> list[Path]:
    return sorted(SOURCE_DIR.rglob("*.cpp"), key=lambda p: str(p.relative_to(SOURCE_DIR)))


def mutants_of(path: Path) -> list[Mutant]:
    text = path.read_text()
    original_lines = text.splitlines()
    mutants = []
    for number, blanked in mutable_lines(blank_comments_and_literals(text)):
        tokens = tokens_of(blanked)
        original = original_lines[number - 1]  # same columns as the blanked line; literals intact
        brackets = template_brackets(tokens)
        found = [*comparison_mutations(tokens, brackets), *sign_mutations(tokens, brackets),
                 *condition_mutations(tokens), *loop_mutations(tokens, brackets, original),
                 *swap_mutations(tokens, original)]
        found.sort(key=lambda m: (m[1], m[0]))
        seen: dict[str, int] = defaultdict(int)
        label = str(path.relative_to(SOURCE_DIR))
        for name, start, end, replacement in found:
            seen[name] += 1
            suffix = "" if seen[name] == 1 else f"#{seen[name]}"
            mutants.append(Mutant(f"{label}:{number}:{name}{suffix}", path, number, start, end, replacement, original_lines[number - 1]))
    return mutants


def all_mutants() -> list[Mutant]:
    return [m for path in source_files() for m in mutants_of(path)]


def spread_sample(mutants: list[Mutant], size: int, seed: int) -> list[Mutant]:
    """A deterministic sample that covers every file: the size is shared among the files in proportion
    to their mutants (at least one each, largest remainders first), and each file's share is drawn with
    the seeded generator. The result is in the list's order (file, line)."""
    by_file: dict[str, list[Mutant]] = defaultdict(list)
    for m in mutants:
        by_file[m.file_label].append(m)
    if size >= len(mutants):
        return list(mutants)
    total = len(mutants)
    quotas = {f: max(1, size * len(ms) // total) for f, ms in by_file.items()}
    remainders = sorted(by_file, key=lambda f: (-(size * len(by_file[f]) % total), f))
    for f in remainders:
        if sum(quotas.values()) >= size:
            break
        if quotas[f] < len(by_file[f]):
            quotas[f] += 1
    rng = random.Random(seed)
    chosen = set()
    for f in sorted(by_file):
        chosen.update(m.id for m in rng.sample(by_file[f], min(quotas[f], len(by_file[f]))))
    return [m for m in mutants if m.id in chosen]


# ---------------------------------------------------------------------------------------------------
# Running one mutant.

@dataclasses.dataclass
class Outcome:
    mutant: Mutant
    status: str  # "killed", "survived", "timeout", "not compiled"
    test: str = ""  # the first failing test, or the first compiler error
    seconds: float = 0.0
    equivalent: str = ""  # for a survivor judged equivalent: why (scripts/mutate-equivalent.txt)


class Restorer:
    """Keeps the original text of the file being mutated and puts it back, also on SIGINT/SIGTERM.
    After a restore the file is touched, so that ninja rebuilds the original before the next mutant."""

    def __init__(self):
        self.saved: tuple[Path, bytes] | None = None

    def write_mutant(self, mutant: Mutant) -> None:
        original = mutant.path.read_bytes()
        self.saved = (mutant.path, original)
        lines = original.decode().split("\n")
        assert lines[mutant.line - 1] == mutant.original, f"{mutant.id}: the source changed since the list was made"
        lines[mutant.line - 1] = mutant.mutated_line()
        mutant.path.write_bytes("\n".join(lines).encode())

    def restore(self) -> None:
        if self.saved is None:
            return
        path, original = self.saved
        path.write_bytes(original)
        now = time.time()
        os.utime(path, (now, now))
        self.saved = None


def build(build_dir: Path, timeout: float) -> tuple[bool, str]:
    """(built, the first compiler error) of the check targets, one job at a time."""
    try:
        result = subprocess.run(["ninja", "-C", str(build_dir), "-j1", *TARGETS], stdout=subprocess.PIPE,
                                stderr=subprocess.STDOUT, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return False, "(build timeout)"
    errors = [line for line in result.stdout.splitlines() if "error:" in line]
    return result.returncode == 0, (errors[0].split("error:", 1)[1].strip()[:100] if errors else "")


FAILED_TEST = re.compile(r"^\s*\d+ - (\S+) \((.+)\)\s*$", re.MULTILINE)


def run_ctest(build_dir: Path, selection: list[str], jobs: int, test_timeout: float) -> tuple[str, str]:
    """("passed" | "failed" | "timeout", first failing test) of one ctest run that stops at its first failure."""
    command = ["ctest", "--test-dir", str(build_dir), *selection, "-j", str(jobs), "--timeout", str(test_timeout),
               "--stop-on-failure", "--output-on-failure"]
    try:
        result = subprocess.run(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                                timeout=test_timeout * 4 + 120)
    except subprocess.TimeoutExpired:
        return "timeout", "(ctest)"
    if result.returncode == 0:
        return "passed", ""
    failures = FAILED_TEST.findall(result.stdout)
    if not failures:
        return "failed", "(ctest: " + (result.stdout.strip().splitlines() or ["no output"])[-1] + ")"
    name, reason = failures[0]
    return ("timeout" if "Timeout" in reason else "failed"), name


def run_tests(build_dir: Path, jobs: int, test_timeout: float) -> tuple[str, str]:
    # The fuzz replay first: under a second, and it kills many mutants.
    for selection in (["-R", r"^fuzz\.check\.replay$"], ["-L", "check"]):
        verdict, test = run_ctest(build_dir, selection, jobs, test_timeout)
        if verdict != "passed":
            return verdict, test
    return "passed", ""


def run_mutant(mutant: Mutant, build_dir: Path, restorer: Restorer, args) -> Outcome:
    begin = time.monotonic()
    try:
        restorer.write_mutant(mutant)
        built, error = build(build_dir, args.build_timeout)
        if not built:
            return Outcome(mutant, "not compiled", error, time.monotonic() - begin)
        verdict, test = run_tests(build_dir, args.jobs, args.test_timeout)
    finally:
        restorer.restore()
    status = {"passed": "survived", "failed": "killed", "timeout": "timeout"}[verdict]
    return Outcome(mutant, status, test, time.monotonic() - begin)


# ---------------------------------------------------------------------------------------------------
# Reporting.

def summary_counts(outcomes: list[Outcome]) -> dict[str, int]:
    counts = {s: sum(o.status == s for o in outcomes) for s in ("not compiled", "killed", "survived", "timeout")}
    counts["mutants"] = len(outcomes)
    counts["compiled"] = len(outcomes) - counts["not compiled"]
    counts["equivalent"] = sum(o.status == "survived" and bool(o.equivalent) for o in outcomes)
    return counts


def score(counts: dict[str, int]) -> str:
    # Timeouts are killed mutants, counted apart so that they can be read apart.
    killed = counts["killed"] + counts["timeout"]
    judged = killed + counts["survived"]
    return f"{100.0 * killed / judged:.1f} %" if judged else "n/a"


def score_without_equivalent(counts: dict[str, int]) -> str:
    return score({**counts, "survived": counts["survived"] - counts["equivalent"]})


def summary_line(counts: dict[str, int]) -> str:
    return (f"mutants {counts['mutants']}, not compiled {counts['not compiled']}, compiled {counts['compiled']}, "
            f"killed {counts['killed']}, timeouts {counts['timeout']}, survived {counts['survived']} "
            f"(judged equivalent {counts['equivalent']}), "
            f"score (killed + timeouts) / (killed + timeouts + survived) = {score(counts)}, "
            f"without the equivalent survivors {score_without_equivalent(counts)}")


def markdown_report(outcomes: list[Outcome], command: str) -> str:
    counts = summary_counts(outcomes)
    lines = [f"Command: `{command}`", "", f"Summary: {summary_line(counts)}.", "",
             "| file | mutants | not compiled | killed | timeouts | survived | score |",
             "|---|---:|---:|---:|---:|---:|---:|"]
    by_file: dict[str, list[Outcome]] = defaultdict(list)
    for o in outcomes:
        by_file[o.mutant.file_label].append(o)
    for f in sorted(by_file):
        c = summary_counts(by_file[f])
        lines.append(f"| `{f}` | {c['mutants']} | {c['not compiled']} | {c['killed']} | {c['timeout']} | {c['survived']} | {score(c)} |")
    c = counts
    lines.append(f"| **all** | {c['mutants']} | {c['not compiled']} | {c['killed']} | {c['timeout']} | {c['survived']} | {score(c)} |")
    survivors = [o for o in outcomes if o.status == "survived"]
    lines += ["", f"Survivors ({len(survivors)}):", "", "| mutant | change | verdict |", "|---|---|---|"]
    for o in survivors:
        verdict = f"equivalent: {o.equivalent}" if o.equivalent else "no verdict in scripts/mutate-equivalent.txt"
        lines.append(f"| `{o.mutant.id}` | {change_text(o.mutant)} | {verdict.replace('|', '&#124;')} |")
    lines += ["", "All mutants:", "", "| mutant | change | result | first failing test (compiler error) |", "|---|---|---|---|"]
    for o in outcomes:
        lines.append(f"| `{o.mutant.id}` | {change_text(o.mutant)} | {o.status} | {o.test.replace('|', '&#124;')} |")
    return "\n".join(lines) + "\n"


def change_text(mutant: Mutant) -> str:
    change = f"`{mutant.original[mutant.start:mutant.end].strip()}` → `{mutant.replacement.strip()}`"
    return change.replace("|", "&#124;")


def read_equivalents(path: Path) -> dict[str, str]:
    """Mutant id -> why it is equivalent, from lines `ID<TAB>reason` (# starts a comment line)."""
    if not path.exists():
        return {}
    verdicts = {}
    for line in path.read_text().splitlines():
        if line.strip() and not line.startswith("#"):
            mutant_id, _, reason = line.partition("\t")
            verdicts[mutant_id.strip()] = reason.strip()
    return verdicts


def check_sources_clean() -> bool:
    diff = subprocess.run(["git", "-C", str(ROOT), "diff", "--quiet", "--", "src/check"])
    return diff.returncode == 0


# ---------------------------------------------------------------------------------------------------

def parse_arguments(argv):
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--build", type=Path, default=ROOT / "build" / "mut", help="a configured Ninja build directory")
    parser.add_argument("--list", action="store_true", help="print the mutants and run nothing")
    parser.add_argument("--only", nargs="+", metavar="ID", help="run only these mutants")
    parser.add_argument("--limit", type=int, help="run at most N mutants (the first N of the selection)")
    parser.add_argument("--sample", type=int, help="a deterministic spread sample of N mutants across the files")
    parser.add_argument("--seed", type=int, default=21, help="the sample's seed (default 21)")
    parser.add_argument("--report", type=Path, help="write a markdown table of the results to FILE")
    parser.add_argument("--equivalent", type=Path, default=ROOT / "scripts" / "mutate-equivalent.txt",
                        help="survivors judged equivalent, `ID<TAB>reason` per line (default scripts/mutate-equivalent.txt)")
    parser.add_argument("--jobs", type=int, default=2, help="ctest -j (default 2; the machine has 2 shared cores)")
    parser.add_argument("--test-timeout", type=float, default=60, help="seconds per test (default 60)")
    parser.add_argument("--build-timeout", type=float, default=900, help="seconds per rebuild (default 900)")
    return parser.parse_args(argv)


def select(mutants: list[Mutant], args) -> list[Mutant]:
    if args.only:
        known = {m.id: m for m in mutants}
        unknown = [i for i in args.only if i not in known]
        if unknown:
            sys.exit(f"unknown mutant ids: {' '.join(unknown)} (see --list)")
        return [m for m in mutants if m.id in set(args.only)]
    if args.sample:
        mutants = spread_sample(mutants, args.sample, args.seed)
    if args.limit is not None:
        mutants = mutants[:args.limit]
    return mutants


def raise_keyboard_interrupt(signum, frame):
    raise KeyboardInterrupt(f"signal {signum}")


def main(argv=None) -> int:
    args = parse_arguments(argv)
    if not check_sources_clean():
        # The list is made from the sources as they are: during another run they hold its mutant.
        print("warning: src/check differs from git; the list is not the committed sources' list", file=sys.stderr)
    chosen = select(all_mutants(), args)
    if args.list:
        for m in chosen:
            print(f"{m.id}\t{m.mutated_line().strip()}")
        print(f"{len(chosen)} mutants", file=sys.stderr)
        return 0
    if not check_sources_clean():
        sys.exit("src/check has uncommitted changes: a mutant run needs the committed sources")
    # Both signals restore the source: SIGINT explicitly too, since a shell starts background jobs with
    # SIGINT ignored and Python then installs no handler of its own.
    signal.signal(signal.SIGINT, raise_keyboard_interrupt)
    signal.signal(signal.SIGTERM, raise_keyboard_interrupt)
    restorer = Restorer()
    equivalents = read_equivalents(args.equivalent)
    outcomes: list[Outcome] = []
    command = "python3 scripts/mutate.py " + " ".join(argv if argv is not None else sys.argv[1:])
    started = time.monotonic()
    try:
        if not build(args.build, args.build_timeout)[0]:
            sys.exit("the unmutated sources do not build")
        for index, mutant in enumerate(chosen, start=1):
            outcome = run_mutant(mutant, args.build, restorer, args)
            if outcome.status == "survived":
                outcome.equivalent = equivalents.get(mutant.id, "")
            outcomes.append(outcome)
            counts = summary_counts(outcomes)
            print(f"[{index}/{len(chosen)}] {outcome.status:<12} {mutant.id}  {outcome.test}  ({outcome.seconds:.0f} s; "
                  f"score so far {score(counts)}, elapsed {(time.monotonic() - started) / 60:.1f} min)", flush=True)
    except KeyboardInterrupt:
        print("interrupted: the results so far are partial", file=sys.stderr)
    finally:
        restorer.restore()
        build(args.build, args.build_timeout)  # the build tree back to the original sources
    clean = check_sources_clean()
    print(("src/check is clean (git diff)" if clean else "WARNING: src/check differs from git after the run"), flush=True)
    counts = summary_counts(outcomes)
    print("summary: " + summary_line(counts))
    for o in outcomes:
        if o.status == "survived":
            verdict = f"  [equivalent: {o.equivalent}]" if o.equivalent else ""
            print(f"survivor: {o.mutant.id}  {o.mutant.mutated_line().strip()}{verdict}")
    if args.report:
        args.report.parent.mkdir(parents=True, exist_ok=True)
        args.report.write_text(markdown_report(outcomes, command))
    return 0 if clean else 1


if __name__ == "__main__":
    sys.exit(main())

#!/usr/bin/env python3
"""Replaces the text between `<!-- NAME:begin -->` and `<!-- NAME:end -->` of a Markdown file by the
contents of another file (the generated tables of docs/testing.md and docs/fuzzing.md).

    replace_marked.py FILE NAME NEW_CONTENT_FILE"""
import sys


def main():
    path, name, content = sys.argv[1], sys.argv[2], open(sys.argv[3]).read().strip()
    text = open(path).read()
    begin, end = f"<!-- {name}:begin -->", f"<!-- {name}:end -->"
    if text.count(begin) != 1 or text.count(end) != 1:
        sys.exit(f"{path}: expected one {begin} and one {end}")
    head, rest = text.split(begin)
    _, tail = rest.split(end)
    open(path, "w").write(f"{head}{begin}\n{content}\n{end}{tail}")


if __name__ == "__main__":
    main()

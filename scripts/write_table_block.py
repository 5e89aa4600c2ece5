#!/usr/bin/env python3
"""Replaces the generated block of a page: the text between `<!-- NAME: begin -->` and
`<!-- NAME: end -->` in PATH becomes TEXT. The benchmark scripts' --write uses it.

    scripts/write_table_block.py PATH NAME TEXT
"""
import sys

path, name, table = sys.argv[1:4]
text = open(path).read()
begin, end = f"<!-- {name}: begin -->", f"<!-- {name}: end -->"
if begin not in text or end not in text:
    sys.exit(f"{path} has no {name} block")
head, rest = text.split(begin, 1)
_, tail = rest.split(end, 1)
open(path, "w").write(head + begin + "\n" + table + "\n" + end + tail)
print(f"wrote the table into {path}")

"""Splices the ensembles' generated tables into a document.

`include_tables.py DOC REPORT` replaces, in the Markdown file `DOC`, the
text between each `<!-- ensemble NAME -->` line and the next
`<!-- /ensemble -->` line by `REPORT/NAME_table.md` (written by
`aggregate.py`), so that no number of those tables is copied by hand.
A marker without its end, or a table that does not exist, is an error
naming it; the document is then left as it was.
"""

import re
import sys
from pathlib import Path

BLOCK = re.compile(r"(<!-- ensemble (\S+) -->\n)(.*?)(<!-- /ensemble -->)", re.S)


def splice(text, report):
    """`text` with every marked block replaced by its table."""
    starts = len(re.findall(r"<!-- ensemble \S+ -->", text))
    if starts != len(BLOCK.findall(text)):
        raise ValueError("an `<!-- ensemble NAME -->` marker without its `<!-- /ensemble -->`")

    def table(m):
        path = Path(report) / f"{m.group(2)}_table.md"
        if not path.exists():
            raise ValueError(f"ensemble {m.group(2)}: no table {path} (run the workflow first)")
        return m.group(1) + path.read_text() + m.group(4)

    return BLOCK.sub(table, text)


def main(argv):
    if len(argv) != 2:
        sys.exit("usage: include_tables.py DOC REPORT")
    doc = Path(argv[0])
    try:
        text = splice(doc.read_text(), argv[1])
    except ValueError as e:
        sys.exit(f"{doc}: {e}")
    doc.write_text(text)


if __name__ == "__main__":
    main(sys.argv[1:])

#!/usr/bin/env python3
"""Fails (exit 1, one line per offence) when a file cites documentation that is not in the repository.

A citation is a path to a Markdown file (`docs/mechanics.md`, `[cli.md](cli.md#parameters)`, a bare
`contacts.md` in a code comment) or any path under docs/ or spec/. Each must name a file or folder of
the repository: a relative path is looked up from the citing file's folder, the repository root and
docs/; a documentation path (a .md file, or one through a docs/ or spec/ folder) that climbs out of
the repository (`../` past its root, from the citing file) is an offence wherever it points. What
follows a Markdown citation must exist in that file too:
  - a section: `section 5.3`, `sections 2, 3 and 5`, `§4`, or a bare number (`mechanics.md 4.6`,
    `contacts.md 3.3-3.5`) names a numbered heading (`### 5.3 ...`);
  - a rule (`rule 5`, `rules 3, 5 and 7`) names a top-level numbered list item (`5. ...`);
  - a table id (`E2`, `F1-F7`) names a table row (`| E2 |`);
  - a quoted heading (`plan-format.md, "What makes a plan valid"`) and an anchor (`cli.md#parameters`,
    GitHub's heading slugs) name a heading.
In a Markdown file, `section N` without a file before it on the line cites that file's own section N.

A path may hold a glob (`docs/benchmarks/logs/cmrrt100.*.log`): some file must match it. Anchors
are headings' slugs or HTML anchors (`<a id="parameters"></a>`); a quoted heading may omit a
parenthesised tail ("Scale" for "Scale (issue 17)").

Not scanned: .git, build trees (a folder holding CMakeCache.txt or named build*), binary files, this
script (its patterns are examples) and its fixture (tests/doc-references/). NOT_DOCUMENTATION lists
the .md names that are not citations of this repository's documentation.

usage: scripts/check-doc-references.py [REPOSITORY]   (default: the repository this script is in)
"""
import pathlib
import re
import sys

# Markdown names in the repository that are not citations of its documentation, and why.
NOT_DOCUMENTATION = {
    "table1.md": "the table benchmarks/report writes (any folder)",
    "doc/markdown/benchmark.md": "OMPL's own documentation of its benchmark log",
}
FIXTURE = pathlib.PurePosixPath("tests/doc-references")
SELF = pathlib.PurePosixPath("scripts/check-doc-references.py")

NUMBER = r"\d+(?:\.\d+)*"
JOIN = r"(?:\s*(?:-|–|,|/|and|or|to)\s*)"
REFERENCE = re.compile(r"(?<![\w./-])((?:\.\./)*(?:[\w.-]+/)*[\w-][\w.-]*\.md)(?:#([\w-]+))?(?![\w-])")
DOCS_PATH = re.compile(r"(?<![\w./-])((?:docs|spec)/[\w./*-]*[\w*-])")
UP_PATH = re.compile(r"(?<![\w./-])((?:\.\./)+[\w.-]+(?:/[\w.-]+)*)")
# What may follow a citation: closing brackets or quotes, then a comma, then the part cited.
LEAD = r"^[\])`'*]*,?\s*"
SECTIONS = re.compile(LEAD + r"(?:sections?|§)\s*(" + NUMBER + r"(?:" + JOIN + NUMBER + r")*)")
BARE_SECTIONS = re.compile(r"^[\])`'*]*,?[ \t]+(" + NUMBER + r")(?:\([a-z]\))?((?:" + JOIN + NUMBER + r"(?![\w/]))*)(?![\w/%])")
RULES = re.compile(LEAD + r"rules?\s+(\d+(?:" + JOIN + r"\d+)*)")
TABLE_IDS = re.compile(LEAD + r"([A-Z]\d+[a-z]?(?:" + JOIN + r"[A-Z]\d+[a-z]?)*)\b")
QUOTED = re.compile(LEAD + r'"([^"]+)"')
OWN_SECTION = re.compile(r"\bsections?\s+(" + NUMBER + r"(?:" + JOIN + NUMBER + r")*)")
COMMENT_MARK = re.compile(r"^\s*(?:///?|#|\*|--)?\s*")


def skipped_dir(path: pathlib.Path, root: pathlib.Path) -> bool:
    relative = pathlib.PurePosixPath(path.relative_to(root).as_posix())
    return (path.name == ".git" or path.name.startswith("build") or (path / "CMakeCache.txt").exists()
            or relative == FIXTURE)


def text_files(root: pathlib.Path):
    """Every UTF-8 text file under root, depth first in name order."""
    def walk(folder: pathlib.Path):
        for entry in sorted(folder.iterdir()):
            if entry.is_dir() and not entry.is_symlink():
                if not skipped_dir(entry, root):
                    yield from walk(entry)
            elif entry.is_file() and pathlib.PurePosixPath(entry.relative_to(root).as_posix()) != SELF:
                data = entry.read_bytes()
                if b"\0" in data:
                    continue
                try:
                    yield entry, data.decode("utf-8")
                except UnicodeDecodeError:
                    continue
    yield from walk(root)


def slug(heading: str) -> str:
    """GitHub's anchor of a heading: lower case, punctuation dropped, spaces as hyphens."""
    return re.sub(r"[^\w\- ]", "", heading.strip().lower()).replace(" ", "-")


class Document:
    """The headings, numbered sections, rules and table ids of one Markdown file."""

    def __init__(self, text: str):
        self.headings = []
        self.sections = set()
        self.rules = set()
        self.table_ids = set()
        self.anchors = set(re.findall(r"<a\s+(?:id|name)=\"([^\"]+)\"", text))
        fenced = False
        for line in text.splitlines():
            if line.startswith("```"):
                fenced = not fenced
            if fenced:
                continue
            heading = re.match(r"^#+\s+(.*?)\s*#*$", line)
            if heading:
                self.headings.append(heading.group(1))
                number = re.match(r"^(" + NUMBER + r")\.?(?:\s|$)", heading.group(1))
                if number:
                    self.sections.add(number.group(1))
            rule = re.match(r"^(\d+)\.\s", line)
            if rule:
                self.rules.add(rule.group(1))
            row = re.match(r"^\|\s*([A-Z]\d+[a-z]?)\s*\|", line)
            if row:
                self.table_ids.add(row.group(1))
        self.anchors |= {slug(heading) for heading in self.headings}
        self.plain_headings = {re.sub(r"^" + NUMBER + r"\.?\s*", "", h).strip("`* ").lower() for h in self.headings}

    def has_heading(self, quoted: str) -> bool:
        quoted = quoted.strip().lower()
        return any(h == quoted or h.startswith(quoted + " (") for h in self.plain_headings)


def numbers_in(text: str):
    return re.findall(NUMBER, text)


def ids_in(text: str):
    """Table ids, with a range such as F1-F7 expanded."""
    ids = []
    for first, last in re.findall(r"([A-Z]\d+[a-z]?)(?:\s*[-–]\s*([A-Z]\d+[a-z]?))?", text):
        ids.append(first)
        if last:
            ids.append(last)
    return ids


class Checker:
    def __init__(self, root: pathlib.Path):
        self.root = root.resolve()
        self.documents = {}
        self.offences = []

    def document(self, path: pathlib.Path) -> Document:
        if path not in self.documents:
            self.documents[path] = Document(path.read_text(encoding="utf-8"))
        return self.documents[path]

    def resolve(self, cited: str, citing: pathlib.Path):
        """The repository file or folder `cited` names from `citing`; None if none; 'outside' if it
        leaves the repository."""
        bases = [citing.parent, self.root, self.root / "docs"]
        for base in bases:
            if "*" in cited:
                if any(self.root in match.resolve().parents for match in base.glob(cited)):
                    return self.root
                continue
            candidate = (base / cited).resolve()
            if candidate != self.root and self.root not in candidate.parents:
                if base == citing.parent and cited.startswith("../"):
                    return "outside"
                continue
            if candidate.exists():
                return candidate
        return None

    def offence(self, where: str, what: str):
        self.offences.append(f"{where}: {what}")

    def check_parts(self, where: str, cited: str, document: Document, anchor, tail: str):
        if anchor and anchor not in document.anchors:
            self.offence(where, f"{cited} has no heading #{anchor}")
        # (patterns, how the cited names are read, where the document keeps them, what they are)
        kinds = [((SECTIONS, BARE_SECTIONS), numbers_in, document.sections, "section"),
                 ((RULES,), numbers_in, document.rules, "rule"),
                 ((TABLE_IDS,), ids_in, document.table_ids, "table row")]
        for patterns, names_in, present, kind in kinds:
            match = next((m for m in (pattern.match(tail) for pattern in patterns) if m), None)
            if match:
                for name in names_in(match.group(0)):
                    if name not in present:
                        self.offence(where, f"{cited} has no {kind} {name}")
                return
        match = QUOTED.match(tail)
        if match and not document.has_heading(match.group(1)):
            self.offence(where, f"{cited} has no heading \"{match.group(1)}\"")

    def check_line(self, path: pathlib.Path, number: int, line: str, next_line: str):
        where = f"{path.relative_to(self.root).as_posix()}:{number}"
        for match in UP_PATH.finditer(line):
            cited = match.group(1)
            parts = cited.split("/")
            if not (cited.endswith(".md") or "docs" in parts or "spec" in parts):
                continue
            climbed = (path.parent / cited).resolve()
            if climbed != self.root and self.root not in climbed.parents:
                self.offence(where, f"cites {cited}, outside the repository")
        cited_spans = []
        for match in REFERENCE.finditer(line):
            cited, anchor = match.group(1), match.group(2)
            cited_spans.append(match.span())
            if cited in NOT_DOCUMENTATION or cited.rsplit("/", 1)[-1] in NOT_DOCUMENTATION:
                continue
            target = self.resolve(cited, path)
            if target == "outside":
                continue  # reported with the other paths that climb out (UP_PATH)
            if target is None:
                self.offence(where, f"cites {cited}, which is not in the repository")
                continue
            if target.is_file():
                tail = line[match.end():]
                if not tail.strip():
                    tail = " " + COMMENT_MARK.sub("", next_line)
                self.check_parts(where, cited, self.document(target), anchor, tail)
        for match in DOCS_PATH.finditer(line):
            cited = match.group(1).rstrip(".")
            if any(start <= match.start() < end for start, end in cited_spans):
                continue
            if self.resolve(cited, path) is None:
                self.offence(where, f"cites {cited}, which is not in the repository")
        if path.suffix == ".md":
            for match in OWN_SECTION.finditer(line):
                if REFERENCE.search(line[max(0, match.start() - 60):match.start()]):
                    continue
                own = self.document(path.resolve())
                for section in numbers_in(match.group(1)):
                    if section not in own.sections:
                        self.offence(where, f"{path.name} has no section {section} (its own)")

    def run(self) -> int:
        for path, text in text_files(self.root):
            lines = text.splitlines()
            for index, line in enumerate(lines):
                self.check_line(path, index + 1, line, lines[index + 1] if index + 1 < len(lines) else "")
        for offence in self.offences:
            print(offence)
        if self.offences:
            sys.stdout.flush()  # the offences first, then the count, when both streams go to one log
            print(f"check-doc-references: {len(self.offences)} citation(s) of missing documentation", file=sys.stderr)
            return 1
        return 0


if __name__ == "__main__":
    sys.exit(Checker(pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).resolve().parent.parent)).run())

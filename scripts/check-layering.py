#!/usr/bin/env python3
"""Fails (exit 1, one line per offence) when an include goes up a layer.

Layers, lowest first; a file may include its own module and any module of a lower layer:
  common < math < qp < geometry < modes < domain < mechanics < checker < io < render   (cmgp::core)
  < spaces < planners                                                                   (cmgp::ompl)
  < cli                                                                                 (the tool)
The core includes no OMPL header. A file's module is its directory: include/cmgp/<module>/,
src/<module>/ (src/<module>/internal/ too), spaces/, planners/.

usage: scripts/check-layering.py [REPOSITORY]   (default: the repository this script is in)
"""
import pathlib
import re
import sys

LAYERS = ["common", "math", "qp", "geometry", "modes", "domain", "mechanics", "checker", "io", "render",
          "spaces", "planners", "cli"]
CORE = set(LAYERS[:LAYERS.index("render") + 1])
RANK = {module: rank for rank, module in enumerate(LAYERS)}
INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]([^">]+)[">]')


def module_of(path: pathlib.Path, root: pathlib.Path):
    parts = path.relative_to(root).parts
    if parts[:2] == ("include", "cmgp") and len(parts) > 3:
        return parts[2]
    if parts[0] == "src" and len(parts) > 2:
        return parts[1]
    if parts[0] in ("spaces", "planners") and len(parts) == 2:
        return parts[0]
    return None


def main() -> int:
    root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).resolve().parent.parent)
    offences = []
    files = [p for d in ("include", "src", "spaces", "planners") for p in (root / d).rglob("*")
             if p.suffix in (".h", ".cpp")]
    for path in sorted(files):
        module = module_of(path, root)
        if module is None:
            continue
        if module not in RANK:
            offences.append(f"{path.relative_to(root)}: module \"{module}\" is in no layer (scripts/check-layering.py)")
            continue
        for number, line in enumerate(path.read_text(encoding="utf-8").splitlines(), start=1):
            match = INCLUDE.match(line)
            if not match:
                continue
            header = match.group(1)
            where = f"{path.relative_to(root)}:{number}"
            if module in CORE and header.startswith("ompl/"):
                offences.append(f"{where}: the core ({module}) includes OMPL: {header}")
            if header.startswith("cmgp/"):
                target = header.split("/")[1]
                if target not in RANK:
                    offences.append(f"{where}: {header} is in no layer")
                elif RANK[target] > RANK[module]:
                    offences.append(f"{where}: {module} includes {header}, a higher layer ({target})")
    for offence in offences:
        print(offence)
    if offences:
        print(f"check-layering: {len(offences)} include(s) go up a layer", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())

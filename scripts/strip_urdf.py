"""Write a URDF with only what the loader reads: links with their inertials, and joints.

    python scripts/strip_urdf.py SRC DST --source "Gepetto/example-robot-data@<commit>:<path>" \
        --license BSD-3-Clause

Visuals, collisions, materials, transmissions and simulator tags are dropped (the loader
ignores them; docs/robots.md), so the shipped copies of public robots stay small. The source
and its licence go into a comment at the top.
"""

from __future__ import annotations

import argparse
import xml.etree.ElementTree as ET

KEEP = {"link": {"inertial"}, "joint": {"origin", "axis", "limit", "parent", "child", "mimic"}}


def strip(src: str, dst: str, source: str, license_: str) -> None:
    root = ET.parse(src).getroot()
    out = ET.Element("robot", {"name": root.get("name", "robot")})
    for el in root:
        if el.tag not in KEEP:
            continue
        keep = ET.SubElement(out, el.tag, el.attrib)
        for child in el:
            if child.tag in KEEP[el.tag]:
                keep.append(child)
    ET.indent(out, space="  ")
    body = ET.tostring(out, encoding="unicode")
    header = (
        '<?xml version="1.0"?>\n'
        f"<!-- Kinematic and inertial elements of {source} ({license_}); visuals, collisions "
        "and simulator tags removed by scripts/strip_urdf.py. -->\n"
    )
    with open(dst, "w", encoding="utf-8") as f:
        f.write(header + body + "\n")


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("src")
    p.add_argument("dst")
    p.add_argument("--source", required=True)
    p.add_argument("--license", required=True)
    a = p.parse_args()
    strip(a.src, a.dst, a.source, a.license)


if __name__ == "__main__":
    main()

#!/usr/bin/python3
# SPDX-License-Identifier: GPL-3.0-or-later
# Fills rehab_pt_BR.ts from pt_BR_glossary.txt ("English|||Português" per line); lists what has no entry.
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

here = Path(__file__).resolve().parent
glossary = {}
for line in (here / "pt_BR_glossary.txt").read_text(encoding="utf-8").splitlines():
    if "|||" in line:
        en, pt = line.split("|||", 1)
        glossary[en] = pt
ts_path = here / "rehab_pt_BR.ts"
tree = ET.parse(ts_path)
missing = []
for message in tree.iter("message"):
    source = message.find("source").text or ""
    translation = message.find("translation")
    if source in glossary:
        translation.text = glossary[source]
        translation.attrib.pop("type", None)
    elif translation.get("type") == "unfinished" or not (translation.text or "").strip():
        missing.append(source)
tree.write(ts_path, encoding="utf-8", xml_declaration=True)
text = ts_path.read_text(encoding="utf-8").replace("<?xml version='1.0' encoding='utf-8'?>",
                                                   '<?xml version="1.0" encoding="utf-8"?>\n<!DOCTYPE TS>')
ts_path.write_text(text + ("" if text.endswith("\n") else "\n"), encoding="utf-8")
for m in missing:
    print("missing:", m)
sys.exit(1 if missing else 0)

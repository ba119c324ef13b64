#!/usr/bin/python3
"""Every value of config/devices/lauv.yaml has its row in docs/drivers.md's
table "Where each number comes from": device, key, the file's value, and a
source (or "assumed: why"). A key added to the file without its source, a
value changed without its row, or a row left for a key that is gone fails.

The file's leaves are read with PyYAML (a reader that is not ours); list
items are named as the table names them (beacons[0].id)."""
import re
import sys
import unittest
from pathlib import Path

import yaml

SOURCE = Path(__file__).resolve().parents[2]
DEVICE_FILE = SOURCE / "config/devices/lauv.yaml"
DRIVERS_MD = SOURCE / "docs/drivers.md"


def leaves(prefix, value):
    if isinstance(value, dict):
        for key, item in value.items():
            yield from leaves(f"{prefix}.{key}" if prefix else key, item)
    elif isinstance(value, list) and value and isinstance(value[0], dict):
        for i, item in enumerate(value):
            yield from leaves(f"{prefix}[{i}]", item)
    else:
        yield prefix, value


def as_number_or_text(text):
    text = text.strip()
    if text.startswith("[") and text.endswith("]"):
        return [as_number_or_text(x) for x in text[1:-1].split(",")]
    try:
        return float(text)
    except ValueError:
        return text


def same(file_value, table_value):
    if isinstance(file_value, list):
        return isinstance(table_value, list) and len(file_value) == len(table_value) and all(
            same(a, b) for a, b in zip(file_value, table_value))
    if isinstance(file_value, bool) or isinstance(file_value, str):
        return str(file_value) == str(table_value)
    return isinstance(table_value, float) and float(file_value) == table_value


def table_rows():
    text = DRIVERS_MD.read_text(encoding="utf-8")
    start = text.index("## Where each number comes from")
    header = text.index("| device | key | value | source |", start)
    rows = {}
    for line in text[header:].splitlines()[2:]:
        if not line.startswith("|"):
            break
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        device = re.sub(r" \(.*\)$", "", cells[0])
        key = cells[1].strip("`")
        rows[(device, key)] = (cells[2], cells[3])
    return rows


class DeviceSources(unittest.TestCase):
    def test_every_value_has_its_row_with_its_value_and_a_source(self):
        rows = table_rows()
        data = yaml.safe_load(DEVICE_FILE.read_text(encoding="utf-8"))
        keys = set()
        for full, value in leaves("", data):
            device, key = full.split(".", 1)
            keys.add((device, key))
            with self.subTest(key=full):
                self.assertIn((device, key), rows, f"docs/drivers.md has no row for {full}")
                shown, source = rows[(device, key)]
                self.assertTrue(same(value, as_number_or_text(shown)),
                                f"{full}: the file has {value!r}, the table {shown!r}")
                self.assertTrue(source and source != "?", f"{full}: no source")
        for extra in sorted(set(rows) - keys):
            with self.subTest(row=extra):
                self.fail(f"docs/drivers.md has a row for {extra}, which the file does not have")


if __name__ == "__main__":
    sys.exit(unittest.main())

#!/usr/bin/python3
"""Every program against docs/cli.md, the one page of their command lines.

- The table "What a bad start gives": each program, started with an unknown
  option, with no arguments, with domain id 233 and with a missing file, exits
  with the code the table gives and a message that names the problem (the
  option, the id, the file, or the text in backquotes in the cell).
- The exit-code table holds every code a cell gives.
- Each program's --help, shown on the page, is what the program prints.

Usage: cli_conventions_test.py DOCS_CLI_MD SOURCE_DIR NAME=PATH...
"""
import os
import re
import subprocess
import sys
import tempfile
import unittest

DOC = sys.argv[1] if len(sys.argv) > 1 else ""
SOURCE = sys.argv[2] if len(sys.argv) > 2 else ""
BINARIES = dict(a.split("=", 1) for a in sys.argv[3:])
MISSING = "/nonexistent/lauvsim-cli-test/missing-file"

# The columns of the table and, per program, the command line of each case
# (after the program). A program without the case has "—" in its cell.
UNKNOWN, NO_ARGS, DOMAIN, MISSING_FILE = (
    "unknown option", "no arguments", "domain id 233", "missing file")


def cases(source):
    config = os.path.join(source, "config")
    return {
        "lauvsimd": {
            UNKNOWN: ["--no-such-option"],
            NO_ARGS: [],
            DOMAIN: ["--config", f"{config}/lauvsimd.yaml", "--domain", "233", "--check-config"],
            MISSING_FILE: ["--config", MISSING],
        },
        "lauvsim": {
            UNKNOWN: ["--no-such-option"],
            NO_ARGS: [],
            DOMAIN: ["fault", "lauv_1", "stuck", "--device", "depth", "--domain", "233"],
            MISSING_FILE: ["trim", "--vehicle", MISSING, "--thrust", "8.5", "--ds", "0"],
        },
        "lauvsim-autopilot": {
            UNKNOWN: ["--no-such-option"],
            NO_ARGS: [],
            DOMAIN: ["--mission", f"{config}/missions/dive-turn-surface.yaml", "--domain", "233"],
            MISSING_FILE: ["--mission", MISSING],
        },
        "lauvsim-bridge": {
            UNKNOWN: ["--no-such-option"],
            NO_ARGS: [],
            DOMAIN: ["--config", f"{config}/bridge/shore-link.yaml", "--shore-domain", "233"],
            MISSING_FILE: ["--config", MISSING],
        },
        "lauvsim-console": {
            UNKNOWN: ["--no-such-option"],
            NO_ARGS: [],  # stdin and stdout are not a terminal here
            DOMAIN: ["--lines", "--duration", "1", "--domain", "233"],
            MISSING_FILE: ["--lines", "--duration", "1", "--profile", MISSING],
        },
        "lauvsim-foxglove": {
            UNKNOWN: ["--no-such-option"],
            DOMAIN: ["--domain", "233"],
            MISSING_FILE: ["--vehicle-file", MISSING],
        },
        "lauvsim-rt-timer": {UNKNOWN: ["--no-such-option"]},
        "lauvsim-rt-loop": {UNKNOWN: ["--no-such-option"], DOMAIN: ["--domain", "233"]},
        "lauvsim-rt-dds": {
            UNKNOWN: ["--no-such-option"],
            DOMAIN: ["--domain", "233"],
            MISSING_FILE: ["--lauvsimd", MISSING],
        },
    }


def markdown_table(text, first_header):
    """The rows (lists of cells) of the table whose first header cell is `first_header`."""
    lines = text.splitlines()
    for i, line in enumerate(lines):
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if line.lstrip().startswith("|") and cells[0].lower() == first_header:
            rows = [cells]
            for row in lines[i + 2:]:
                if not row.lstrip().startswith("|"):
                    break
                rows.append([c.strip() for c in row.strip().strip("|").split("|")])
            return rows
    raise AssertionError(f"docs/cli.md has no table headed '{first_header}'")


def help_blocks(text):
    """{(program, subcommand or None): what its `$ program [subcommand] --help` block shows}."""
    blocks = {}
    for m in re.finditer(r"```console\n\$ (\S+)(?: (\w[\w-]*))? --help\n(.*?)```", text, re.S):
        blocks[(m.group(1), m.group(2))] = m.group(3)
    return blocks


def run(path, args):
    env = dict(os.environ, TERM="dumb")
    return subprocess.run([path] + args, stdin=subprocess.DEVNULL, capture_output=True,
                          text=True, timeout=60, env=env)


class CliConventions(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        with open(DOC, encoding="utf-8") as f:
            cls.text = f.read()
        cls.cases = cases(SOURCE)

    def test_every_program_is_on_the_page(self):
        rows = markdown_table(self.text, "program")
        self.assertEqual(sorted(r[0].strip("`") for r in rows[1:]), sorted(self.cases))
        self.assertEqual(sorted({p for p, _ in help_blocks(self.text)}), sorted(self.cases))
        self.assertEqual(sorted(BINARIES), sorted(self.cases))

    def test_each_code_a_cell_gives_is_in_the_exit_code_table(self):
        codes = {r[0] for r in markdown_table(self.text, "code")[1:]}
        for row in markdown_table(self.text, "program")[1:]:
            for cell in row[1:]:
                m = re.match(r"(\d+)", cell)
                if m:
                    self.assertIn(m.group(1), codes, f"{row[0]}: {cell}")

    def test_a_bad_start_exits_with_the_code_of_the_table(self):
        rows = markdown_table(self.text, "program")
        header = [h.lower() for h in rows[0]]
        self.assertEqual(header[1:], [UNKNOWN, NO_ARGS, DOMAIN, MISSING_FILE])
        with tempfile.TemporaryDirectory() as tmp:
            os.chdir(tmp)  # nothing a program might write lands in the tree
            for row in rows[1:]:
                program = row[0].strip("`")
                for column, cell in zip(header[1:], row[1:]):
                    args = self.cases[program].get(column)
                    m = re.match(r"(\d+)", cell)
                    with self.subTest(program=program, case=column):
                        if args is None:
                            self.assertIsNone(m, f"the test has no '{column}' case for {program}")
                            continue
                        self.assertIsNotNone(m, f"'{cell}': no exit code for a case that exists")
                        r = run(BINARIES[program], args)
                        said = r.stderr + r.stdout
                        self.assertEqual(r.returncode, int(m.group(1)), said)
                        self.assertNotIn("Run with --help for more information", said)
                        named = {UNKNOWN: "--no-such-option", DOMAIN: "233",
                                 MISSING_FILE: MISSING}.get(column)
                        if named:
                            self.assertIn(named, said)
                        for quoted in re.findall(r"`([^`]+)`", cell):
                            self.assertIn(quoted, said)

    def test_the_help_shown_is_what_each_program_prints(self):
        # LAUV_UPDATE_DOCS=1 writes each program's --help into its block (then read the diff).
        update = os.environ.get("LAUV_UPDATE_DOCS") == "1"
        text = self.text
        for (program, sub), shown in help_blocks(self.text).items():
            with self.subTest(program=program, subcommand=sub):
                r = run(BINARIES[program], ([sub] if sub else []) + ["--help"])
                self.assertEqual(r.returncode, 0, r.stderr)
                command = f"$ {program} {sub} --help" if sub else f"$ {program} --help"
                if update:
                    text = text.replace(f"{command}\n{shown}", f"{command}\n{r.stdout}")
                else:
                    self.assertEqual(r.stdout.rstrip("\n"), shown.rstrip("\n"))
        if update and text != self.text:
            with open(DOC, "w", encoding="utf-8") as f:
                f.write(text)


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1])

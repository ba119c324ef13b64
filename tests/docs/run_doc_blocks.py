#!/usr/bin/python3
"""Runs the command blocks of README.md and docs/*.md and compares their output
with what the page shows (the convention: tests/docs/README.md).

    run_doc_blocks.py --source SRC --build BUILD --domain N [--work DIR] [PAGE...]

Without PAGE: README.md and every docs/*.md, found anew on each run. Exit 0
when every block ran as the page shows, 1 otherwise (each failure named by
file:line, with the command, the expected and the actual output).
"""
import argparse
import fnmatch
import glob
import os
import re
import shlex
import shutil
import signal
import subprocess
import sys
import tempfile

RUN_LANGUAGES = {"console", "sh"}
# Blocks in these languages are not commands: shown, never run.
TEXT_LANGUAGES = {"text", "yaml", "cpp", "xml", "ini", "json", "csv", "systemd"}
SKIP_RE = re.compile(r"^\s*<!--\s*docs-test:\s*skip\s*(?:\((?P<reason>.*)\))?\s*-->\s*$")
DIRECTIVE_RE = re.compile(r"<!--\s*docs-test:")
FENCE_RE = re.compile(r"^(?P<indent> *)(?P<fence>```+|~~~+)\s*(?P<info>[^`\s]*)")
LIST_ITEM_RE = re.compile(r"^(?P<marker> *(?:[-*+]|\d+[.)]) +)")
EXIT_RE = re.compile(r"^\[exit (?P<code>\d+)\]$")
BLOCK_TIMEOUT_S = 120
# The programs that join a DDS domain: a command running one must name the
# page's domain (--domain 73) or read a configuration of the tree's config/
# (whose domains the test replaces), so that it never joins another's domain.
# lauvsim joins one in its record and fault commands only.
DDS_PROGRAM_RE = re.compile(r"\b(lauvsimd|lauvsim (?:record|fault)|lauvsim-autopilot|lauvsim-bridge|lauvsim-console|lauvsim-foxglove|"
                            r"lauvsim-rt-loop|lauvsim-rt-dds)(?=\s|$)")
OWN_DOMAIN_RE = re.compile(r"--(?:vehicle-)?domain[ =]|--config[ =]config/")


class Block:
    def __init__(self, page, line, language, lines, skip_reason):
        self.page, self.line, self.language = page, line, language
        self.lines, self.skip_reason = lines, skip_reason

    @property
    def where(self):
        return f"{self.page}:{self.line}"


def parse_page(path, name):
    """The fenced blocks of one page, and the problems of its marking (an
    indented code block or a fence without a language cannot be classified)."""
    text = open(path, encoding="utf-8").read().split("\n")
    blocks, problems = [], []
    i, list_indent, prev_blank, prev_text = 0, None, True, ""
    while i < len(text):
        line = text[i]
        m = FENCE_RE.match(line)
        if m:
            indent, fence, info = len(m.group("indent")), m.group("fence"), m.group("info")
            body, j = [], i + 1
            while j < len(text) and not text[j].lstrip().startswith(fence):
                body.append(text[j][indent:] if text[j][:indent].strip() == "" else text[j])
                j += 1
            if j < len(text) and text[j].strip().rstrip(fence[0]) != "":
                # "``` more text": CommonMark does not close the block there,
                # and the rest of the page would render as code.
                problems.append(f"{name}:{j + 1}: text after a closing fence: "
                                f"put the fence on a line of its own")
            skip = SKIP_RE.match(prev_text)
            if DIRECTIVE_RE.search(prev_text) and not skip:
                problems.append(f"{name}:{i + 1}: unreadable docs-test comment: {prev_text.strip()}")
            reason = (skip.group("reason") or "").strip() if skip else None
            if skip and not reason:
                problems.append(f"{name}:{i + 1}: docs-test: skip needs a reason in parentheses")
            if not info:
                problems.append(f"{name}:{i + 1}: fenced block without a language: "
                                f"```console or ```sh to run it, or one of {sorted(TEXT_LANGUAGES)}")
            elif info not in RUN_LANGUAGES | TEXT_LANGUAGES:
                problems.append(f"{name}:{i + 1}: unknown block language '{info}'")
            else:
                blocks.append(Block(name, i + 1, info, body, reason))
            i, prev_blank, prev_text = j + 1, False, ""
            continue
        stripped = line.strip()
        if stripped:
            item = LIST_ITEM_RE.match(line)
            indent = len(line) - len(line.lstrip(" "))
            if item:
                list_indent = len(item.group("marker"))
            elif list_indent is not None and prev_blank and indent < list_indent:
                list_indent = None
            base = list_indent if list_indent is not None else 0
            after_break = prev_blank or prev_text.lstrip().startswith("#")  # a heading ends a paragraph
            if after_break and not item and indent >= base + 4:
                problems.append(f"{name}:{i + 1}: indented code block: fence it as ```console "
                                f"or ```sh to run it, or with a language such as ```text")
                while i + 1 < len(text) and (not text[i + 1].strip() or
                                             text[i + 1].startswith(" " * (base + 4))):
                    i += 1
                prev_blank, prev_text = True, ""
                i += 1
                continue
            prev_text = line
        prev_blank = not stripped
        i += 1
    return blocks, problems


def parse_transcript(block):
    """A console block as [(command, expected lines)]: `$ ` starts a command
    (continued by lines after a trailing backslash), the lines up to the next
    `$ ` are its output."""
    steps, k = [], 0
    lines = block.lines
    while k < len(lines):
        if not lines[k].startswith("$ "):
            raise ValueError(f"{block.where}: output before the first '$ ' command: {lines[k]!r}")
        cmd = [lines[k][2:]]
        while cmd[-1].endswith("\\") and k + 1 < len(lines):
            k += 1
            cmd.append(lines[k])
        k += 1
        out = []
        while k < len(lines) and not lines[k].startswith("$ "):
            out.append(lines[k])
            k += 1
        while out and not out[-1].strip():
            out.pop()
        steps.append(("\n".join(cmd), out))
    return steps


def parse_script(block):
    """An sh block as [(command, None)]: one command per line (comments and
    blank lines dropped, backslash continuations joined); no output shown."""
    steps, cur = [], []
    for line in block.lines:
        if not cur and (not line.strip() or line.lstrip().startswith("#")):
            continue
        cur.append(line)
        if not line.endswith("\\"):
            steps.append(("\n".join(cur), None))
            cur = []
    if cur:
        steps.append(("\n".join(cur), None))
    return steps


class Domains:
    """The page's domains (73 the vehicle's, 74 the shore's) and the test's own."""

    def __init__(self, vehicle):
        self.map = {"73": str(vehicle), "74": str(vehicle + 1)}

    def substitute(self, text):
        def repl(m):
            return m.group(1) + self.map.get(m.group(2), m.group(2))
        # --domains FIRST-LAST (lauvsim campaign): both ends.
        text = re.sub(r"(--domains[ =])(\d+)-(\d+)\b",
                      lambda m: f"{m.group(1)}{self.map.get(m.group(2), m.group(2))}-"
                                f"{self.map.get(m.group(3), m.group(3))}", text)
        return re.sub(r"((?:--(?:vehicle-|shore-)?domain[ =]|DOMAIN=|domain:? ))(\d+)\b", repl, text)


def line_matches(expected, actual):
    if expected.endswith(" (re)"):
        return re.fullmatch(expected[:-5], actual) is not None
    if expected.endswith(" (glob)"):
        return fnmatch.fnmatchcase(actual, expected[:-7])
    if "..." in expected:
        parts = [re.escape(p) for p in expected.split("...")]
        return re.fullmatch(".*?".join(parts), actual) is not None
    return expected.rstrip() == actual.rstrip()


def output_matches(expected, actual):
    """expected lines against actual ones; a line `...` stands for any number
    of lines, `...` inside a line for any text, ` (re)`/` (glob)` at its end
    make it a pattern."""
    def match(e, a):
        if e == len(expected):
            return a == len(actual)
        if expected[e].strip() == "...":
            return any(match(e + 1, k) for k in range(a, len(actual) + 1))
        return a < len(actual) and line_matches(expected[e], actual[a]) and match(e + 1, a + 1)
    return match(0, 0)


def make_workdir(work, source, build, domains):
    """The folder a reader types the commands in: the tree's config/ (its
    domains the test's), scripts/ and build/release/, the binaries on PATH."""
    os.makedirs(os.path.join(work, "build"), exist_ok=True)
    shutil.copytree(os.path.join(source, "config"), os.path.join(work, "config"))
    for root, _, files in os.walk(os.path.join(work, "config")):
        for f in files:
            if f.endswith(".yaml"):
                p = os.path.join(root, f)
                text = open(p, encoding="utf-8").read()
                open(p, "w", encoding="utf-8").write(domains.substitute(text))
    for name in ("scripts", "systemd", "rt_tests"):
        os.symlink(os.path.join(source, name), os.path.join(work, name))
    os.symlink(build, os.path.join(work, "build", "release"))
    tools = [os.path.join(build, d) for d in
             ("daemon", "tools/lauvsim", "tools/lauvsim-autopilot", "tools/lauvsim-bridge",
              "tools/lauvsim-console", "tools/lauvsim-foxglove", "rt_tests")]
    env = dict(os.environ)
    env["PATH"] = os.pathsep.join(tools + [env.get("PATH", "/usr/bin:/bin")])
    env.pop("CYCLONEDDS_URI", None)  # the programs' built-in loopback profile, nothing else
    env["LC_ALL"] = "C.UTF-8"
    env["COLUMNS"] = "100"
    return env


def run_block(block, work, env, domains):
    """Runs a block's commands in one bash (so `&` and `cd` carry over),
    each one's output (stdout and stderr, as on a terminal) in a file of its
    own. Returns the failures."""
    try:
        steps = parse_transcript(block) if block.language == "console" else parse_script(block)
    except ValueError as e:
        return [str(e)]
    for cmd, _ in steps:
        if DDS_PROGRAM_RE.search(cmd) and not OWN_DOMAIN_RE.search(cmd) and "--help" not in cmd:
            return [f"{block.where}: `{cmd}` joins a DDS domain the test cannot replace: "
                    f"name it (--domain 73) or use a configuration from config/"]
    out_dir = tempfile.mkdtemp(prefix="block-", dir=work)
    script = ["cd " + shlex.quote(work)]
    for n, (cmd, _) in enumerate(steps):
        out = os.path.join(out_dir, f"{n}.out")
        script.append(f"{{\n{domains.substitute(cmd)}\n}} >{shlex.quote(out)} 2>&1 </dev/null")
        script.append(f"echo $? >{shlex.quote(out)}.rc")
    script.append("kill $(jobs -p) 2>/dev/null; wait")
    proc = subprocess.Popen(["/bin/bash", "-c", "\n".join(script)], env=env,
                            start_new_session=True)
    try:
        proc.wait(timeout=BLOCK_TIMEOUT_S)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait()
        return [f"{block.where}: did not finish within {BLOCK_TIMEOUT_S} s"]
    failures = []
    for n, (cmd, expected) in enumerate(steps):
        out = os.path.join(out_dir, f"{n}.out")
        try:
            code = int(open(out + ".rc").read())
            actual = open(out, encoding="utf-8", errors="replace").read().rstrip("\n")
        except (OSError, ValueError):
            failures.append(f"{block.where}: `{cmd}` did not run (an earlier command exited bash)")
            break
        actual_lines = actual.split("\n") if actual else []
        want_code = 0
        if expected and EXIT_RE.match(expected[-1].strip()):
            want_code = int(EXIT_RE.match(expected[-1].strip()).group("code"))
            expected = expected[:-1]
        problems = []
        if code != want_code:
            problems.append(f"exit code {code}, the page shows {want_code}")
        if expected is not None:
            shown = [domains.substitute(e) for e in expected]
            if not output_matches(shown, actual_lines):
                problems.append("output differs from the page")
        if problems:
            failures.append(f"{block.where}: $ {cmd}\n  " + "; ".join(problems) +
                            "\n  --- the page shows:\n" +
                            "".join(f"  | {e}\n" for e in (expected or [])) +
                            "  --- the program printed:\n" +
                            "".join(f"  | {a}\n" for a in actual_lines))
    return failures


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--source", required=True)
    ap.add_argument("--build", required=True, help="the release build folder")
    ap.add_argument("--domain", type=int, required=True,
                    help="the test's DDS domain for the pages' 73 (and +1 for their 74)")
    ap.add_argument("--work", help="the folder to run in (default: a new temporary one)")
    ap.add_argument("pages", nargs="*", help="pages relative to SOURCE (default: all)")
    args = ap.parse_args()
    source, build = os.path.abspath(args.source), os.path.abspath(args.build)
    pages = args.pages or ["README.md"] + sorted(
        os.path.relpath(p, source) for p in glob.glob(os.path.join(source, "docs", "*.md")))
    domains = Domains(args.domain)
    work = args.work or tempfile.mkdtemp(prefix="lauvsim-docs-")
    if os.path.exists(work) and os.listdir(work):
        shutil.rmtree(work)
    os.makedirs(work, exist_ok=True)

    failures, ran, skipped = [], 0, 0
    for page in pages:
        blocks, problems = parse_page(os.path.join(source, page), page)
        failures += problems
        for block in blocks:
            if block.language not in RUN_LANGUAGES:
                continue
            if block.skip_reason is not None:
                skipped += 1
                print(f"skip {block.where}: {block.skip_reason}")
                continue
            # Each block starts from a fresh copy: no block depends on another's files.
            block_work = os.path.join(work, f"{page.replace('/', '_')}-{block.line}")
            env = make_workdir(block_work, source, build, domains)
            block_failures = run_block(block, block_work, env, domains)
            ran += 1
            print(f"{'FAIL' if block_failures else 'ok  '} {block.where} ({block.language})")
            failures += block_failures
    print(f"{ran} block(s) run, {skipped} skipped (marked), {len(failures)} problem(s)")
    for f in failures:
        print("\n" + f)
    if not failures and not args.work:
        shutil.rmtree(work)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())

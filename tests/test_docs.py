"""The documentation runs: docstring examples, every Python block and command line of
README.md and docs/*.md, and the numbers the docs quote that the code can change.

Rules for a block in README.md or docs/*.md (tests/README.md says them too):

- every fenced ``python`` block runs, on its own, in a fresh namespace, with the
  repository as the working directory: it must define or import what it uses;
- a ``python`` block followed directly by a ``text`` block must print exactly that text;
  a block written as a session (``>>>`` prompts) runs as a doctest: every output shown
  must be the output;
- ``mylib`` (the reader's own code in the conformance examples) is provided: its
  ``my_line`` is ``voxline.spec.line``; the test functions such a block defines are
  not called here (tests/test_testing.py runs the documented pytest example);
- a block that cannot run here says why on the line above it:
  ``<!-- docs-test: skip REASON -->`` (the reason is required and listed by the test);
- every command line (in ``sh``, ``console``, ``bash`` and unlabelled fenced blocks and
  in indented blocks: ``voxline ...``, ``$ voxline ...``, ``python -m voxline ...``; in a
  block with ``$`` prompts only the prompted lines) is parsed by voxline's own argument
  parser; the quick ones (``line``, ``trace``, ``--help``) are run by ``make test``, every
  one by ``make test-docs-cli`` (``VOXLINE_DOCS_CLI=all``: full proofs, benchmarks and
  checker runs, most of an hour), with output paths sent to a temporary folder; each
  must exit 0 (1 when the output shown says DOES NOT CONFORM), and a ``$`` line's shown
  output must be what it prints (``...`` standing for any text).
"""

from __future__ import annotations

import contextlib
import doctest
import importlib
import io
import itertools
import json
import os
import re
import shlex
import subprocess
import sys
import types
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
MODULES = ["voxline.spec.line", "voxline.reference.kaufman"]
DOCS = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]
FENCE = re.compile(r"^```(\w*)\s*$")
SKIP = re.compile(r"<!--\s*docs-test:\s*skip\s*(.*?)\s*-->")
#: Subcommands quick enough to run from the docs (the rest are only parsed).
RUN = {"line", "trace"}


def _blocks(path: Path) -> list[dict]:
    """Every fenced block of a Markdown file: language, text, first line, skip reason."""
    lines, blocks, i = path.read_text().splitlines(), [], 0
    while i < len(lines):
        opened = FENCE.match(lines[i])
        if not opened:
            i += 1
            continue
        start, body = i, []
        i += 1
        while i < len(lines) and not lines[i].startswith("```"):
            body.append(lines[i])
            i += 1
        above = next((x for x in reversed(lines[:start]) if x.strip()), "")
        skip = SKIP.search(above)
        blocks.append({"lang": opened.group(1), "text": "\n".join(body) + "\n",
                       "line": start + 1, "skip": skip.group(1) if skip else None})
        i += 1
    return blocks


def _python_blocks() -> list[tuple[str, dict, str | None]]:
    """``(id, block, expected output)`` for every python block of the docs."""
    cases = []
    for path in DOCS:
        blocks = _blocks(path)
        for k, block in enumerate(blocks):
            if block["lang"] != "python":
                continue
            after = blocks[k + 1] if k + 1 < len(blocks) else None
            expected = None
            if after is not None and after["lang"] == "text":
                between = path.read_text().splitlines()[block["line"]:after["line"] - 1]
                if sum(1 for x in between if x.startswith("```")) == 1 and all(
                        not x.strip() for x in between[between.index("```") + 1:]
                        if "```" in between):
                    expected = after["text"]
            cases.append((f"{path.relative_to(ROOT)}:{block['line']}", block, expected))
    return cases


PYTHON_BLOCKS = _python_blocks()


@pytest.fixture
def mylib(monkeypatch):
    from voxline import spec

    module = types.ModuleType("mylib")
    module.my_line = spec.line  # type: ignore[attr-defined]
    monkeypatch.setitem(sys.modules, "mylib", module)


@pytest.mark.parametrize(("where", "block", "expected"), PYTHON_BLOCKS,
                         ids=[c[0] for c in PYTHON_BLOCKS])
def test_every_python_block_of_the_docs_runs(where, block, expected, mylib, monkeypatch):
    if block["skip"] is not None:
        assert block["skip"], f"{where}: a docs-test skip must say why"
        pytest.skip(f"{where}: {block['skip']}")
    monkeypatch.chdir(ROOT)
    if block["text"].lstrip().startswith(">>>"):  # a session: every output is checked
        test = doctest.DocTestParser().get_doctest(block["text"], {}, where, where, 0)
        runner = doctest.DocTestRunner(optionflags=doctest.NORMALIZE_WHITESPACE)
        runner.run(test, out=lambda text: None)
        assert runner.summarize(verbose=False).failed == 0, f"{where}: an output differs"
        return
    namespace: dict = {"__name__": "__docs__"}
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        exec(compile(block["text"], where, "exec"), namespace)  # noqa: S102
    if expected is not None:
        assert out.getvalue() == expected, f"{where} prints something else"


def _command_lines() -> list[tuple[str, str, str | None]]:
    """``(where, command, shown output)`` for every voxline command line in ``sh``,
    ``console``, ``bash`` and unlabelled fenced blocks and in indented blocks. The shown
    output is what a ``$ voxline ...`` line of a fenced block is followed by, up to the
    next ``$`` line or the fence (None when nothing follows)."""
    found = []
    for path in DOCS:
        lines = path.read_text().splitlines()
        fence: str | None = None  # the open fence's language, None outside a fence
        prompted = False  # the open fence has "$ " lines: only those are commands
        for n, line in enumerate(lines, 1):
            if line.startswith("```"):
                fence = line[3:].strip() if fence is None else None
                body = itertools.takewhile(lambda x: not x.startswith("```"), lines[n:])
                prompted = fence is not None and any(x.startswith("$ ") for x in body)
                continue
            shell = fence in ("sh", "console", "bash", "")
            text = line.strip() if shell or (fence is None and line.startswith("    ")) else ""
            session = text.startswith("$ ")
            if prompted and not session:
                continue
            text = text[2:] if session else text
            following = n  # a line ending in a backslash goes on on the next one
            while text.endswith("\\") and following < len(lines):
                text, following = text[:-1] + " " + lines[following].strip(), following + 1
            if not text.startswith(("voxline ", "python -m voxline")):
                continue
            shown = None
            if session and fence is not None:
                after = list(itertools.takewhile(
                    lambda x: not x.startswith(("```", "$ ")), lines[following:]))
                shown = "\n".join(after) + "\n" if after else None
            found.append((f"{path.relative_to(ROOT)}:{n}", re.split(r"\s#\s", text)[0],
                          shown))
    return found


COMMANDS = _command_lines()
#: ``VOXLINE_DOCS_CLI=all`` runs every command line, the long ones too (``make test-docs-cli``)
ALL = os.environ.get("VOXLINE_DOCS_CLI", "") == "all"
#: options whose value is a file or folder a command writes: sent to a temporary folder
OUTPUTS = {"--json", "--plot", "--out", "--transcript", "--junit"}


def _synopsis(words: list[str]) -> bool:
    """A usage line with placeholders (``TARGET``, ``[--x 100 500]``), not a command."""
    return any(w.startswith("[") or w.endswith("]") or w == "..." or
               (w.isupper() and len(w) > 1) for w in words)


def _outputs_elsewhere(args: list[str], folder: Path) -> list[str]:
    """``args`` with every output path moved into ``folder`` (the docs' own records, such
    as docs/bench.json, are never overwritten by a test)."""
    moved = list(args)
    for k, word in enumerate(moved[:-1]):
        if word in OUTPUTS:
            moved[k + 1] = str(folder / Path(moved[k + 1]).name)
    return moved


def _matches(shown: str, printed: str) -> bool:
    """Whether ``printed`` is ``shown``, where ``...`` stands for any text (a line of its
    own: any lines; inside a line: any characters) and runs of spaces for any spaces."""
    parts = []
    for line in shown.strip("\n").splitlines():
        if line.strip() == "...":
            parts.append(r"(?:.*\n)*?")
            continue
        pieces = [r"\s+".join(map(re.escape, chunk.split())) for chunk in line.split("...")]
        parts.append(r"\s*" + ".*?".join(pieces) + r"\s*\n")
    return re.fullmatch("".join(parts), printed.rstrip("\n") + "\n") is not None


def _parses(where: str, command: str, args: list[str]) -> str | None:
    """Parse ``args`` with voxline's own parser; the subcommand (None for ``--help``)."""
    from voxline.cli import build_parser

    parser = build_parser()
    subcommands = next(a for a in parser._actions  # noqa: SLF001
                       if isinstance(a, importlib.import_module("argparse")._SubParsersAction))
    if not args or args[0] in ("--help", "-h"):
        return None
    if _synopsis(args):
        assert args[0] in subcommands.choices, f"{where}: no command {args[0]!r}"
        return ""
    try:
        parser.parse_args(args)
    except SystemExit as exc:
        raise AssertionError(f"{where}: {command!r} does not parse") from exc
    return args[0]


@pytest.mark.parametrize(("where", "command", "shown"), COMMANDS, ids=[c[0] for c in COMMANDS])
def test_every_command_line_of_the_docs_parses_and_runs(where, command, shown, tmp_path):
    """Every command line parses; the quick ones (``line``, ``trace``, ``--help``) run in
    ``make test`` and every other one under ``VOXLINE_DOCS_CLI=all``; each exits 0 (1 for a
    ``check`` whose shown verdict is DOES NOT CONFORM) and prints the output shown."""
    words = shlex.split(command)
    args = words[1:] if words[0] == "voxline" else words[3:]
    name = _parses(where, command, args)
    if name == "":
        return  # a synopsis
    if name is not None and name not in RUN and not ALL:
        pytest.skip(f"{where}: a long command, run by make test-docs-cli")
    done = subprocess.run([sys.executable, "-m", "voxline", *_outputs_elsewhere(args, tmp_path)],
                          capture_output=True, text=True, cwd=ROOT, timeout=3600, check=False)
    wanted = 1 if shown is not None and "DOES NOT CONFORM" in shown else 0
    assert done.returncode == wanted, (f"{where}: {command!r} exited {done.returncode}: "
                                       f"{done.stderr[-2000:]}")
    assert done.stdout
    if shown is not None:
        assert _matches(shown, done.stdout), (
            f"{where}: {command!r} prints\n{done.stdout[:3000]}\nnot what the docs show:\n{shown}")


def test_the_output_match_is_strict_where_no_ellipsis_is_shown():
    assert _matches("a 1\nb  2\n", "a 1\nb 2\n")
    assert _matches("a ...\n...\nz\n", "a anything\nmore\nlines\nz\n")
    assert not _matches("a 1\nb 2\n", "a 1\nb 3\n")
    assert not _matches("verdict CONFORMS\n", "verdict DOES NOT CONFORM\n")
    assert not _matches("a 1\n", "a 1\nmore\n") and _matches("a 1\n...\n", "a 1\nmore\n")


def test_the_docs_have_blocks_and_commands_to_check():
    assert len(PYTHON_BLOCKS) >= 10 and len(COMMANDS) >= 30
    assert sum(c[2] is not None for c in COMMANDS) >= 5  # shown outputs, checked
    assert sum(c[1]["skip"] is None for c in PYTHON_BLOCKS) >= 10


# --- numbers quoted in the docs, against the code that makes them ---------------------


def _vector_groups(name: str) -> set[int]:
    data = json.loads((ROOT / "spec" / "vectors" / name).read_text())
    return {len(g["tests"]) for g in data["testGroups"]}


def test_vector_counts_quoted_in_the_docs_are_the_files():
    (three,), (two,) = _vector_groups("line_3d_test.json"), _vector_groups("line_2d_test.json")
    text = (ROOT / "docs" / "conformance.md").read_text()
    quoted = re.search(r"\((\d+) and (\d+) segments per group\)", text)
    assert quoted, "docs/conformance.md no longer quotes the vector counts"
    assert (int(quoted[1]), int(quoted[2])) == (three, two)


def test_tie_search_sizes_quoted_in_the_docs_are_the_generator():
    from voxline.conformance import ties

    text = (ROOT / "docs" / "conformance.md").read_text().replace("\u202f", " ")
    quoted = re.search(r"\(([\d ]+) requests in 2D, ([\d ]+) in 3D\)", text)
    assert quoted, "docs/conformance.md no longer quotes the tie-search sizes"
    count = [sum(1 for _ in ties.requests(d)) for d in (2, 3)]
    assert [int(quoted[1].replace(" ", "")), int(quoted[2].replace(" ", ""))] == count
    for whole in re.findall(r"whole tie search \(([\d ]+) requests in 3D\)", text):
        assert int(whole.replace(" ", "")) == count[1]


def _records() -> list[dict]:
    return [json.loads(p.read_text()) for p in sorted((ROOT / "proofs" / "artifacts")
                                                       .glob("*.json"))]


def test_lemma_counts_quoted_in_the_readme_are_the_records():
    records = _records()
    z3 = [r["verdict"] for r in records]
    cvc5 = [r["cvc5"]["verdict"] for r in records]
    agree = sum(c == v for c, v in zip(cvc5, z3, strict=True))
    text = (ROOT / "README.md").read_text()
    quoted = re.search(r"(\d+) lemmas in `proofs/artifacts/`", text)
    assert quoted and int(quoted[1]) == len(records)
    quoted = re.search(r"\((\d+) `unsat`, (\d+) `sat`", text)
    assert quoted and (int(quoted[1]), int(quoted[2])) == (z3.count("unsat"), z3.count("sat"))
    quoted = re.search(r"agrees (?:with z3 )?on (\d+) of them", text)
    assert quoted and int(quoted[1]) == agree
    quoted = re.search(r"`unknown` on the other (\d+)", text)
    assert quoted and int(quoted[1]) == cvc5.count("unknown") == len(records) - agree


def test_the_quick_start_wrap_warning_is_what_numpy_does():
    import numpy as np

    import voxline

    volume = np.zeros((8, 8, 8), dtype=np.uint8)
    x = voxline.indices((-4, 1, 2), (7, 6, 5))[0]
    volume[voxline.indices((-4, 1, 2), (7, 6, 5))] = 1  # what the README warns about
    assert int((x < 0).sum()) == 4 and int(volume.sum()) == len(x)  # 4 wrapped, none raised
    text = (ROOT / "README.md").read_text()
    assert "silently sets 4 voxels on the far" in text


# --- docstrings ----------------------------------------------------------------------


@pytest.mark.parametrize("name", MODULES)
def test_docstring_examples_hold(name):
    module = importlib.import_module(name)
    result = doctest.testmod(module, optionflags=doctest.NORMALIZE_WHITESPACE)
    assert result.attempted > 0, f"{name} has no docstring examples"
    assert result.failed == 0


def test_spec_and_reference_import_nothing_outside_the_standard_library():
    code = (
        "import sys, voxline.spec, voxline.reference;"
        "bad = sorted(m for m in ('numpy', 'z3', 'hypothesis') if m in sys.modules);"
        "print(','.join(bad))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == ""

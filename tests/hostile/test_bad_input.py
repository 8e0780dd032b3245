"""The sweep: bad input to every command is one line on stderr, exit 2, no traceback.

Bad numbers, huge numbers (5000 digits: the value is never echoed whole),
negative counts, NaN and infinity where numbers are parsed, missing files and
directories given as files. The quick cases run in-process (``voxline.cli.main``);
the cases whose fix belongs to another part of the project (see each reason)
run in a subprocess with a time limit, under ``make test-hostile``.
"""

from __future__ import annotations

import pytest

from voxline.cli import main

from .run import assert_one_line_error, voxline

BIG = "9" * 5000

#: (arguments, a fragment of the one line on stderr)
BAD = [
    (["line", "0", "0", "0", "nan", "1", "1"], "coordinate 4 must be an integer, got 'nan'"),
    (["line", "0", "0", "0", "inf", "1", "1"], "coordinate 4 must be an integer, got 'inf'"),
    (["line", "0", "0", "0", "-inf", "1", "1"], "unrecognized arguments: -inf"),
    (["line", "0", "0", "0", "1e3", "1", "1"], "coordinate 4 must be an integer, got '1e3'"),
    (["line", "0", "0", "0", "0x10", "1", "1"], "must be an integer, got '0x10'"),
    (["line", "0", "\uff10"], "coordinate 2 must be an integer"),  # a full-width digit
    (["line", "0", BIG], "coordinate 2 has 5000 digits, more than the limit of"),
    (["line", "0", "0", "0", "1", "1"], "expected an even number of integers"),
    (["line", "0", "0", "0", "1", "1", "1", "--ties", ""], "ties must be one of"),
    (["line", "0", "0", "0", "1", "1", "1", "--impl", ""], "--impl must be one of"),
    (["line", "0", "0", "0", "1", "1", "1", "--impl", "paper", "--ties", "bogus"],
     "--ties does not apply to --impl paper"),
    (["line", "0", "0", "0", "10000000000000000000000", "0", "0", "--impl", "fast"],
     "is outside the int64 range"),
    (["line", "0", "0", "1", "1", "--shape", "5", "--impl", "fast"], "shape must have 2 integers"),
    (["line", "0", "0", "1", "1", "--shape", "5", "-1"], "shape[1] must be >= 0"),
    (["line", "0", "0", "1", "1", "--shape", "5", "5", "--impl", "reference"],
     "--shape and --no-endpoint need --impl"),
    (["line", "0", "0", "0", BIG[:4000], "0", "0", "--impl", "fast"],
     f"q[0] = {BIG[:37]}... is outside the int64 range"),
    (["trace", "0", "0", "0", "1", "1"], "expected six integers"),
    (["trace", "0", "0", "0", "1", "1", "1", "--limit", "nan"], "invalid int value: 'nan'"),
    (["trace", "0", "0", "0", "1", "1", "1", "--limit", "-1"], "--limit must be an integer in"),
    (["trace", "0", "0", "0", "1", "1", "1", "--limit", BIG], "invalid int value"),
    (["trace", "0", "0", "0", "1", "1", BIG], "coordinate 6 has 5000 digits"),
    (["trace", "0", "0", "0", "1", "1", BIG[:4000], "--limit", "5"],
     f"the line has {BIG[:37]}... moves, more than --limit 5"),
    (["trace", "0", "0", "0", "1", "1", "1", "--paper", "--ties", "floor"],
     "--ties does not apply to --paper"),
    (["trace", "0", "0", "0", "1099511627776", "1", "1", "--paper", "--limit", "2199023255552"],
     "--limit must be an integer in 0..1000000"),
    (["demo", "--lines", "nan"], "invalid int value: 'nan'"),
    (["demo", "--lines", "-5"], "--lines must be an integer in 1..10000"),
    (["demo", "--lines", "10000000000000000000000"], "--lines must be an integer in 1..10000"),
    (["demo", "--seed", BIG], "invalid int value"),
    (["check"], "give exactly one of TARGET or --own"),
    (["check", "spec", "--dim", "4"], "--dim must be 2 or 3"),
    (["check", "spec", "--examples", "nan"], "--examples must be an integer"),
    (["check", "spec", "--examples", "-1"], "--examples must be an integer"),
    (["check", "spec", "--max-coord", "inf"], "--max-coord must be an integer"),
    (["check", "spec", "--timeout", "inf"], "--timeout must be a number of seconds"),
    (["check", "spec", "--timeout", "nan"], "--timeout must be a number of seconds"),
    (["check", "lib:/nonexistent.so:f"], "no such file"),
    (["prove", "--timeout", "-1"], "--timeout must be a positive"),
    (["prove", "--bound", BIG], "invalid int value"),
    (["prove", "nosuch"], "unknown lemma 'nosuch'"),
    (["bench", "--x", "nan"], "invalid int value: 'nan'"),
    (["bench", "--x", "-5"], "--x values must be integers in"),
    (["bench", "--min-time", "nan"], "--min-time must be in"),
    (["bench", "--min-time", "inf"], "--min-time must be in"),
    (["bench", "--repeat", "0"], "--repeat must be an integer in 1..1000"),
    (["bench", "--repeat", "100000000"], "--repeat must be an integer in 1..1000"),
    (["bench", "--lines", "-1"], "--lines must be an integer in 1..10000000"),
    (["bench", "--lines", "1000000000"], "--lines must be an integer in 1..10000000"),
    (["bench", "--len", "1000000000"], "--len must be an integer in 1..100000"),
    (["bench", "--seed", "-5"], "--seed must be an integer in 0.."),
    (["bench", "--sample", "100000000"], "--sample must be an integer in 1..100000"),
    (["bench", "--json", "/proc/x.json"], "--json: directory /proc is not writable"),
    (["bench", "--plot", "nodir/x.png"], "--plot: directory nodir does not exist"),
    (["nosuchcommand"], "invalid choice"),
]


@pytest.mark.parametrize(("args", "fragment"), BAD, ids=lambda v: " ".join(v)[:60]
                         if isinstance(v, list) else None)
def test_bad_input_is_one_line_and_exit_2(args, fragment, capsys):
    try:
        status = main(args)
    except SystemExit as exc:  # argparse's own errors
        status = exc.code
    out, err = capsys.readouterr()
    lines = err.strip().splitlines()
    assert status == 2, err
    assert len(lines) == 1, err
    assert fragment in lines[0]
    assert len(lines[0]) < 300, lines[0]


#: Bad input whose fix belonged to another engineer's part (issue 10, items 4, 5, 12),
#: run in a subprocess with a time limit (some would once run long before failing).
OWNED_ELSEWHERE = [
    ["check", "spec", "--cube", "2**4096"],
    ["check", "spec", "--json", "/proc/x.json"],
    ["check", "spec", "--json", "nodir/x.json"],
    ["vectors", "--out", "{file}"],
    ["vectors", "--out", "{file}/sub"],
    ["vectors", "--out", "/proc/x"],
    ["prove", "--out", "{file}"],
    ["prove", "--timeout", "inf"],
    ["prove", "--timeout", "nan"],
]


@pytest.mark.slow
@pytest.mark.parametrize("args", OWNED_ELSEWHERE, ids=lambda a: " ".join(a)[:60])
def test_bad_input_owned_elsewhere_is_one_line_and_exit_2(args, tmp_path):
    afile = tmp_path / "afile"
    afile.write_text("")
    result = voxline(*[a.format(file=afile) for a in args], timeout=60, cwd=tmp_path)
    assert_one_line_error(result)

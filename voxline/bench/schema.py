"""The JSON Schema of ``voxline bench --json`` records (format ``voxline-bench/2``: the
paper's timing, verification rounds apart, instruction sets, the by-length table, peers).

Every field a reader needs to redo the arithmetic is required: raw seconds per
round, workload sizes, checksums, the machine, the compiler flags and the
paper's printed numbers. Sections that were not measured are ``null``; a table
stopped by Ctrl-C holds the kernels and rounds that finished
(``rounds_completed`` says how many rounds every kernel has).
"""

from __future__ import annotations

from typing import Any

_NUM = {"type": "number"}
_INT = {"type": "integer", "minimum": 0}
_STR = {"type": "string"}

_TIMING = {
    "type": "object",
    "required": ["seconds", "median", "min", "max"],
    "properties": {"seconds": {"type": "array", "items": _NUM, "minItems": 1},
                   "median": _NUM, "min": _NUM, "max": _NUM},
}

_KERNEL = {
    "allOf": [_TIMING],
    "required": ["ns_per_voxel", "checksum"],
    "properties": {"ns_per_voxel": _NUM, "speedup_vs_kaufman": _NUM, "cost_vs_floor": _NUM,
                   "checksum": {"type": "string", "pattern": "^0x[0-9a-f]{16}$"}},
}

_NATIVE = {
    "type": "object",
    "required": ["workload", "recipe", "x", "lines", "voxels", "calls_per_round", "ties",
                 "rounds_completed", "order", "timing", "isa", "kernels", "checksummed",
                 "spec_sample_differing", "checksums_agree", "unstable_checksums",
                 "paper_seconds", "paper_ratios"],
    "properties": {
        "lines": _INT, "voxels": _INT, "calls_per_round": _INT, "rounds_completed": _INT,
        "x": {"type": ["integer", "null"]},
        "kernels": {"type": "object", "additionalProperties": _KERNEL,
                    "propertyNames": {"enum": ["kaufman", "spans", "spans2", "lanes", "floor",
                                                   "auto"]}},
        "checksummed": {"type": ["object", "null"], "additionalProperties": _TIMING},
        "spec_sample_differing": {"type": "object", "additionalProperties": _INT},
        "checksums_agree": {"type": "boolean"},
        "paper_seconds": {"type": ["object", "null"]},
        "paper_ratios": {"type": ["object", "null"]},
    },
}

_PATH = {
    "allOf": [_TIMING],
    "required": ["per_line_median", "ns_per_voxel", "lines_differing_from_spec", "note"],
}

_SINGLE = {"allOf": [_TIMING], "required": ["calls", "per_call_median"]}

_PYTHON = {
    "type": ["object", "null"],
    "required": ["x", "lines", "voxels", "seed", "skipped", "paths", "single_line"],
    "properties": {
        "paths": {"type": "object", "additionalProperties": _PATH},
        "single_line": {"type": "object", "required": ["p", "q", "voxels", "paths"],
                        "properties": {"paths": {"type": "object",
                                                 "additionalProperties": _SINGLE}}},
    },
}

_MACHINE = {
    "type": "object",
    "required": ["cpu_model", "cpu_flags", "logical_cores", "usable_cores", "platform",
                 "python", "python_implementation", "numpy", "load_average_at_start",
                 "native"],
    "properties": {"native": {"type": "object", "required": ["compiler", "cflags"]}},
}

_TARGET = {
    "type": "object",
    "required": ["name", "target", "measured", "met", "where"],
    "properties": {"measured": {"type": ["number", "null"]},
                   "met": {"type": ["boolean", "null"]}},
}

SCHEMA: dict[str, Any] = {
    "$schema": "https://json-schema.org/draft/2020-12/schema",
    "title": "voxline bench record",
    "type": "object",
    "required": ["format", "created", "command", "interrupted", "settings", "machine",
                 "paper_table2", "native", "random", "python", "batch", "isa", "lengths",
                 "peer", "instructions", "targets", "notes"],
    "properties": {
        "format": {"const": "voxline-bench/2"},
        "created": _STR,
        "command": {"type": "array", "items": _STR},
        "interrupted": {"type": ["string", "null"]},
        "settings": {"type": "object",
                     "required": ["x", "repeat", "min_time", "ties", "seed", "random_lines", "len",
                                  "sample", "chunk_lines", "python", "callgrind_x",
                                  "checksummed", "peer_rust", "peer_x"]},
        "machine": _MACHINE,
        "paper_table2": {"type": "object", "required": ["seconds", "machine", "names"]},
        "native": {"type": "array", "items": _NATIVE},
        "random": {"oneOf": [{"type": "null"}, _NATIVE]},
        "python": _PYTHON,
        "batch": {"type": ["object", "null"], "required": ["x", "lines", "voxels", "paths"]},
        "isa": {"type": ["object", "null"], "required": ["x", "voxels", "paths"]},
        "lengths": {"type": ["object", "null"]},
        "peer": {"type": ["object", "null"], "required": ["x", "voxels", "rustc", "paths"]},
        "instructions": {"type": ["object", "null"], "required": ["x", "voxels", "kernels"]},
        "targets": {"type": "array", "items": _TARGET},
        "notes": {"type": "array", "items": _STR},
    },
}

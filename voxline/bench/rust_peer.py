"""``voxline bench --peer rust``: the Rust crate ``line_drawing``'s ``Bresenham3d`` on the pyramid.

A peer, not a reference: Bresenham3d is a 3D Bresenham walk (integer
decisions, ties its own way), not voxline's nearest-voxel line, so only its
speed is compared (its voxel count is checked: one voxel per step, n + 1 per
line, like every kernel here). When ``cargo`` is on PATH, a tiny program is
written into a build directory, built ``--release`` against the crate from
crates.io (version pinned: :data:`CRATE`), and run on the same pyramid
workload, on one thread, in two ways per round (``repeat`` timed rounds after
one untimed warm-up round), each voxel an ``(i32, i32, i32)`` tuple (12 bytes,
as voxline's three int32 rows):

- ``seconds``: every line collected into one ``Vec`` reused per line (cleared,
  capacity kept): it stays in cache, like the kernel timed the paper's way;
- ``seconds_all``: every line appended to one ``Vec`` holding the whole
  workload (capacity reserved before timing, cleared once per round): every
  voxel written to memory, like ``voxline.lines(out=)``.

A ``std::hint::black_box`` follows each line. It prints one JSON line: the
seconds of every round in both ways and the voxels of one round. Without
``cargo`` (or when the build fails, e.g. offline) the peer is skipped with a
note saying why.
"""

from __future__ import annotations

import json
import shutil
import subprocess
from pathlib import Path
from typing import Any

#: The crate and version the peer builds against (pinned: it affects recorded figures).
CRATE = ("line_drawing", "1.0.0")

CARGO_TOML = f"""[package]
name = "voxline-rust-peer"
version = "0.1.0"
edition = "2021"

[dependencies]
{CRATE[0]} = "={CRATE[1]}"

[profile.release]
opt-level = 3
codegen-units = 1
lto = true
"""

MAIN_RS = r"""
use line_drawing::Bresenham3d;
use std::hint::black_box;
use std::time::Instant;

fn round(x: i32, out: &mut Vec<(i32, i32, i32)>) -> u64 {
    let mut voxels: u64 = 0;
    for a in 0..=x {
        for b in 0..=a / 2 {
            for c in 0..=a / 2 {
                out.clear();
                out.extend(Bresenham3d::new((0, 0, 0), (a, b, c)));
                voxels += out.len() as u64;
                black_box(&out);
            }
        }
    }
    voxels
}

fn round_all(x: i32, all: &mut Vec<(i32, i32, i32)>) -> u64 {
    all.clear();
    for a in 0..=x {
        for b in 0..=a / 2 {
            for c in 0..=a / 2 {
                all.extend(Bresenham3d::new((0, 0, 0), (a, b, c)));
                black_box(&all);
            }
        }
    }
    all.len() as u64
}

fn listed(seconds: &[f64]) -> String {
    let list: Vec<String> = seconds.iter().map(|s| format!("{:e}", s)).collect();
    list.join(", ")
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let x: i32 = args[1].parse().expect("x");
    let repeat: usize = args[2].parse().expect("repeat");
    let mut out: Vec<(i32, i32, i32)> = Vec::with_capacity(x as usize + 1);
    let voxels = round(x, &mut out);
    let mut all: Vec<(i32, i32, i32)> = Vec::with_capacity(voxels as usize);
    assert_eq!(round_all(x, &mut all), voxels);
    let (mut seconds, mut seconds_all) = (Vec::new(), Vec::new());
    for _ in 0..repeat {
        let t = Instant::now();
        let v = round(x, &mut out);
        seconds.push(t.elapsed().as_secs_f64());
        assert_eq!(v, voxels);
        let t = Instant::now();
        let v = round_all(x, &mut all);
        seconds_all.push(t.elapsed().as_secs_f64());
        assert_eq!(v, voxels);
    }
    println!("{{\"voxels\": {}, \"seconds\": [{}], \"seconds_all\": [{}]}}", voxels,
             listed(&seconds), listed(&seconds_all));
}
"""


class PeerUnavailable(RuntimeError):
    """The Rust peer cannot be built or run here; the message says why."""


def build(directory: Path, timeout: float = 600.0) -> Path:
    """Write and build the peer program in ``directory``; return the binary's path."""
    cargo = shutil.which("cargo")
    if cargo is None:
        raise PeerUnavailable("cargo is not on PATH (install Rust to add this peer)")
    (directory / "src").mkdir(parents=True, exist_ok=True)
    (directory / "Cargo.toml").write_text(CARGO_TOML)
    (directory / "src" / "main.rs").write_text(MAIN_RS)
    try:
        done = subprocess.run([cargo, "build", "--release", "--quiet"], cwd=directory,
                              capture_output=True, text=True, timeout=timeout, check=False)
    except subprocess.TimeoutExpired:
        raise PeerUnavailable(f"cargo build did not finish in {timeout:.0f} s") from None
    if done.returncode != 0:
        last = (done.stderr.strip().splitlines() or ["no output"])[-1]
        raise PeerUnavailable(f"cargo build failed (offline? no crates.io?): {last}")
    return directory / "target" / "release" / "voxline-rust-peer"


def rustc_version() -> str | None:
    rustc = shutil.which("rustc")
    if rustc is None:
        return None
    done = subprocess.run([rustc, "--version"], capture_output=True, text=True, check=False)
    return done.stdout.strip() or None


def run(binary: Path, x: int, repeat: int, timeout: float = 3600.0) -> dict[str, Any]:
    """Run the built peer on pyramid ``x``: ``{"voxels", "seconds", "seconds_all"}``."""
    try:
        done = subprocess.run([str(binary), str(x), str(repeat)], capture_output=True,
                              text=True, timeout=timeout, check=False)
    except subprocess.TimeoutExpired:
        raise PeerUnavailable(f"the Rust peer did not finish in {timeout:.0f} s") from None
    if done.returncode != 0:
        raise PeerUnavailable(f"the Rust peer failed: {done.stderr.strip()[-200:]}")
    data = json.loads(done.stdout)
    return {"voxels": int(data["voxels"]), "seconds": [float(s) for s in data["seconds"]],
            "seconds_all": [float(s) for s in data["seconds_all"]]}

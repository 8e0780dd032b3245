#!/usr/bin/env bash
# Check the Coq proofs (proofs/coq: Spec.v generated from spec/line.py, Symmetry.v,
# SpecLink.v, SpecLine.v, Loop.v, and Compute.v written here) with coqc, in build/coq.
# Without coqc: install Debian's coq when running as root with apt-get (CI does),
# otherwise fail (exit 1) when VOXLINE_REQUIRE_COQ=1 (make test-coq sets it unless
# told VOXLINE_REQUIRE_COQ=0), else print a visible warning naming the install
# command and skip this step only (exit 0). Any proof error fails (exit 1).
set -uo pipefail
cd "$(dirname "$0")/../.."
if ! command -v coqc >/dev/null 2>&1; then
  if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; then
    echo "coq: coqc missing; installing Debian's coq (apt-get install -y coq)" >&2
    { apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq coq; } >&2
  fi
fi
if ! command -v coqc >/dev/null 2>&1 && [ "${VOXLINE_REQUIRE_COQ:-0}" = 1 ]; then
  echo "coq: coqc not found and VOXLINE_REQUIRE_COQ=1: the Coq proofs in proofs/coq were NOT checked" >&2
  echo "coq: install it (Debian/Ubuntu: apt-get install coq), or VOXLINE_REQUIRE_COQ=0 to skip" >&2
  exit 1
fi
if ! command -v coqc >/dev/null 2>&1; then
  echo "" >&2
  echo "WARNING: coqc not found: the Coq proofs in proofs/coq (Symmetry.v, Loop.v) were NOT checked." >&2
  echo "WARNING: install it (Debian/Ubuntu: sudo apt-get install coq) and run make test-coq." >&2
  echo "" >&2
  exit 0
fi
mkdir -p build/coq
# Spec.v is generated from spec/line.py (tests/test_proofs_coq.py checks it is current);
# Compute.v runs it on 10**4 inputs against Python's values.
python=".venv/bin/python"; [ -x "$python" ] || python=python3
if ! "$python" -m voxline.proofs.coq_gen build/coq; then
  echo "coq: could not write build/coq/Compute.v (python -m voxline.proofs.coq_gen)" >&2
  exit 1
fi
out=""
for proof in Spec Symmetry SpecLink SpecLine Loop Compute; do
  [ "$proof" = Compute ] || cp "proofs/coq/$proof.v" "build/coq/$proof.v"
  part=$(cd build/coq && coqc -q "$proof.v" 2>&1)
  status=$?
  out+="$part"$'\n'
  if [ "$status" -ne 0 ]; then
    echo "$part" >&2
    echo "coq: proofs/coq/$proof.v FAILED under $(coqc --version | head -1)" >&2
    exit 1
  fi
done
if [ "$(grep -c 'Closed under the global context' <<<"$out")" -ne 7 ]; then
  echo "$out" >&2
  echo "coq: a theorem depends on an axiom (Print Assumptions)" >&2
  exit 1
fi
echo "coq: voxline_symmetric_line (the whole line, any D, over Spec.v generated from spec/line.py and spec/inputs.py), central_symmetry, middle_voxel (and both for Spec.v), loop_induction, loop_exit checked, no axioms; Spec.coordinate and Spec.voxel_ = Python's on 10**4 inputs each ($(coqc --version | head -1))"

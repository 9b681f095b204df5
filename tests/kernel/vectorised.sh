#!/bin/sh
# vectorised.sh BILAYER: the batched pair kernel's loop for the contacts that go on
# (batch_going_on, src/engine/pair_kernel.c) is vectorised in the optimised build, as the README
# and docs/hacking.md say: its square roots are packed ones (sqrtpd), four or two pairs each.
set -e
n=$(objdump -d --no-show-raw-insn "$1" | awk '/<batch_going_on>:/,/^$/' | grep -c 'sqrtpd' || true)
if [ "$n" -gt 0 ]; then
  echo "ok: batch_going_on has $n packed square roots"
else
  echo "FAILED: batch_going_on has no packed square root (not vectorised, or renamed or inlined)"
  exit 1
fi

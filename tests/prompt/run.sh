#!/bin/sh
# run.sh BILAYER TESTS_DIR: the prompt tried as a user would, on a pseudo-terminal (drive.py):
# the workbench (values, multi-line input, help, Tab, Ctrl-C out of Lua code and sim:run, thermo,
# SIGTERM), the post-mortem after a failing scenario, history kept from one start to the next.
bilayer=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
here=$(cd "$2" && pwd)
cd "$(mktemp -d)" || exit 1
export BILAYER_HISTORY="$PWD/history" HOME="$PWD"
fail() { echo "FAIL: $*"; exit 1; }
drive() { script=$1; shift; timeout 120 /usr/bin/python3 "$here/prompt/drive.py" "$bilayer" "$here/prompt/$script" "$@" > "$script.log" 2>&1 || { cat "$script.log"; fail "$script"; }; echo "ok: $script"; }
drive workbench.txt
grep -q "exit status 130" workbench.txt.log || fail "SIGTERM did not end the prompt with status 130"
drive postmortem.txt "$here/prompt/postmortem.lua"
drive history_write.txt
drive history_read.txt
grep -q 'print("mark" .. 6 \* 7)' history || fail "history file: $(cat history)"
# BILAYER_HISTORY= (empty): no history file at all
mkdir nohist && (cd nohist && HOME="$PWD" BILAYER_HISTORY= timeout 60 /usr/bin/python3 "$here/prompt/drive.py" "$bilayer" "$here/prompt/history_write.txt" > ../nohist.log 2>&1) || { cat nohist.log; fail "prompt without history"; }
[ -z "$(ls -A nohist)" ] || fail "BILAYER_HISTORY= still wrote: $(ls -A nohist)"
echo "ok: no history file with BILAYER_HISTORY="

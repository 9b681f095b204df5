#!/bin/sh
# commands.sh BILAYER: `bilayer export` and `bilayer plot` on files that are not output files
# (a checkpoint, another program's HDF5 file, a text file, a missing file) say what the file is
# in one line and exit 1, writing nothing; export keeps an existing dump unless --overwrite.
bilayer=$1 fails=0
cd "$(mktemp -d)" || exit 1
cat > tiny.lua <<'LUA'
local sim = bilayer.baseline{nx = 8, ny = 8}
sim:output{file = "tiny.h5", interval = 1e-4, overwrite = true}
sim:run{steps = 30}
sim:checkpoint("tiny.ck.h5")
LUA
"$bilayer" scenario tiny.lua > /dev/null || { echo "FAIL  tiny.lua did not run"; exit 1; }
h5copy -i tiny.h5 -o foreign.h5 -s /h5md -d /h5md                       # no /particles
h5copy -p -i tiny.h5 -o nopos.h5 -s /particles/heavy/box -d /particles/heavy/box  # no frames
echo "a text file" > text.h5

# expect STATUS TEXT COMMAND...: the status, one line on stderr containing TEXT
expect() {
  want=$1 text=$2; shift 2
  err=$("$@" 2>&1 >/dev/null); got=$?
  if [ "$got" = "$want" ] && [ "$(printf '%s\n' "$err" | wc -l)" = 1 ] &&
     printf '%s' "$err" | grep -qF -- "$text"; then
    echo "ok    $* -> $got: $err"
  else
    echo "FAIL  $* -> $got (want $want): $err"; echo "      expected: $text"
    fails=$((fails + 1))
  fi
}
# wrote OUT COMMAND...: status 0 and "wrote OUT"
wrote() {
  want=$1; shift
  if out=$("$@" 2>&1) && [ "$out" = "wrote $want" ]; then echo "ok    $* -> $out"
  else echo "FAIL  $* -> $out"; fails=$((fails + 1)); fi
}
ck="'tiny.ck.h5' is a bilayer checkpoint, not an output file: \`bilayer resume tiny.ck.h5\`"
for cmd in export plot; do
  expect 1 "$ck" "$bilayer" $cmd tiny.ck.h5
  expect 1 "'foreign.h5' has no /particles group: not a bilayer output file" "$bilayer" $cmd foreign.h5
  expect 1 "'nopos.h5' has no /particles/*/position/value frames" "$bilayer" $cmd nopos.h5
  expect 1 "'text.h5' is not an HDF5 file" "$bilayer" $cmd text.h5
  expect 1 "'missing.h5': No such file or directory" "$bilayer" $cmd missing.h5
done
if ls ./*.dump ./*.png > /dev/null 2>&1; then
  echo "FAIL  a refused export or plot left files: $(ls ./*.dump ./*.png)"; fails=$((fails + 1))
fi

# an existing dump is kept unless --overwrite, which may come anywhere after `export`
wrote tiny.dump "$bilayer" export tiny.h5
echo "not a dump" > kept.dump
expect 1 "export: 'tiny.dump' exists; remove it or pass --overwrite" "$bilayer" export tiny.h5
expect 1 "export: 'kept.dump' exists; remove it or pass --overwrite" "$bilayer" export tiny.h5 kept.dump
if [ "$(cat kept.dump)" = "not a dump" ]; then echo "ok    kept.dump untouched"
else echo "FAIL  kept.dump was overwritten"; fails=$((fails + 1)); fi
wrote kept.dump "$bilayer" export --overwrite tiny.h5 kept.dump
wrote tiny.dump "$bilayer" export tiny.h5 --overwrite
rm kept.dump; echo "not a dump" > kept.dump
wrote kept.dump "$bilayer" export tiny.h5 kept.dump --overwrite
frames=$(grep -c TIMESTEP kept.dump) # 30 steps of 1e-5 s, a frame every 1e-4 s: 0, 10, 20, 30
if [ "$frames" = 4 ]; then echo "ok    kept.dump now holds the $frames frames"
else echo "FAIL  kept.dump holds $frames frames, not 4"; fails=$((fails + 1)); fi
"$bilayer" export tiny.h5 --force > /dev/null 2> usage.txt
if [ $? = 2 ] && grep -q "unknown option '--force' (--overwrite is the one)" usage.txt; then echo "ok    export --force is a usage error naming the option"
else echo "FAIL  export --force: $(cat usage.txt)"; fails=$((fails + 1)); fi
if "$bilayer" --help | grep -q -- "export FILE.h5 \[OUT.dump\] \[--overwrite\]"; then
  echo "ok    --help shows --overwrite"
else echo "FAIL  --help lacks --overwrite"; fails=$((fails + 1)); fi
echo "$fails failed"
[ "$fails" = 0 ]

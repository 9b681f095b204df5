#!/bin/sh
# plot.sh BILAYER: bilayer plot writes its figures into the current folder, not beside the
# input, each as PNG and PDF; a figure per observer type it draws; `plot A.h5 A.h5` (no
# parameter differs) draws the files' figures and exits 0 with a note instead of failing.
bilayer=$1 fails=0
cd "$(mktemp -d)" || exit 1
mkdir data figures
cat > data/tiny.lua <<'LUA'
local sim, heavy, light = bilayer.baseline{nx = 8, ny = 8}
sim:output{file = "data/tiny.h5", interval = 0.01, overwrite = true}
sim:observe("velocity", {species = light, interval = 1e-3})
sim:observe("energy", {interval = 1e-3})
sim:observe("mixing", {species = heavy, partner = light, interval = 1e-3})
sim:run{time = 0.3}
LUA
"$bilayer" scenario data/tiny.lua > /dev/null || { echo "FAIL  tiny.lua did not run"; exit 1; }
check() { if [ "$1" = 0 ]; then echo "ok    $2"; else echo "FAIL  $2"; fails=$((fails + 1)); fi; }
cd figures
"$bilayer" plot ../data/tiny.h5 > list.txt 2> err.txt
check $? "plot ../data/tiny.h5 exits 0: $(cat err.txt)"
[ -z "$(ls ../data | grep -v '^tiny\.\(h5\|xmf\|xdmf2\.xmf\|lua\)$')" ]
check $? "nothing written beside the input: $(ls ../data | tr '\n' ' ')"
for f in velocity_light_horizontal velocity_light_vertical velocity_light_temperature energy \
         mixing_heavy top_view; do
  [ -s tiny_$f.png ] && [ "$(head -c 4 tiny_$f.pdf)" = "%PDF" ]
  check $? "tiny_$f.png and tiny_$f.pdf in the current folder"
done
[ "$(grep -c '\.png$' list.txt)" = "$(grep -c '\.pdf$' list.txt)" ]
check $? "a PDF for every PNG ($(grep -c '\.png$' list.txt) of each)"
"$bilayer" plot ../data/tiny.h5 ../data/tiny.h5 > /dev/null 2> err.txt
check $? "plot A.h5 A.h5 exits 0"
grep -q "no command-line parameter differs between the files: no sweep figures" err.txt
check $? "  and says why there is no sweep: $(tail -1 err.txt)"
# files of two scenarios are no sweep (glued.h5 mixing.h5 drew a one-point "sweep" against a
# parameter one of them alone has, with gnuplot's warnings): said, each file's figures drawn
(cd .. && sed 's/tiny\.h5/other.h5/; s/nx = 8, ny = 8/nx = 8, ny = 8, c = 0.3/' data/tiny.lua > data/other.lua &&
  "$bilayer" scenario data/other.lua > /dev/null) || echo "FAIL  other.lua did not run"
"$bilayer" plot ../data/tiny.h5 ../data/other.h5 > /dev/null 2> err.txt
check $? "plot of two scenarios' files exits 0"
grep -q "come from different scenarios (tiny.lua, other.lua): no sweep figures" err.txt &&
  ! grep -qi "warning" err.txt
check $? "  and says they are no sweep: $(tail -1 err.txt)"
# a PREFIX in a folder that is not there: one line naming it, exit 1, nothing on stdout (gnuplot
# had printed a block per figure, and the figures' bytes went to stdout)
"$bilayer" plot ../data/tiny.h5 nowhere/x > out.txt 2> err.txt
st=$?
[ $st = 1 ] && [ ! -s out.txt ] && [ "$(wc -l < err.txt)" = 1 ] && grep -q "folder 'nowhere': No such file or directory" err.txt
check $? "plot into a folder not there: exit $st, one line: $(head -c 200 err.txt), stdout $(wc -c < out.txt) bytes"
echo "$fails failed"
[ "$fails" = 0 ]

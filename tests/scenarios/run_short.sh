#!/bin/sh
# run_short.sh BILAYER SOURCE_DIR [nopaper]: every shipped scenario runs in a short mode (time=,
# and c= where the scenario declares it) and exits 0; a bare name is found among the shipped
# ones; then paper/all.lua short=true, unless nopaper (the sanitizer build) is given.
bilayer=$1 src=$2 paper=${3:-paper} fails=0
cd "$(mktemp -d)" || exit 1
for f in "$src"/scenarios/*.lua; do
  name=$(basename "$f")
  args="time=0.04"
  grep -q 'param("c"' "$f" && args="$args c=0.1"
  grep -q 'param("transient"' "$f" && args="$args transient=0.02"
  grep -q 'param("every"' "$f" && args="$args every=0.02"
  # shellcheck disable=SC2086
  if out=$("$bilayer" scenario "$name" $args 2>&1); then
    echo "ok    $name $args"
    printf '%s\n' "$out" | head -4 | sed 's/^/      /'
  else
    echo "FAIL  $name $args: $out"
    fails=$((fails + 1))
  fi
done
# every scenario of scenarios/paper in its short version (paper/all.lua short=true), each
# leaving its markdown table and figures
if [ "$paper" = nopaper ]; then
  echo "skip  paper/all.lua short=true (nopaper)"
elif out=$("$bilayer" scenario paper/all.lua short=true dir=paper figures=paper_figures 2>&1) &&
   [ "$(grep -c '| ok |' paper_figures/rebuild.md)" = 14 ] && [ -s paper_figures/fig2_distributions.png ] &&
   [ -s paper_figures/coverage_flatness.png ] && [ -s paper_figures/mixing_onset.png ] &&
   grep -q '| 0.10 |' paper_figures/coverage.md && grep -q '| 0.5 | snapshot |' paper_figures/glued_grid.md &&
   [ -s paper_figures/mixing_after.png ] && [ -s paper_figures/correlation.png ] &&
   grep -q '| 0.5 | lh |' paper_figures/first_collision_fits.md; then
  echo "ok    paper/all.lua short=true: 13 scenarios, $(ls paper_figures/*.png | wc -l) figures"
else
  echo "FAIL  paper/all.lua short=true: $(printf '%s' "$out" | tail -5)"; fails=$((fails + 1))
fi
# the interactive prompt reads statements and expressions, and keeps going after an error
out=$(printf 'x = 6 * 7\nx\nerror("oops")\nsim = bilayer.new{dt = 1e-5}\nsim.dt\n' | "$bilayer" -i 2>&1)
if printf '%s' "$out" | grep -q '^.*42' && printf '%s' "$out" | grep -q 'oops' &&
   printf '%s' "$out" | grep -q '1e-05'; then
  echo "ok    bilayer -i evaluates lines and survives errors"
else
  echo "FAIL  bilayer -i: $out"; fails=$((fails + 1))
fi
"$bilayer" --version | grep -q '^bilayer [0-9]' && echo "ok    --version" || fails=$((fails + 1))
"$bilayer" --help | grep -q 'usage: bilayer scenario' && echo "ok    --help" || fails=$((fails + 1))
"$bilayer" frobnicate 2>/dev/null; [ $? = 2 ] && echo "ok    unknown command exits 2" || fails=$((fails + 1))
# the scenarios wrote their HDF5 files; an existing file is not overwritten silently
if [ -f baseline.h5 ] && ! "$bilayer" scenario baseline.lua time=0.01 2>err.txt &&
   grep -q "exists" err.txt && "$bilayer" scenario baseline.lua time=0.1 overwrite=true >/dev/null; then
  echo "ok    baseline.h5 written; rerunning refuses to overwrite it unless overwrite=true"
else
  echo "FAIL  output file handling: $(cat err.txt)"; fails=$((fails + 1))
fi
# a typo on the command line is caught before the output is made: no file left behind, and
# the corrected run then works
if ! "$bilayer" scenario baseline.lua tim=1 output=typo.h5 2>err.txt && grep -q "unknown parameter 'tim'" err.txt &&
   [ ! -e typo.h5 ] && [ ! -e typo.xmf ] &&
   "$bilayer" scenario baseline.lua time=0.04 transient=0.02 c=0.1 output=typo.h5 >/dev/null 2>&1; then
  echo "ok    a misspelt parameter leaves no output file; the corrected run writes it"
else
  echo "FAIL  misspelt parameter with output=: $(cat err.txt; ls typo.*)"; fails=$((fails + 1))
fi
if "$bilayer" export baseline.h5 >/dev/null && grep -q "ITEM: ATOMS id type element x y z vx vy vz omegax omegay omegaz radius mass" baseline.dump; then
  echo "ok    bilayer export writes a LAMMPS dump ($(grep -c TIMESTEP baseline.dump) frames)"
else
  echo "FAIL  bilayer export"; fails=$((fails + 1))
fi
if "$bilayer" plot baseline.h5 fig >/dev/null 2>&1 && [ -s fig_velocity_light_horizontal.png ] && [ -s fig_top_view.png ] && [ -s fig_top_view.pdf ]; then
  echo "ok    bilayer plot draws $(ls fig_*.png | wc -l) PNG figures and their PDFs"
else
  echo "FAIL  bilayer plot"; fails=$((fails + 1))
fi
[ "$fails" = 0 ]

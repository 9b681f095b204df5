#!/bin/sh
# render.sh FILE.h5 OUT.png [FRAME]: render.py in pvbatch under a virtual X server (Debian's
# ParaView is built for GLX; Xvfb from the xvfb package). docs/figures/paraview_baseline.png
# comes from `docs/paraview/render.sh baseline.h5 docs/figures/paraview_baseline.png`.
# xvfb-run -a can lose the race for a display number to another one starting at the same moment
# ("bad X server connection"): a second try takes another.
here=$(cd "$(dirname "$0")" && pwd)
for try in 1 2 3; do
  xvfb-run -a -s "-screen 0 1280x1024x24" pvbatch "$here/render.py" "$@" && exit 0
  echo "render.sh: try $try failed" >&2
done
exit 1

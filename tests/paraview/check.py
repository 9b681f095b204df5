# SPDX-License-Identifier: GPL-3.0-or-later
# check.py FILE.h5 (run by pvpython): the XDMF side files of an output file open in ParaView, with
# the default reader (OpenDataFile on FILE.xmf: Xdmf3) and the legacy "XDMF Reader"
# (FILE.xdmf2.xmf); for the first and the last frame, every species' points, velocity, spin, id,
# species, mass and radius equal the HDF5 file's values (read with h5dump), and the reader's
# times are the frames' times in seconds.
import os
import re
import subprocess
import sys

from paraview import servermanager
from paraview.simple import OpenDataFile, XDMFReader
from vtkmodules.vtkCommonDataModel import vtkCompositeDataSet

h5 = os.path.abspath(sys.argv[1])
fails = 0


def h5values(path):
    """Every value of a dataset, flattened, as h5dump prints it (17 significant digits)."""
    out = subprocess.run(["h5dump", "-m", "%.17g", "-y", "-w", "0", "-d", path, h5],
                         check=True, capture_output=True, text=True).stdout
    body = out[out.index("DATA {") + 6:out.rindex("}")]
    return [float(v) for v in re.findall(r"[-+0-9.eE]+", body.split("}")[0])]


def check(ok, what):
    global fails
    print(("ok    " if ok else "FAIL  ") + what)
    fails += 0 if ok else 1


def leaves(data):
    """The point sets of a reader's output: one per species."""
    if not data.IsA("vtkCompositeDataSet"):
        return [data]
    it = data.NewIterator()
    it.InitTraversal()
    found = []
    while not it.IsDoneWithTraversal():
        found.append(it.GetCurrentDataObject())
        it.GoToNextItem()
    return found


def column(block, name):
    a = block.GetPointData().GetArray(name) if name != "position" else block.GetPoints().GetData()
    if a is None:
        return None
    return [a.GetComponent(i, c) for i in range(a.GetNumberOfTuples())
            for c in range(a.GetNumberOfComponents())]


def close(a, b):
    return a is not None and len(a) == len(b) and all(
        abs(x - y) <= 1e-12 * max(1.0, abs(y)) for x, y in zip(a, b))


names = subprocess.run(["h5ls", h5 + "/particles"], check=True, capture_output=True,
                       text=True).stdout.split()[::2]
species = {}  # 1-based species index -> group name
for name in names:
    try:
        species[int(h5values("/particles/%s/species" % name)[0])] = name
    except subprocess.CalledProcessError:
        check(False, "%s has no /particles/%s/species dataset" % (h5, name))
if len(species) != len(names):
    sys.exit(1)
times = h5values("/particles/%s/position/time" % names[0])
frames = [0, len(times) - 1]
base = h5[:-3] if h5.endswith(".h5") else h5
for label, make in (("default reader (Xdmf3)", lambda: OpenDataFile(base + ".xmf")),
                    ("legacy XDMF Reader", lambda: XDMFReader(FileNames=[base + ".xdmf2.xmf"]))):
    reader = make()
    reader.UpdatePipelineInformation()
    got = list(reader.TimestepValues)
    check(close(got, times), "%s: %s reports %d times in seconds, %s" %
          (label, type(reader).__name__, len(got), got[:3]))
    for t in frames:
        reader.UpdatePipeline(times[t])
        blocks = leaves(servermanager.Fetch(reader))
        total = sum(b.GetNumberOfPoints() for b in blocks)
        want = sum(len(h5values("/particles/%s/id" % n)) for n in names)
        check(total == want, "%s, frame %d (t = %g s): %d points of %d" %
              (label, t, times[t], total, want))
        for b in blocks:
            sp = column(b, "species")
            name = species.get(int(sp[0])) if sp else None
            if name is None:
                check(False, "%s: a block without a species array" % label)
                continue
            for array, width in (("position", 3), ("velocity", 3), ("spin", 3)):
                n = len(h5values("/particles/%s/id" % name))
                want = h5values("/particles/%s/%s/value[%d,0,0;;1,%d,%d]" % (name, array, t, n,
                                                                            width))
                check(close(column(b, array), want), "%s, frame %d, %s: %s equal the file's" %
                      (label, t, name, array))
            for array in ("id", "species", "mass", "radius"):
                check(close(column(b, array), h5values("/particles/%s/%s" % (name, array))),
                      "%s, frame %d, %s: %s equal the file's" % (label, t, name, array))
print("%d failed" % fails)
sys.exit(1 if fails else 0)

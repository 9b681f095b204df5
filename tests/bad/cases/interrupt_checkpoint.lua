local sim = bilayer.baseline{nx = 16, ny = 16}
sim:run{time = 1000, checkpoint = {file = "stopped.ck.h5", interval = 0.05}}

-- jobs must be a whole number of processes
bilayer.sweep{scenario = "baseline.lua", dir = "sweep", points = {}, jobs = 1.5}

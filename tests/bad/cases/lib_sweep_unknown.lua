-- a misspelt option of bilayer.sweep
bilayer.sweep{scenario = "baseline.lua", dir = "sweep", points = {}, jbos = 2}

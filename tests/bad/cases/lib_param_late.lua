-- a parameter declared after the first sim:run: refused (check_params has run already)
local sim = bilayer.baseline{nx = 6, ny = 6}
sim:run{steps = 1}
local late = param("late", 1)

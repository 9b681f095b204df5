-- misspelt options of the library: refused, every one named, with the known names
local sim = bilayer.baseline{gama = 3, frequncy = 60}

local sim = bilayer.new{dt = 1e-5}
local x = nil
print(x.field)

-- an output name that fits the .h5 (250 bytes) but not ParaView's side file (.xdmf2.xmf: 257),
-- which had been left out without a word
local sim = bilayer.new{dt = 1e-5, box = {0.02, 0.02}}
local a = sim:species{name = "a", mass = 1e-5, radius = 1e-3}
sim:contact(a, a, {e = 0.7, tn = 1e-3})
sim:contact(a, "plate", {e = 0.7, tn = 1e-3})
local tmp = os.tmpname() -- (a folder outside the sources; the name alone is used)
os.remove(tmp)
sim:output{file = tmp:match("^(.*/)") .. string.rep("e", 247) .. ".h5"}

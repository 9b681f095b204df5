-- sim:restore into a simulation of another scene: named as sim:restore's refusal (it said
-- "resume: the scenario built ... (other parameters?)", words of bilayer resume)
local a = bilayer.baseline{nx = 4, ny = 4}
a:run{steps = 2, checkpoint = false}
a:checkpoint("other.ck.h5")
local b = bilayer.baseline{nx = 6, ny = 6}
b:restore("other.ck.h5")

-- SPDX-License-Identifier: GPL-3.0-or-later
-- study.lua: the sweep of the engine tests: tiny.lua at two coverages, two seeds each (four
-- tasks), every task `time` simulated seconds.
--   bilayer sweep tests/sweep/study.lua [dir=study] [time=0.3] [--on local|slurm|parallel]
local here = debug.getinfo(1, "S").source:match("^@(.*/)") or "./"
local dir = param("dir", "study")
local time = param("time", 0.3)
bilayer.sweep{scenario = here .. "tiny.lua", product = {coverage = {0.1, 0.3}}, seeds = 2,
              dir = dir, args = {"time=" .. time, "transient=0.1"}}

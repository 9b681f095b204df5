-- SPDX-License-Identifier: GPL-3.0-or-later
-- Chung & Ooi's test 1: elastic normal impact of two identical spheres (R = 0.01 m, each at
-- 10 m/s: closing at 20 m/s), glass and limestone, Hertz-Mindlin and linear laws.
local run = require "chung_ooi_normal"
run(1, {{{mat = "glass", R = 0.01}, {mat = "glass", R = 0.01}, name = "glass"},
        {{mat = "limestone", R = 0.01}, {mat = "limestone", R = 0.01}, name = "limestone"}}, 20)

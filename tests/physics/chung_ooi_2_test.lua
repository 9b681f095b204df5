-- SPDX-License-Identifier: GPL-3.0-or-later
-- Chung & Ooi's test 2: elastic normal impact of a sphere (R = 0.1 m, 0.2 m/s) on the rigid
-- plane, aluminium and magnesium alloys, Hertz-Mindlin and linear laws.
local run = require "chung_ooi_normal"
run(2, {{{mat = "al_alloy", R = 0.1}, nil, name = "al_alloy"},
        {{mat = "mg_alloy", R = 0.1}, nil, name = "mg_alloy"}}, 0.2)

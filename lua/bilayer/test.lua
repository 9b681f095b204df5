-- SPDX-License-Identifier: GPL-3.0-or-later
-- test.lua: checks for scenario-based tests, `require "bilayer.test"`. Each check prints one
-- line with the measured value and, when it fails, the test file's line; finish() ends the test
-- with a summary (an error when a check failed; a test that ends without it is finished at its
-- end), skip(reason) ends it as skipped. `bilayer test`
-- runs such files (*_test.lua), each in its own process.
local bilayer = ...

local M = {failures = 0, checks = 0, failed = {}}

-- file:line of the test that called the check: the first frame outside this library.
local function where()
  for level = 3, 30 do
    local info = debug.getinfo(level, "Sl")
    if not info then break end
    if info.currentline > 0 and not info.source:match("^@lua/bilayer/") then
      return info.short_src .. ":" .. info.currentline
    end
  end
  return "?"
end

local function record(ok, msg)
  M.checks = M.checks + 1
  if ok then
    print("  ok    " .. msg)
  else
    local at = where()
    print("  FAIL  " .. msg .. "  [" .. at .. "]")
    M.failures = M.failures + 1
    M.failed[#M.failed + 1] = at
  end
  return ok
end

--- check(ok, fmt, ...): passes when ok; the message says what was measured.
function M.check(ok, fmt, ...) return record(ok and true or false, string.format(fmt, ...)) end

--- near(got, want, tol, what): |got - want| <= tol |want| for a number tol (relative), or
--- within {rel=} / {abs=} (either may be given; both: either suffices).
function M.near(got, want, tol, what)
  local rel, abs = tol, nil
  if type(tol) == "table" then rel, abs = tol.rel, tol.abs end
  if rel == nil and abs == nil then error("near: give a tolerance (a number, {rel=} or {abs=})", 2) end
  local d = math.abs(got - want)
  local ok = (rel and d <= rel * math.abs(want)) or (abs and d <= abs) or false
  local bound = {}
  if rel then bound[#bound + 1] = string.format("relative %.2e, tolerance %.0e", d / math.abs(want), rel) end
  if abs then bound[#bound + 1] = string.format("difference %.3g, tolerance %.3g", d, abs) end
  return record(ok, string.format("%s: %.7g, expected %.7g (%s)", what or "value", got, want,
                                  table.concat(bound, "; ")))
end

--- close(got, want, rel, what): near with a relative tolerance (tests/lib/check.lua's name).
function M.close(got, want, rel, what) return M.near(got, want, rel, what) end

--- within_sigma(value, err, expected, k, what): a statistical result with its error bar lies
--- within k standard errors of an expected value.
function M.within_sigma(value, err, expected, k, what)
  k = k or 3
  if not (err > 0) then
    return record(false, string.format("%s: %.6g +- %.3g: the error must be positive", what or "value", value, err))
  end
  local z = math.abs(value - expected) / err
  return record(z <= k, string.format("%s: %.6g +- %.3g, expected %.6g (%.2f sigma, limit %g)",
                                      what or "value", value, err, expected, z, k))
end

--- agree(a, err_a, b, err_b, k, what): two measurements with their errors agree within k
--- combined standard errors, sqrt(err_a^2 + err_b^2).
function M.agree(a, ea, b, eb, k, what)
  k = k or 3
  local s = math.sqrt(ea * ea + eb * eb)
  if not (s > 0) then
    return record(false, string.format("%s: %.6g and %.6g: the errors must be positive", what or "values", a, b))
  end
  local z = math.abs(a - b) / s
  return record(z <= k, string.format("%s: %.6g +- %.3g against %.6g +- %.3g (%.2f sigma, limit %g)",
                                      what or "values", a, ea, b, eb, z, k))
end

--- skip(reason): ends the test as skipped (bilayer test counts it apart).
function M.skip(reason)
  print("SKIP: " .. tostring(reason))
  io.stdout:flush()
  os.exit(77, true)
end

--- finish(): the summary line; an error naming the failed checks' lines when any failed.
function M.finish()
  M.finished = true
  if M.failures > 0 then
    local lines, times = {}, {} -- each line once, with how many of its checks failed
    for _, at in ipairs(M.failed) do
      if not times[at] then lines[#lines + 1] = at end
      times[at] = (times[at] or 0) + 1
    end
    for k, at in ipairs(lines) do
      if times[at] > 1 then lines[k] = string.format("%s, %d times", at, times[at]) end
    end
    error(string.format("%d of %d check(s) failed (at %s)", M.failures, M.checks,
                        table.concat(lines, "; ")), 0)
  end
  print(string.format("all %d checks passed", M.checks))
end

-- A test that ends without finish() is finished at its end (bilayer._finish): before, one
-- that forgot it passed whatever its checks found.
bilayer._test_checks = M

return M -- require "bilayer.test" (its checks stay out of the bilayer table)

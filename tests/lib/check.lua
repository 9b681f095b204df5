-- check.lua: assertions for the Lua tests. Each check prints one line with the measured value;
-- finish() fails the test (exit status 1) if any check failed.
local M = {failures = 0}

function M.check(ok, fmt, ...)
  local msg = string.format(fmt, ...)
  print((ok and "  ok    " or "  FAIL  ") .. msg)
  if not ok then M.failures = M.failures + 1 end
  return ok
end

--- |got - want| <= tol * |want| (relative), printing both.
function M.close(got, want, tol, what)
  local rel = math.abs(got - want) / math.abs(want)
  return M.check(rel <= tol, "%s: %.7g, expected %.7g (relative error %.2e, tolerance %.0e)",
                 what, got, want, rel, tol)
end

function M.finish()
  if M.failures > 0 then error(string.format("%d check(s) failed", M.failures), 0) end
  print("all checks passed")
end

return M

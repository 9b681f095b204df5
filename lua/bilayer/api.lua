-- SPDX-License-Identifier: GPL-3.0-or-later
-- api.lua: the declarations of the Lua API, one entry per function and field: help(x) at the
-- prompt, tab completion and docs/api.md (bilayer.api_markdown(), kept current by a test) all
-- read this table. Keep it in step with the bindings: tests/scenarios/api_test.lua checks that
-- every method the bindings have is declared here.
local bilayer = ...

local function entries(list)
  local out = {}
  for _, e in ipairs(list) do out[#out + 1] = {name = e[1], kind = e[2], sig = e[3], doc = e[4]} end
  return out
end

-- Types, in the order docs/api.md shows them; `kind` is "function", "method" or "field".
bilayer.api = {
  {type = "bilayer", title = "the module", entries = entries{
    {"new", "function", "bilayer.new{dt=, box={lx, ly}, gravity=9.81, seed=1, skin=5e-4, threads=1, thread_min=1000, sort_every=10}",
     "A new, empty simulation. box may be left out when a lattice sizes it; seed is a positive integer (GSL mt19937); threads are OpenMP threads (deterministic for a given count), taken by a run only when each gets thread_min mobile particles or more (fewer: one thread, whose barriers cost nothing); every sort_every list rebuilds the particles are stored anew in the order of space (0: never), behind indices that never change."},
    {"baseline", "function", "bilayer.baseline{coverage=, gamma=, frequency=, mu=, e_n=, e_hh=, mass_ratio=, nx=, ny=, dt=, t_n=, seed=, clamp=, threads=, thread_min=, sort_every=, skin=}",
     "The paper's baseline scene with overrides (aliases: c, f, e, tn): returns sim, heavy, light, plate."},
    {"canonical_options", "function", "bilayer.canonical_options(fn, o)", "A copy of an option table with the aliases of bilayer.aliases replaced by the canonical names."},
    {"restore", "function", "bilayer.restore(path)",
     "A simulation from a checkpoint, ready to continue bit-identically (observers and a scripted motion are attached again by the caller)."},
    {"clock", "function", "bilayer.clock()", "Wall-clock seconds (monotonic), for timing runs."},
    {"observer_types", "function", "bilayer.observer_types()",
     "The observer types with their options (name, kind, default, range, doc), from their declarations."},
    {"param", "function", "param(name, default)",
     "The command-line value name=value of a scenario parameter, converted to the default's type, else the default; without a default the parameter is required (its value the text given). Declare every parameter before the first sim:run."},
    {"measure_layers", "function", "bilayer.measure_layers(sim, {species...}, {time=, transient=, interval=})",
     "Runs time seconds with a velocity observer per species (the first transient seconds unmeasured) and prints F, its error, T_g and the mean height of each."},
    {"mean_height", "function", "bilayer.mean_height(sim, species)", "Mean height of a species' centres, m."},
    {"default_output", "function", "bilayer.default_output(sim, name)",
     "The shipped scenarios' output: parameters output= (NAME.h5, none for no file) and overwrite=."},
    {"sweep", "function", "bilayer.sweep{scenario=, points= or product=, dir=, seeds=, first_seed=1, seed=\"seed\", jobs=2, args=, stem=, cost=, name=}",
     "Runs a scenario at each point (a table of name=value, or every combination of product's lists), seeds times each, as tasks on disk (manifest, output, log, summary, markers): tasks done are skipped, killed ones resume from their checkpoint; returns each task's point, status, wall time and summary. Failed tasks make the calling script fail, naming them. Under `bilayer sweep FILE --on slurm|parallel` it plans instead (docs/cluster.md)."},
    {"spawn", "function", "bilayer.spawn(args, {log=, append=, env=})", "Starts one bilayer process (its output into log, appended with append=true, env= added to its environment); bilayer.wait() reaps one."},
    {"executable", "function", "bilayer.executable()", "The path of the bilayer command that bilayer.spawn runs."},
    {"summary", "function", "bilayer.summary{name = value...}", "Adds to the summary this run leaves for its sweep (the file BILAYER_SUMMARY names, written when the scenario ends); bilayer.measure_layers adds each species' results. Returns the summary so far."},
    {"planning", "function", "bilayer.planning()", "true while `bilayer sweep` plans a study: sweeps list their tasks and run nothing, and no table or figure is written."},
    {"load_table", "function", "bilayer.load_table(path)", "The table a file written by save_table holds; nil when missing or unreadable."},
    {"write_table", "function", "bilayer.write_table(path, {{name=, values=} or {name=, text=}...}, {key = value})", "An HDF5 results table: a dataset per column under /table, string attributes on the root."},
    {"sweep_status", "function", "bilayer.sweep_status(dir, {all=})", "Prints the tasks of a sweep folder pending, running, done and failed (markers, squeue, sacct); returns the counts."},
    {"sweep_collect", "function", "bilayer.sweep_collect(dir)", "Writes DIR/results.h5, .csv, .md and the F, T_g figures: a row per point, every scalar of the summaries with the seeds combined."},
    {"save_table", "function", "bilayer.save_table(path, t)", "Writes a table that dofile reads back."},
    {"numbers", "function", "bilayer.numbers(\"0.1,0.2\")", "A comma-separated parameter as a list of numbers."},
    {"gnuplot", "function", "bilayer.gnuplot(script)", "Runs a gnuplot script (figures)."},
    {"wait", "function", "bilayer.wait()", "Waits for one process started by bilayer.spawn: its id and exit status; nil, \"interrupted\" when SIGINT or SIGTERM came meanwhile."},
    {"kill", "function", "bilayer.kill(pid, \"INT\" or \"TERM\")", "Sends SIGINT or SIGTERM to a process started by bilayer.spawn (a stopped sweep stops its running tasks so)."},
    {"gnuplot_data", "function", "bilayer.gnuplot_data(name, rows)", "An inline gnuplot data block $name from rows of numbers."},
    {"check_options", "function", "bilayer.check_options(fn, o, spec, required)",
     "Checks an option table as the engine does (unknown names, types, ranges); errors name the caller's line."},
    {"check_params", "function", "bilayer.check_params()", "An error naming any command-line parameter the scenario never declared."},
    {"params_declared", "function", "bilayer.params_declared()", "The names of the parameters declared so far."},
    {"check_measured", "function", "bilayer.check_measured(fn, species, result, span, interval)",
     "An error when a velocity observer measured nothing; says how many sample times were dropped."},
    {"raise", "function", "bilayer.raise(msg)", "Raises msg at the first line outside the library (the user's)."},
    {"protect", "function", "bilayer.protect(f, ...)", "f(...), with an error it raises moved to the user's line."},
    {"paper_options", "function", "bilayer.paper_options(defaults)", "The common parameters of the paper scenarios (time, transient, jobs, dir, figures, seed)."},
    {"paper_points", "function", "bilayer.paper_points(o, name, points, stem)", "Runs a paper sweep's points through bilayer.sweep and collects their summaries."},
    {"paper_sweep", "function", "bilayer.paper_sweep{name=, values=, point=, stem=, column=, cell=, xlabel=, title=, x=, extra=, options=}",
     "A one-parameter paper sweep in one call: the values parameter, the runs, the markdown table and the F and T_g figures."},
    {"layers_table", "function", "bilayer.layers_table(results, xname, xvalue)", "Markdown rows of F and T_g of both layers."},
    {"write_text", "function", "bilayer.write_text(path, text)", "Writes text to a file."},
    {"mkdir", "function", "bilayer.mkdir(path)", "Makes a folder and its parents."},
    {"fmt_value", "function", "bilayer.fmt_value(v, err)", "A value with its error, rounded to the error's digits."},
    {"sweep_figures", "function", "bilayer.sweep_figures(prefix, xlabel, curves, x, extra)", "F and T_g figures of a sweep against its parameter."},
    {"distributions_figure", "function", "bilayer.distributions_figure(path, curves)", "Velocity distributions of several runs in one figure."},
    {"paper", "field", "bilayer.paper", "The baseline's numbers (masses, radius, lattice, Gamma, f, t_n, e_n, mu)."},
    {"version", "field", "bilayer.version", "The program's version."},
  }},
  {type = "bilayer.sim", title = "a simulation (`sim`)", entries = entries{
    {"species", "method", "sim:species{name=, mass=, radius=}", "Adds a species and returns it."},
    {"contact", "method", "sim:contact(a, b, {e=, tn=, mu=0.5, kt_kn=2/7, clamp=false, match_dt=true} or {kn=, gamma=, kt=, mu=} or {model=\"hertz\", E=, nu=, e=, mu=0.5, clamp=false})",
     "Sets the contact law of a pair of species; b may be \"plate\"; species may be given by name; model = \"linear\" (default) or \"hertz\" (Hertz-Mindlin, docs/contact_laws.md). The linear law's match_dt = true (default) integrates it with k_n and gamma_n chosen for the step so that a collision's restitution and duration are the stated ones (docs/accuracy.md); false uses them as given."},
    {"law", "method", "sim:law(a, b [, v])", "The contact law in use: {model=, its fields (linear: kn, gamma, kt, mu, clamp, match_dt; hertz: E, nu, e, mu, clamp), tn=, e_n=}, tn and e_n those of a head-on collision at impact speed v (default 1 m/s)."},
    {"plate", "method", "sim:plate{gamma=, frequency=} or {amplitude=, frequency=} or {motion=function(t)} or {}",
     "Sets the plate's motion and returns the plate."},
    {"lattice", "method", "sim:lattice(species, {nx=, ny=, packing=0.9})",
     "A triangular layer resting on the plate; sizes the box when it is the first; returns the count placed."},
    {"scatter", "method", "sim:scatter(species, {count=} or {coverage=})",
     "Particles at random, non-overlapping, at rest, one diameter above everything else."},
    {"add", "method", "sim:add(species, {x, y, z}, {vx, vy, vz})", "Adds one particle; returns its index. The box is periodic in x and y: a position outside it is the same as its image inside (refused where that overlaps a particle), and is wrapped into the box at the first step."},
    {"particle", "method", "sim:particle(i)", "Particle i (1-based): position, velocity, spin, glued, species, index."},
    {"glue", "method", "sim:glue(i)", "Particle i moves rigidly with the plate (not integrated)."},
    {"unglue", "method", "sim:unglue(i)", "Particle i is free again."},
    {"state", "method", "sim:state([species])", "Six arrays: x, y, z, vx, vy, vz."},
    {"run", "method", "sim:run{time= or steps=, callback=, every= or interval=, thermo=, checkpoint=, progress=}",
     "Advances the simulation. callback(sim) every every= steps or interval= s (false stops); thermo= s prints a line of energies, T_g and height per species, contacts and rebuilds; checkpoint={file=, interval=60, wall=30} or false. Returns the steps of the run and the steps integrated."},
    {"observe", "method", "sim:observe(name or function, {interval=, every=, start=, species=, partner=, bins=, ...})",
     "Attaches an observer (energy, velocity, collisions, first_collision, trajectory, correlation, mixing, snapshot, height_profile, contacts, power, contact_list; bilayer.observer_types() lists their options) and returns it."},
    {"output", "method", "sim:output{file=, interval=0.01, flush=10, overwrite=false}",
     "Writes the run to an HDF5 file (H5MD): frames every interval s, results and a flush every flush s of wall time."},
    {"view", "method", "sim:view{port=8080, fps=10} -> url; sim:view(false); sim:view() -> url or nil",
     "Serves a live view on 127.0.0.1 only (port 0: a free one): particles in 3D, T_g, heights, Gamma, updated while sim:run goes on (docs/view.md); view-only."},
    {"energy", "method", "sim:energy([species])", "Kinetic, rotational, potential and elastic energy now, J."},
    {"contacts", "method", "sim:contacts()",
     "The contacts now, a list (pairs, then plate contacts, in the storage order: which of a pair is i may change with a sort) of {i=, j= (nil for the plate), plate=, overlap= (m), fn= (normal force, N, repulsive > 0), normal= (unit, from i to j; the plate: -z), ft= (tangential force on i), force= (on i: ft - fn normal), dashpot=, friction=, injected= (W)}, re-evaluated from the last force evaluation (the edge impulse of a contact's first or last step left out; docs/contacts.md)."},
    {"power", "method", "sim:power()",
     "Powers now, W: {injected= (by the plate and the particles glued to it), dashpot=, friction=, dissipated=, plate_force= {x, y, z} (N, on the mobile particles), contacts=, plate_contacts=, types= {[\"a-b\"] = {dashpot=, friction=, normal_force=, count=}} (b may be plate)}."},
    {"coordination", "method", "sim:coordination()", "Particle contacts per mobile particle, by species name (the plate not counted, a glued partner counted)."},
    {"checkpoint", "method", "sim:checkpoint(path)", "Writes the full state, observers included, to an HDF5 checkpoint."},
    {"restore", "method", "sim:restore(path)", "Loads a checkpoint into a simulation built the same way."},
    {"guards", "method", "sim:guards{overlap=0.5, speed=10, height=1, action=\"stop\", checkpoint=}",
     "Sets the physical guards checked every 64 steps; returns the settings and warnings."},
    {"stats", "method", "sim:stats()", "List rebuilds, pair checks, listed pairs, sorts of the storage order, and threaded_steps: the steps run by more than one thread (a run takes one where each would get fewer than thread_min mobile particles)."},
    {"get_species", "method", "sim:get_species(name)", "The species of that name."},
    {"all_species", "method", "sim:all_species()", "Every species, in the order they were made."},
    {"close", "method", "sim:close()", "Ends the output and frees the simulation."},
    {"time", "field", "sim.time", "Simulated time, s."},
    {"step", "field", "sim.step", "Steps since the start."},
    {"dt", "field", "sim.dt", "The time step, s."},
    {"n", "field", "sim.n", "Number of particles."},
    {"box", "field", "sim.box", "{lx, ly}, m (periodic in x and y)."},
    {"skin", "field", "sim.skin", "Verlet-list skin, m."},
    {"threads", "field", "sim.threads", "OpenMP threads of the run."},
    {"thread_min", "field", "sim.thread_min", "Mobile particles per thread below which a run takes one thread (bilayer.new's thread_min=, default 1000; 0: always every thread)."},
    {"sort_every", "field", "sim.sort_every", "List rebuilds between sorts of the particles' storage by cell (bilayer.new's sort_every=, default 10; 0: never). Indices never change; a sort changes the order of the force sums."},
    {"threads_used", "field", "sim.threads_used", "The threads a run started now takes: sim.threads, or 1 where each would get fewer than thread_min mobile particles."},
    {"plate_object", "field", "sim.plate_object", "The plate."},
  }},
  {type = "bilayer.species", title = "a species", entries = entries{
    {"name", "field", "s.name", "Its name."},
    {"mass", "field", "s.mass", "Mass, kg."},
    {"radius", "field", "s.radius", "Radius, m."},
    {"index", "field", "s.index", "Its index (1-based, in order of creation)."},
    {"count", "method", "s:count()", "How many particles it has."},
    {"glue", "method", "s:glue()", "Glues every particle of the species to the plate."},
    {"unglue", "method", "s:unglue()", "Frees them again."},
  }},
  {type = "bilayer.plate", title = "the plate", entries = entries{
    {"gamma", "field", "plate.gamma", "Target Gamma = A (2 pi f)^2 / g (settable: ramps over ramp_time)."},
    {"frequency", "field", "plate.frequency", "Target frequency, Hz (settable, keeps Gamma)."},
    {"amplitude", "field", "plate.amplitude", "Target amplitude, m (settable)."},
    {"gamma_now", "field", "plate.gamma_now", "Gamma now (during a ramp)."},
    {"frequency_now", "field", "plate.frequency_now", "Frequency now, Hz."},
    {"height", "field", "plate.height", "Plate height now, m."},
    {"velocity", "field", "plate.velocity", "Plate velocity now, m/s."},
    {"phase", "field", "plate.phase", "Accumulated phase, rad."},
    {"ramp_time", "field", "plate.ramp_time", "Seconds over which a change of gamma, frequency or amplitude acts (default one period)."},
    {"motion", "field", "plate.motion", "A function(t) returning z (and v): a scripted plate (write only)."},
    {"force", "field", "plate.force", "{fx, fy, fz}, N: the force the plate and the particles glued to it exert on the mobile particles now."},
    {"power", "field", "plate.power", "W: the power they inject now (sim:power().injected)."},
    {"ramp", "method", "plate:ramp{gamma=, frequency=, time=}", "Ramps to new values over time seconds."},
  }},
  {type = "bilayer.particle", title = "a particle (`sim:particle(i)`)", entries = entries{
    {"position", "field", "p.position", "{x, y, z}, m (settable)."},
    {"velocity", "field", "p.velocity", "{vx, vy, vz}, m/s (settable)."},
    {"spin", "field", "p.spin", "{wx, wy, wz}, rad/s (settable)."},
    {"x", "field", "p.x", "Also y, z, vx, vy, vz, wx, wy, wz as numbers."},
    {"species", "field", "p.species", "Its species."},
    {"glued", "field", "p.glued", "Whether it rides the plate (settable)."},
    {"index", "field", "p.index", "Its index (1-based, stable)."},
    {"force", "field", "p.force", "{fx, fy, fz}, N: the force at the last force evaluation, gravity included (nil when glued)."},
    {"torque", "field", "p.torque", "{tx, ty, tz}, N m: the torque at the last force evaluation (nil when glued)."},
  }},
  {type = "bilayer.observer", title = "an observer (`sim:observe`)", entries = entries{
    {"result", "method", "obs:result()", "Its arrays and numbers as a table (attributes: the conventions in words)."},
    {"name", "field", "obs.name", "Its type."},
  }},
}

--- The declarations of one type ("bilayer.sim", ...), or nil.
function bilayer.api_type(name)
  for _, t in ipairs(bilayer.api) do if t.type == name then return t end end
end

--- docs/api.md, made from the declarations.
function bilayer.api_markdown()
  local out = {"# The Lua API", "",
               "Made from `lua/bilayer/api.lua` (the same declarations `help()` prints at the " ..
               "prompt); regenerate with `bilayer scenario tests/scenarios/api_test.lua write=true`.", ""}
  for _, t in ipairs(bilayer.api) do
    out[#out + 1] = "## " .. t.title
    out[#out + 1] = ""
    for _, e in ipairs(t.entries) do
      out[#out + 1] = string.format("- **`%s`** (%s): %s", e.sig, e.kind, e.doc)
    end
    out[#out + 1] = ""
  end
  out[#out + 1] = "## Observers (`sim:observe(name, options)`)"
  out[#out + 1] = ""
  out[#out + 1] = "Every observer takes `interval=` (s), `every=` (steps) and `start=` (s); its own options:"
  out[#out + 1] = ""
  out[#out + 1] = "| observer | what it records | options (default, range) |"
  out[#out + 1] = "| --- | --- | --- |"
  for _, t in ipairs(bilayer.observer_types()) do
    local opts = {}
    for _, o in ipairs(t.options) do
      local range = (o.kind == "number" or o.kind == "integer")
                    and string.format(" (%g, [%g, %g])", o.default, o.min, o.max) or ""
      opts[#opts + 1] = string.format("`%s` %s%s: %s", o.name, o.kind, range, o.doc)
    end
    out[#out + 1] = string.format("| `%s` | %s | %s |", t.name, t.doc, table.concat(opts, "; "))
  end
  out[#out + 1] = ""
  return table.concat(out, "\n")
end

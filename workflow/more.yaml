# Ensembles defined and not run to the end (yet) here (this machine's CPU
# time did not reach them; docs/reproduction.md says what each would test). Run them with
#
#   nice -n 19 snakemake --configfile workflow/more.yaml --cores 2
#
# (`--configfile` takes several files: put it before the other options or
# the targets). Their tables and plots go to docs/ensembles/ like the
# others'; this file's ensembles are the targets instead of config.yaml's,
# whose ensembles stay known as starts (as config.yaml's multilamellar_shear
# starts from its relax_60_b2_400; here striated_shear starts from this
# file's relax_60_b0_400), and nothing is spliced into docs/reproduction.md
# until they are moved to config.yaml. Keys as in config.yaml.
ensembles:
  relax_60_b0_400:
    description: >-
      scenes/relax_60_b0.toml at full length (2000 steps, 400 ns) from 8
      random boxes (seeds 1-8), the accuracy knob at 1e-2 with refinement
      (N from 16 up as gaps close, GMRES 1e-6): the equilibrium `F` per
      particle, and the start of the striated structure in flow. At the
      paper's N = 16 (session 7) seed 2 stopped at step 516 (103 ns) with a
      reported overlap (the striated gaps are under-resolved at N = 16); the
      other seven reached 400 ns. So seed 1 is not scenes/relax_60_b0.toml's
      run (its numerics differ).
    template: workflow/templates/relax_box.toml
    fixed: {count: 60, width: 30.0, steps: 2000, numerics: "tolerance = 0.01\nrefine = true"}
    vary: {b: [0.0]}
    seeds: [1, 2, 3, 4, 5, 6, 7, 8]
    quantities: [F_per_particle_kBT_per_nm, S2_local, S2, E, area_fraction, closest_gap_min]
    series: [F, S2_local]
    times: [100, 200]
    paper: {F_per_particle_kBT_per_nm: 1.4}
    single_seed: 1
    runtime: 60
  striated_shear:
    description: >-
      The striated structures of relax_60_b0_400 in shear at the rates of
      Table I for 100 ns, as scenes/striated_shear_*.toml (the accuracy knob
      at 1e-2 with a design gap of 0.02 nm, which resolves the stria's gaps
      down to 0.02 nm: N = 76 from creation on); mu_asm fitted over windows
      of the run.
    template: workflow/templates/shear_checkpoint.toml
    start: relax_60_b0_400
    fixed: {t_end: 100.0, numerics: "tolerance = 1e-2\ndesign_gap = 0.02"}
    vary: {rate: [0.1, 0.125, 0.15]}
    seeds: [1, 2, 3, 4, 5, 6, 7, 8]
    single_seed: 1
    quantities: [mu_asm, F_per_particle_kBT_per_nm, S2_local, E, area_fraction, closest_gap_min, predicted_error_max]
    series: [F, S2_local, E]
    windows: [[0, 100], [0, 50], [50, 100], [20, 100]]
    paper: {mu_asm: {rate0.1: 2500, rate0.125: 1400, rate0.15: 60}}
    runtime: 240

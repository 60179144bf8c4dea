# The ensembles of the sweep workflow (Snakefile). Each:
#   template     a scene file with ${key} placeholders (templates/)
#   fixed        values of the template's placeholders, the same for every member
#   vary         lists of values; the parameter points are their product
#   seeds        seeds of the random box, one member per point and seed
#   quantities   summary.json keys tabulated (docs/scenes.md)
#   series       series.csv columns tabulated at each of `times` (ns) and plotted
#   paper        the paper's values, by quantity (plotted, and checked against our spread)
#   single_seed  a seed whose own value the tables give beside the statistics (the single run)
#   runtime      minutes per member asked of Slurm (default 60); mem_mb (default 1000)
runner: target/release/examples/scene
runs: out/ensembles
report: docs/ensembles
document: docs/reproduction.md
ensembles:
  relax_60_b1:
    description: >-
      60 amphiphilic particles (b = 1) relaxing from 8 random boxes (30 x 30 nm,
      seeds 1-8), 500 steps of 0.2 ns (100 ns): scenes/relax_60_b1.toml cut at
      100 ns, at 8 initial configurations (seed 1 is its first 500 steps).
    template: workflow/templates/relax_box.toml
    fixed: {count: 60, width: 30.0, steps: 500}
    vary: {b: [1.0]}
    seeds: [1, 2, 3, 4, 5, 6, 7, 8]
    quantities: [F_per_particle_kBT_per_nm, S2_local, S2, E, area_fraction, closest_gap_min]
    series: [F, S2_local]
    times: [20, 60]
    paper: {F_per_particle_kBT_per_nm: 0.55}
    single_seed: 1
    runtime: 30
  relax_60_b2:
    description: >-
      60 biased hydrophobic particles (b = 2) relaxing from 8 random boxes
      (30 x 30 nm, seeds 1-8), 500 steps of 0.2 ns (100 ns): scenes/relax_60_b2.toml
      cut at 100 ns, at 8 initial configurations (seed 1 is its first 500 steps).
    template: workflow/templates/relax_box.toml
    fixed: {count: 60, width: 30.0, steps: 500}
    vary: {b: [2.0]}
    seeds: [1, 2, 3, 4, 5, 6, 7, 8]
    quantities: [F_per_particle_kBT_per_nm, S2_local, S2, E, area_fraction, closest_gap_min]
    series: [F, S2_local]
    times: [20, 60]
    paper: {F_per_particle_kBT_per_nm: 0.26}
    single_seed: 1
    runtime: 30

# The ensembles of the sweep workflow (Snakefile). Each:
#   template     a scene file with ${key} placeholders (templates/)
#   fixed        values of the template's placeholders, the same for every member
#   vary         lists of values; the parameter points are their product
#   seeds        seeds of the random box, one member per point and seed
#   quantities   summary.json keys tabulated (docs/scenes.md)
#   series       series.csv columns tabulated at each of `times` (ns) and plotted
#   paper        the paper's values, by quantity (plotted, and checked against our spread)
#   rupture      true for a vesicle: pore, ruptured, t_rupture (scripts/rupture.py)
#   shape        true for a vesicle: a2, a4, psi4, roundness (scripts/shape.py)
#   single_seed  a seed whose own value the tables give beside the statistics (the single run)
#   runtime      minutes per member asked of Slurm (default 60); mem_mb (default 1000)
runner: target/release/examples/scene
runs: out/ensembles
report: docs/ensembles
document: docs/reproduction.md
# The summary table of docs/reproduction.md (rule summary): one line per
# result, from the ensembles' tables (scripts/summary_table.py).
summary:
  - {line: "equilibrium `F` per particle, b = 1, at 400 ns (kBT/nm)", ensemble: relax_60_b1_400, point: b1.0,
     quantity: F_per_particle_kBT_per_nm, paper: "about 0.55 (equilibrium)"}
  - {line: "equilibrium `F` per particle, b = 2, at 400 ns (kBT/nm)", ensemble: relax_60_b2_400, point: b2.0,
     quantity: F_per_particle_kBT_per_nm, paper: "about 0.26 (equilibrium)"}
  - {line: "vesicle baseline `F` after 20 ns of relaxation (kBT/nm)", ensemble: vesicle_relax_20, point: base,
     quantity: F_kBT_per_nm, paper: "about 30"}
  - {line: "vesicle in shear 0.05 1/ns: fraction ruptured by 160 ns", ensemble: vesicle_shear, point: rate0.05,
     quantity: ruptured, paper: "0 (intact)"}
  - {line: "vesicle in shear 0.058 1/ns: fraction ruptured", ensemble: vesicle_shear, point: rate0.058,
     quantity: ruptured, paper: "— (not run; critical rate in 0.05–0.066)"}
  - {line: "vesicle in shear 0.066 1/ns: fraction ruptured", ensemble: vesicle_shear, point: rate0.066,
     quantity: ruptured, paper: "1 (ruptures)"}
  - {line: "vesicle in shear 0.075 1/ns: fraction ruptured", ensemble: vesicle_shear, point: rate0.075,
     quantity: ruptured, paper: "1 (ruptures)"}
  - {line: "vesicle in shear 0.066 1/ns: `F` at 160 ns (kBT/nm)", ensemble: vesicle_shear, point: rate0.066,
     quantity: F_kBT_per_nm, paper: "about 32 after the rupture"}
  - {line: "vesicle in shear 0.066 1/ns: `S2~` at 160 ns", ensemble: vesicle_shear, point: rate0.066,
     quantity: S2_local, paper: "about 0.7 after the rupture (0.9 at peaks)"}
  - {line: "exact ring (no jitter) in shear 0.066 1/ns: ruptured", ensemble: vesicle_shear_ring, point: rate0.066,
     quantity: ruptured, paper: "1 (ruptures)"}
  - {line: "vesicle perturbed by 0.01 nm (not 0.1) in shear 0.066 1/ns: fraction ruptured", ensemble: vesicle_shear_j001,
     point: rate0.066, quantity: ruptured, paper: "1 (ruptures)"}
  - {line: "vesicle relaxed 100 ns (not 20) in shear 0.066 1/ns: fraction ruptured", ensemble: vesicle_shear_relax100,
     point: rate0.066, quantity: ruptured, paper: "1 (ruptures)"}
  - {line: "vesicle in Taylor–Green 0.15 nm/ns: fraction ruptured by 200 ns", ensemble: vesicle_tg,
     point: amplitude0.15, quantity: ruptured, paper: "0 (intact)"}
  - {line: "vesicle in Taylor–Green 0.2 nm/ns: fraction ruptured by 200 ns", ensemble: vesicle_tg,
     point: amplitude0.2, quantity: ruptured, paper: "1 (disintegrates)"}
  - {line: "vesicle in Taylor–Green 0.25 nm/ns: fraction ruptured by 200 ns", ensemble: vesicle_tg,
     point: amplitude0.25, quantity: ruptured, paper: "— (not run; disintegrates at 0.2)"}
  - {line: "vesicle on a stagnation point in Taylor–Green 0.15 nm/ns: fraction ruptured by 200 ns",
     ensemble: vesicle_tg_saddle, point: amplitude0.15, quantity: ruptured, paper: "0 (intact; placement not given)"}
  - {line: "vesicle on a stagnation point in Taylor–Green 0.2 nm/ns: fraction ruptured by 200 ns",
     ensemble: vesicle_tg_saddle, point: amplitude0.2, quantity: ruptured, paper: "1 (disintegrates; placement not given)"}
  - {line: "vesicle at l = 4, V0 = 0.1 nm/ns: the outline's fourth mode `a4` at 1 us (0.215 for a square)",
     ensemble: vesicle_tg_l4, point: amplitude0.1, quantity: a4, paper: "a rhomboid (no number)"}
  - {line: "vesicle on a stagnation point in Taylor–Green 0.2 nm/ns: `F` at 200 ns (kBT/nm)",
     ensemble: vesicle_tg_saddle, point: amplitude0.2, quantity: F_kBT_per_nm, paper: "a jump (no number)"}
  - {line: "vesicle built of 52 particles (not 60) in shear 0.058 1/ns: fraction ruptured", ensemble: vesicle_shear_n52,
     point: rate0.058, quantity: ruptured, paper: "— (critical rate in 0.05–0.066)"}
  - {line: "vesicle built of 52 particles (not 60) in shear 0.066 1/ns: fraction ruptured", ensemble: vesicle_shear_n52,
     point: rate0.066, quantity: ruptured, paper: "1 (ruptures)"}
  - {line: "vesicle built of 68 particles (not 60) in shear 0.058 1/ns: fraction ruptured", ensemble: vesicle_shear_n68,
     point: rate0.058, quantity: ruptured, paper: "— (critical rate in 0.05–0.066)"}
  - {line: "vesicle built of 68 particles (not 60) in shear 0.066 1/ns: fraction ruptured", ensemble: vesicle_shear_n68,
     point: rate0.066, quantity: ruptured, paper: "1 (ruptures)"}
  - {line: "vesicle built with gaps of 0.3 nm (not 0.5) in shear 0.058 1/ns: fraction ruptured", ensemble: vesicle_shear_gap03,
     point: rate0.058, quantity: ruptured, paper: "— (critical rate in 0.05–0.066)"}
  - {line: "vesicle built with gaps of 0.3 nm (not 0.5) in shear 0.066 1/ns: fraction ruptured", ensemble: vesicle_shear_gap03,
     point: rate0.066, quantity: ruptured, paper: "1 (ruptures)"}
  - {line: "vesicle built with gaps of 0.7 nm (not 0.5) in shear 0.058 1/ns: fraction ruptured", ensemble: vesicle_shear_gap07,
     point: rate0.058, quantity: ruptured, paper: "— (critical rate in 0.05–0.066)"}
  - {line: "vesicle built with gaps of 0.7 nm (not 0.5) in shear 0.066 1/ns: fraction ruptured", ensemble: vesicle_shear_gap07,
     point: rate0.066, quantity: ruptured, paper: "1 (ruptures)"}
  - {line: "multilamellar in shear 0.05 1/ns: `mu_asm`, strain fitted over 0-600 ns (mPa s)", ensemble: multilamellar_shear,
     point: rate0.05, quantity: mu_asm, paper: "401"}
  - {line: "multilamellar in shear 0.1 1/ns: `mu_asm`, 0-600 ns (mPa s)", ensemble: multilamellar_shear,
     point: rate0.1, quantity: mu_asm, paper: "66"}
  - {line: "multilamellar in shear 0.15 1/ns: `mu_asm`, 0-600 ns (mPa s)", ensemble: multilamellar_shear,
     point: rate0.15, quantity: mu_asm, paper: "42"}
  - {line: "multilamellar in shear 0.05 1/ns: `mu_asm`, strain fitted over 0-100 ns (mPa s)", ensemble: multilamellar_shear,
     point: rate0.05, quantity: "mu_asm[0-100]", paper: "401 (its window not stated)"}
  - {line: "multilamellar in shear 0.15 1/ns: `mu_asm`, 0-100 ns (mPa s)", ensemble: multilamellar_shear,
     point: rate0.15, quantity: "mu_asm[0-100]", paper: "42 (its window not stated)"}
ensembles:
  relax_60_b1:
    description: >-
      60 amphiphilic particles (b = 1) relaxing from 8 random boxes (30 x 30 nm,
      seeds 1-8), 500 steps of 0.2 ns (100 ns): scenes/relax_60_b1.toml cut at
      100 ns, at 8 initial configurations (seed 1 is its first 500 steps).
    template: workflow/templates/relax_box.toml
    fixed: {count: 60, width: 30.0, steps: 500, numerics: ""}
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
    fixed: {count: 60, width: 30.0, steps: 500, numerics: ""}
    vary: {b: [2.0]}
    seeds: [1, 2, 3, 4, 5, 6, 7, 8]
    quantities: [F_per_particle_kBT_per_nm, S2_local, S2, E, area_fraction, closest_gap_min]
    series: [F, S2_local]
    times: [20, 60]
    paper: {F_per_particle_kBT_per_nm: 0.26}
    single_seed: 1
    runtime: 30
  vesicle_relax_20:
    description: >-
      The vesicle of scenes/vesicle_relax.toml (60 particles, gap 0.5 nm),
      its particles perturbed by a seeded jitter of 0.1 nm (seeds 1-8),
      relaxed for 100 steps (20 ns, as the single shear runs' start), with the
      accuracy knob at 1e-2 (N = 16, a looser GMRES tolerance).
    template: workflow/templates/vesicle_relax.toml
    fixed: {count: 60, gap: 0.5, center: "[0.0, 0.0]", jitter: 0.1, steps: 100, numerics: "tolerance = 0.01"}
    seeds: [1, 2, 3, 4, 5, 6, 7, 8]
    quantities: [F_kBT_per_nm, S2_local, closest_gap_min, predicted_error_max]
    series: [F, S2_local]
    times: [0, 20]
    free_energy: total
    paper: {F_kBT_per_nm: 30.0}
    runtime: 10
  vesicle_shear:
    description: >-
      Each member of vesicle_relax_20 (the same seed) in shear at 0.05, 0.058,
      0.066 and 0.075 1/ns for 160 ns (scenes/vesicle_shear_*.toml), the
      accuracy knob at 1e-2.
    template: workflow/templates/vesicle_shear.toml
    start: vesicle_relax_20
    fixed: {t_end: 160.0, numerics: "tolerance = 0.01"}
    vary: {rate: [0.05, 0.058, 0.066, 0.075]}
    seeds: [1, 2, 3, 4, 5, 6, 7, 8]
    quantities: [F_kBT_per_nm, S2_local, E, closest_gap_min, predicted_error_max]
    series: [F, S2_local]
    times: [20, 100]
    free_energy: total
    rupture: true
    # the paper (Figure Ves_shear): intact at 0.05 (S2~ about 1), ruptured at
    # 0.066 and 0.075, F from 30 to about 32 kBT/nm, S2~ about 0.7 after
    paper:
      ruptured: {rate0.05: 0, rate0.066: 1, rate0.075: 1}
      F_kBT_per_nm: {rate0.05: 30.0, rate0.066: 32.0, rate0.075: 32.0}
      S2_local: {rate0.05: 1.0, rate0.066: 0.7, rate0.075: 0.7}
    runtime: 30
  vesicle_tg:
    description: >-
      Each member of vesicle_relax_20 (the same seed) in Taylor-Green flow
      (l = 2 nm) at V0 = 0.15, 0.2 and 0.25 nm/ns (the paper: intact at 0.15,
      disintegrates at 0.2), centred on a vortex as
      scenes/vesicle_tg_0.2.toml, for 200 ns (the paper's pictures are at
      0.2 us), the accuracy knob at 1e-2. The single runs started from a
      100 ns relaxation and ran 600 ns; this machine's time allowed neither.
    template: workflow/templates/vesicle_tg.toml
    start: vesicle_relax_20
    fixed: {t_end: 200.0, length: 2.0, recenter: "true", numerics: "tolerance = 0.01"}
    vary: {amplitude: [0.15, 0.2, 0.25]}
    seeds: [1, 2, 3, 4, 5, 6, 7, 8]
    quantities: [F_kBT_per_nm, S2_local, E, closest_gap_min, predicted_error_max]
    series: [F, S2_local]
    times: [100, 200]
    free_energy: total
    rupture: true
    shape: true
    paper: {ruptured: {amplitude0.15: 0, amplitude0.2: 1}}
    runtime: 40
  vesicle_relax_20_ring:
    description: >-
      The exact ring (jitter 0) relaxed for 20 ns with the accuracy knob at
      1e-2: the numerics of vesicle_relax_20 without its perturbation.
    template: workflow/templates/vesicle_relax.toml
    fixed: {count: 60, gap: 0.5, center: "[0.0, 0.0]", jitter: 0.0, steps: 100, numerics: "tolerance = 0.01"}
    seeds: [1]
    quantities: [F_kBT_per_nm, S2_local, closest_gap_min, predicted_error_max]
    series: [F, S2_local]
    free_energy: total
    runtime: 10
  vesicle_relax_20_ring_n16:
    description: >-
      The exact ring relaxed for 20 ns at the paper's N = 16 and GMRES 1e-13:
      the start of the single shear runs (scenes/vesicle_relax.toml --steps 100).
    template: workflow/templates/vesicle_relax.toml
    fixed: {count: 60, gap: 0.5, center: "[0.0, 0.0]", jitter: 0.0, steps: 100, numerics: "points = 16"}
    seeds: [1]
    quantities: [F_kBT_per_nm, S2_local, closest_gap_min, predicted_error_max]
    series: [F, S2_local]
    free_energy: total
    runtime: 10
  vesicle_shear_ring:
    description: >-
      The exact ring of vesicle_relax_20_ring in shear at 0.066 1/ns for 160 ns,
      the accuracy knob at 1e-2: vesicle_shear without the perturbation.
    template: workflow/templates/vesicle_shear.toml
    start: vesicle_relax_20_ring
    fixed: {t_end: 160.0, numerics: "tolerance = 0.01"}
    vary: {rate: [0.066]}
    seeds: [1]
    quantities: [F_kBT_per_nm, S2_local, E, closest_gap_min, predicted_error_max]
    series: [F, S2_local]
    free_energy: total
    rupture: true
    paper: {ruptured: {rate0.066: 1}}
    runtime: 30
  vesicle_shear_ring_n16:
    description: >-
      The exact ring of vesicle_relax_20_ring_n16 in shear at 0.066 1/ns for
      160 ns at N = 16 and GMRES 1e-13: scenes/vesicle_shear_0.066.toml.
    template: workflow/templates/vesicle_shear.toml
    start: vesicle_relax_20_ring_n16
    fixed: {t_end: 160.0, numerics: "points = 16"}
    vary: {rate: [0.066]}
    seeds: [1]
    quantities: [F_kBT_per_nm, S2_local, E, closest_gap_min, predicted_error_max]
    series: [F, S2_local]
    free_energy: total
    rupture: true
    runtime: 30
  vesicle_shear_tol1e3:
    description: >-
      Member 1 of vesicle_shear at 0.058 1/ns again with the accuracy knob at
      1e-3 (design gap 0.3 nm, below the closest gap the shear reaches): is
      its rupture resolved?
    template: workflow/templates/vesicle_shear.toml
    start: vesicle_relax_20
    fixed: {t_end: 160.0, numerics: "tolerance = 0.001\ndesign_gap = 0.3"}
    vary: {rate: [0.058]}
    seeds: [1]
    quantities: [F_kBT_per_nm, S2_local, E, closest_gap_min, predicted_error_max]
    series: [F, S2_local]
    free_energy: total
    rupture: true
    runtime: 60
  vesicle_relax_100:
    description: >-
      As vesicle_relax_20, relaxed for 500 steps (100 ns, as the single
      Taylor-Green runs' start and scenes/vesicle_relax.toml).
    template: workflow/templates/vesicle_relax.toml
    fixed: {count: 60, gap: 0.5, center: "[0.0, 0.0]", jitter: 0.1, steps: 500, numerics: "tolerance = 0.01"}
    seeds: [1, 2, 3, 4, 5, 6, 7, 8]
    quantities: [F_kBT_per_nm, S2_local, closest_gap_min, predicted_error_max]
    series: [F, S2_local]
    times: [0, 20, 100]
    free_energy: total
    paper: {F_kBT_per_nm: 30.0}
    runtime: 20
  relax_60_b1_400:
    description: >-
      scenes/relax_60_b1.toml at full length (2000 steps, 400 ns) from 8
      random boxes (seeds 1-8; seed 1 is that very run): the equilibrium `F`
      per particle, and the start of the multi-domain bilayer in flow.
    template: workflow/templates/relax_box.toml
    fixed: {count: 60, width: 30.0, steps: 2000, numerics: ""}
    vary: {b: [1.0]}
    seeds: [1, 2, 3, 4, 5, 6, 7, 8]
    quantities: [F_per_particle_kBT_per_nm, S2_local, S2, E, area_fraction, closest_gap_min]
    series: [F, S2_local]
    times: [100, 200]
    paper: {F_per_particle_kBT_per_nm: 0.55}
    single_seed: 1
    runtime: 60
  relax_60_b2_400:
    description: >-
      scenes/relax_60_b2.toml at full length (2000 steps, 400 ns) from 8
      random boxes (seeds 1-8; seed 1 is that very run): the equilibrium `F`
      per particle, and the start of the multilamellar structure in flow.
    template: workflow/templates/relax_box.toml
    fixed: {count: 60, width: 30.0, steps: 2000, numerics: ""}
    vary: {b: [2.0]}
    seeds: [1, 2, 3, 4, 5, 6, 7, 8]
    quantities: [F_per_particle_kBT_per_nm, S2_local, S2, E, area_fraction, closest_gap_min]
    series: [F, S2_local]
    times: [100, 200]
    paper: {F_per_particle_kBT_per_nm: 0.26}
    single_seed: 1
    runtime: 60
  vesicle_relax_20_j001:
    description: >-
      As vesicle_relax_20 with a jitter ten times smaller (0.01 nm).
    template: workflow/templates/vesicle_relax.toml
    fixed: {count: 60, gap: 0.5, center: "[0.0, 0.0]", jitter: 0.01, steps: 100, numerics: "tolerance = 0.01"}
    seeds: [1, 2, 3, 4, 5, 6, 7, 8]
    quantities: [F_kBT_per_nm, S2_local, closest_gap_min, predicted_error_max]
    series: [F, S2_local]
    free_energy: total
    runtime: 10
  vesicle_shear_j001:
    description: >-
      The vesicles of vesicle_relax_20_j001 (jitter 0.01 nm) in shear at 0.066
      1/ns for 160 ns: does the rupture need the 0.1 nm perturbation?
    template: workflow/templates/vesicle_shear.toml
    start: vesicle_relax_20_j001
    fixed: {t_end: 160.0, numerics: "tolerance = 0.01"}
    vary: {rate: [0.066]}
    seeds: [1, 2, 3, 4, 5, 6, 7, 8]
    quantities: [F_kBT_per_nm, S2_local, E, closest_gap_min, predicted_error_max]
    series: [F, S2_local]
    free_energy: total
    rupture: true
    paper: {ruptured: {rate0.066: 1}}
    runtime: 30
  vesicle_shear_relax100:
    description: >-
      The vesicles of vesicle_relax_100 (relaxed 100 ns instead of 20) in
      shear at 0.066 1/ns for 160 ns: the relaxation length's effect, paired
      by seed with vesicle_shear.
    template: workflow/templates/vesicle_shear.toml
    start: vesicle_relax_100
    fixed: {t_end: 160.0, numerics: "tolerance = 0.01"}
    vary: {rate: [0.066]}
    seeds: [1, 2, 3, 4, 5, 6, 7, 8]
    quantities: [F_kBT_per_nm, S2_local, E, closest_gap_min, predicted_error_max]
    series: [F, S2_local]
    free_energy: total
    rupture: true
    paper: {ruptured: {rate0.066: 1}}
    runtime: 30
  vesicle_relax_20_saddle2:
    description: >-
      As vesicle_relax_20, the vesicle built around (pi l / 2, pi l / 2) for
      l = 2 nm, a stagnation point between four Taylor-Green cells, instead
      of the origin.
    template: workflow/templates/vesicle_relax.toml
    fixed: {count: 60, gap: 0.5, center: "[3.141592653589793, 3.141592653589793]", jitter: 0.1, steps: 100, numerics: "tolerance = 0.01"}
    seeds: [1, 2, 3, 4, 5, 6, 7, 8]
    quantities: [F_kBT_per_nm, S2_local, closest_gap_min, predicted_error_max]
    series: [F, S2_local]
    free_energy: total
    runtime: 10
  vesicle_tg_saddle:
    description: >-
      The vesicles of vesicle_relax_20_saddle2 in Taylor-Green flow (l = 2 nm)
      at V0 = 0.15 and 0.2 nm/ns for 200 ns, left on the stagnation point between four
      cells (recenter false): vesicle_tg's members placed otherwise, paired
      by seed.
    template: workflow/templates/vesicle_tg.toml
    start: vesicle_relax_20_saddle2
    fixed: {t_end: 200.0, length: 2.0, recenter: "false", numerics: "tolerance = 0.01"}
    vary: {amplitude: [0.15, 0.2]}
    seeds: [1, 2, 3, 4, 5, 6, 7, 8]
    quantities: [F_kBT_per_nm, S2_local, E, closest_gap_min, predicted_error_max]
    series: [F, S2_local]
    times: [100, 200]
    free_energy: total
    rupture: true
    shape: true
    paper: {ruptured: {amplitude0.15: 0, amplitude0.2: 1}}
    runtime: 40
  vesicle_tg_l4:
    description: >-
      The vesicles of vesicle_relax_100 in Taylor-Green flow at V0 = 0.1 nm/ns
      with the cell size l = 4 nm for 1 us, centred on a vortex as
      scenes/vesicle_tg_l4.toml (the accuracy knob at 1e-2): the paper's
      rhomboid (Figure BTG_Scale(d)) against our single run's rounded shape,
      measured by the outline's fourth Fourier mode (workflow/scripts/shape.py).
    template: workflow/templates/vesicle_tg.toml
    start: vesicle_relax_100
    fixed: {t_end: 1000.0, length: 4.0, recenter: "true", numerics: "tolerance = 0.01"}
    vary: {amplitude: [0.1]}
    seeds: [1, 2, 3, 4, 5, 6, 7, 8]
    quantities: [F_kBT_per_nm, S2_local, E, closest_gap_min, predicted_error_max]
    series: [F, S2_local]
    times: [200, 600]
    free_energy: total
    rupture: true
    shape: true
    runtime: 200
  multilamellar_shear:
    description: >-
      The relaxed multilamellar structure of relax_60_b2_400 in shear at the
      rates of Table I for 600 ns, as scenes/multilamellar_shear_*.toml (seed
      1: those very runs); mu_asm with the strain's slope fitted over windows
      of the run, at 8 starts (relax_60_b2_400). Run in issue 15's sessions
      10 and 11 (about 72 000 steps).
    template: workflow/templates/shear_checkpoint.toml
    start: relax_60_b2_400
    fixed: {t_end: 600.0, numerics: ""}
    vary: {rate: [0.05, 0.1, 0.15]}
    seeds: [1, 2, 3, 4, 5, 6, 7, 8]
    single_seed: 1
    quantities: [mu_asm, F_per_particle_kBT_per_nm, S2_local, E, area_fraction]
    series: [F, S2_local, E]
    windows: [[0, 600], [0, 100], [100, 600], [300, 600], [0, 300], [100, 200], [200, 300], [300, 400], [400, 500], [500, 600]]
    paper: {mu_asm: {rate0.05: 401, rate0.1: 66, rate0.15: 42}}
    runtime: 120
  # The vesicle's construction (issue 15): the paper gives neither the
  # count nor the gap of its vesicle, and ours (60 particles, 0.5 nm, a 20 ns
  # relaxation) is a guess. Four constructions each relaxed from 8 seeded
  # perturbations (as vesicle_relax_20) and sheared at our marginal rate
  # 0.058 (5 of 8 of vesicle_shear rupture) and at the paper's 0.066 (7 of
  # 8): does the rupture threshold move with the construction? Run in
  # issue 15's eleventh session.
  vesicle_relax_20_n52: &construction_relax
    description: >-
      vesicle_relax_20 built of 52 particles (gap 0.5 nm): a smaller,
      more curved ring.
    template: workflow/templates/vesicle_relax.toml
    fixed: {count: 52, gap: 0.5, center: "[0.0, 0.0]", jitter: 0.1, steps: 100, numerics: "tolerance = 0.01"}
    seeds: [1, 2, 3, 4, 5, 6, 7, 8]
    quantities: [F_kBT_per_nm, S2_local, closest_gap_min, predicted_error_max]
    series: [F, S2_local]
    times: [0, 20]
    free_energy: total
    runtime: 10
  vesicle_relax_20_n68:
    <<: *construction_relax
    description: >-
      vesicle_relax_20 built of 68 particles (gap 0.5 nm): a larger,
      flatter ring.
    fixed: {count: 68, gap: 0.5, center: "[0.0, 0.0]", jitter: 0.1, steps: 100, numerics: "tolerance = 0.01"}
  vesicle_relax_20_gap03:
    <<: *construction_relax
    description: vesicle_relax_20 built with gaps of 0.3 nm (60 particles).
    fixed: {count: 60, gap: 0.3, center: "[0.0, 0.0]", jitter: 0.1, steps: 100, numerics: "tolerance = 0.01"}
  vesicle_relax_20_gap07:
    <<: *construction_relax
    description: vesicle_relax_20 built with gaps of 0.7 nm (60 particles).
    fixed: {count: 60, gap: 0.7, center: "[0.0, 0.0]", jitter: 0.1, steps: 100, numerics: "tolerance = 0.01"}
  vesicle_shear_n52: &construction_shear
    description: >-
      The vesicles of vesicle_relax_20_n52 in shear at 0.058 and 0.066 1/ns
      for 160 ns (as vesicle_shear).
    template: workflow/templates/vesicle_shear.toml
    start: vesicle_relax_20_n52
    fixed: {t_end: 160.0, numerics: "tolerance = 0.01"}
    vary: {rate: [0.058, 0.066]}
    seeds: [1, 2, 3, 4, 5, 6, 7, 8]
    quantities: [F_kBT_per_nm, S2_local, E, closest_gap_min, predicted_error_max]
    series: [F, S2_local]
    free_energy: total
    rupture: true
    paper: {ruptured: {rate0.066: 1}}
    runtime: 30
  vesicle_shear_n68:
    <<: *construction_shear
    description: The vesicles of vesicle_relax_20_n68 in shear at 0.058 and 0.066 1/ns for 160 ns.
    start: vesicle_relax_20_n68
  vesicle_shear_gap03:
    <<: *construction_shear
    description: The vesicles of vesicle_relax_20_gap03 in shear at 0.058 and 0.066 1/ns for 160 ns.
    start: vesicle_relax_20_gap03
  vesicle_shear_gap07:
    <<: *construction_shear
    description: The vesicles of vesicle_relax_20_gap07 in shear at 0.058 and 0.066 1/ns for 160 ns.
    start: vesicle_relax_20_gap07

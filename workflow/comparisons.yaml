# Single runs compared side by side (workflow/scripts/compare_runs.py): each
# room-temperature run of issue 16 against its deterministic twin (the same
# scene, numerics and dt, without the noise). Run the scenes first (from the
# repository root, `cargo run --release --example scene -- scenes/NAME.toml`,
# output in out/NAME), then
#
#   python3 workflow/scripts/compare_runs.py workflow/comparisons.yaml docs/ensembles NAME ...
#   python3 workflow/scripts/include_tables.py docs/reproduction.md docs/ensembles
#
# The tables are spliced into docs/reproduction.md like the ensembles'. A
# run listed in `stopped` ended early (a refused step): it is compared at the
# times it reached (compare_runs.py's module doc).
comparisons:
  thermal_relax_b1:
    description: >-
      scenes/relax_60_b1_thermal.toml (kBT = 4.11 pN nm) against
      scenes/relax_60_b1_m40.toml (deterministic), both at M = 40 pN, the
      thermal run with the hard core at 0.05 nm (without it, it stopped at
      26.44 ns: the noise carried two particles into each other).
    runs: {"kBT = 4.11 pN nm": out/relax_60_b1_thermal, "deterministic": out/relax_60_b1_m40}
    quantities: [F_per_particle_kBT_per_nm, S2_local, S2, closest_gap_min, predicted_error_max]
    series: [F, S2_local, closest_gap, points]
    times: [1, 10, 25, 50]
  thermal_relax_b2:
    description: >-
      scenes/relax_60_b2_thermal.toml (the hard core at 0.05 nm) against
      scenes/relax_60_b2_m40.toml.
    runs: {"kBT = 4.11 pN nm": out/relax_60_b2_thermal, "deterministic": out/relax_60_b2_m40}
    quantities: [F_per_particle_kBT_per_nm, S2_local, S2, closest_gap_min, predicted_error_max]
    series: [F, S2_local, closest_gap, points]
    times: [1, 10, 25, 50]
  thermal_relax_b0:
    description: >-
      scenes/relax_60_b0_thermal.toml (the hard core at 0.05 nm) against
      scenes/relax_60_b0_m40.toml.
    runs: {"kBT = 4.11 pN nm": out/relax_60_b0_thermal, "deterministic": out/relax_60_b0_m40}
    quantities: [F_per_particle_kBT_per_nm, S2_local, S2, closest_gap_min, predicted_error_max]
    series: [F, S2_local, closest_gap, points]
    times: [1, 10, 25, 50]
  thermal_vesicle_shear:
    description: >-
      scenes/vesicle_shear_0.075_thermal.toml (kBT = 4.11 pN nm, the hard
      core at 0.05 nm, 40 ns)
      against scenes/vesicle_shear_0.075_m40.toml (deterministic, 160 ns),
      both at M = 40 pN from the same relaxed vesicle; the deterministic
      run's summary quantities are at 160 ns, its series values at the
      times asked.
    runs: {"kBT = 4.11 pN nm": out/vesicle_shear_0.075_thermal, "deterministic": out/vesicle_shear_0.075_m40}
    quantities: [F_kBT_per_nm, S2_local, area_fraction, closest_gap_min]
    series: [F, S2_local, area_fraction, closest_gap]
    times: [0, 1, 5, 10, 20, 40]
    free_energy: total
    rupture: true
  thermal_vesicle_rest:
    description: >-
      scenes/vesicle_rest_thermal.toml (the relaxed vesicle at rest at
      kBT = 4.11 pN nm, the hard core at 0.05 nm, 10 ns) against the same
      vesicle in shear at 0.075 1/ns at room temperature
      (scenes/vesicle_shear_0.075_thermal.toml): does the noise alone open
      it? Summary quantities at each run's end (10 and 40 ns).
    runs: {"at rest": out/vesicle_rest_thermal, "shear 0.075 1/ns": out/vesicle_shear_0.075_thermal}
    quantities: [F_kBT_per_nm, S2_local, area_fraction, closest_gap_min]
    series: [F, S2_local, area_fraction, closest_gap]
    times: [0, 1, 2, 5, 10]
    free_energy: total
    rupture: true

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
      scenes/relax_60_b1_m40.toml (deterministic), both at M = 40 pN. The
      thermal run stopped at step 1323 (t = 26.44 ns): the noise carried
      particles 47 and 48 into each other (docs/reproduction.md).
    runs: {"kBT = 4.11 pN nm": out/relax_60_b1_thermal, "deterministic": out/relax_60_b1_m40}
    stopped: ["kBT = 4.11 pN nm"]
    quantities: [F_per_particle_kBT_per_nm, S2_local, S2, closest_gap_min, predicted_error_max]
    series: [F, S2_local, closest_gap, points]
    times: [1, 10, 25, 50]
  thermal_relax_b2:
    description: >-
      scenes/relax_60_b2_thermal.toml against scenes/relax_60_b2_m40.toml.
    runs: {"kBT = 4.11 pN nm": out/relax_60_b2_thermal, "deterministic": out/relax_60_b2_m40}
    quantities: [F_per_particle_kBT_per_nm, S2_local, S2, closest_gap_min, predicted_error_max]
    series: [F, S2_local, closest_gap, points]
    times: [1, 10, 25, 50]
  thermal_relax_b0:
    description: >-
      scenes/relax_60_b0_thermal.toml against scenes/relax_60_b0_m40.toml.
    runs: {"kBT = 4.11 pN nm": out/relax_60_b0_thermal, "deterministic": out/relax_60_b0_m40}
    quantities: [F_per_particle_kBT_per_nm, S2_local, S2, closest_gap_min, predicted_error_max]
    series: [F, S2_local, closest_gap, points]
    times: [1, 10, 25, 50]

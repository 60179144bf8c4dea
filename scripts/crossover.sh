#!/usr/bin/env bash
# The crossover of `Interactions::Auto` (TREE_CROSSOVER, src/simulation/interactions.rs):
# time per step through the direct path and through the tree on random boxes
# (the default scene's area fraction, b = 1) of 200, 400 and 800 particles,
# the accuracy knob at 1e-2 and 1e-6, one thread, median of 5 steps
# (examples/bench_step.rs). Prints both bench_step tables, then one row per
# configuration: N, direct ms, tree ms, direct / tree; the crossover is
# where the ratio passes 1. Run on a quiet machine (`uptime`): wall-clock.
#
#   bash scripts/crossover.sh [extra bench_step flags, e.g. --sizes 200,300,400,600,800 --steps 9]
#
# The direct path's matrix takes 8 (N Nb)^2 bytes, several GB at 800
# particles and the knob at 1e-6: --memory-limit 16 (GB) lets it run (a size
# above the limit is printed as skipped, with its closed-form footprint).
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release --example bench_step
out=$(mktemp -d)
for path in direct tree; do
    nice -n 19 target/release/examples/bench_step --only sizes --modes box \
        --sizes 200,400,800 --knobs 1e-2,1e-6 --threads 1 --memory-limit 16 \
        --interactions "$path" "$@" | tee "$out/$path.md"
    echo
done
echo "| configuration | N | direct ms | tree ms | direct / tree |"
echo "| --- | ---: | ---: | ---: | ---: |"
# Rows: | Box 200 knob 1e-2 direct | threads | N | step ms | ...
awk -F'|' '
    function trim(s) { gsub(/^ +| +$/, "", s); return s }
    $2 ~ / (direct|tree) $/ && $5 ~ /[0-9]/ {
        name = trim($2); path = name; sub(/.* /, "", path); sub(/ [a-z]+$/, "", name)
        ms[name, path] = trim($5); n[name] = trim($4)
        if (!(name in seen)) { seen[name] = 1; order[++count] = name }
    }
    END {
        for (i = 1; i <= count; i++) {
            k = order[i]; d = ms[k, "direct"]; t = ms[k, "tree"]
            ratio = (d != "" && t != "") ? sprintf("%.2f", d / t) : "—"
            printf "| %s | %s | %s | %s | %s |\n", k, n[k], (d == "" ? "skipped" : d), (t == "" ? "skipped" : t), ratio
        }
    }' "$out/direct.md" "$out/tree.md"
rm -r "$out"

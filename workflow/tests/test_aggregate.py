"""The sweep workflow's scripts as plain Python (no Snakemake): the
aggregation of a checked-in fixture ensemble against numbers computed
independently, the templating, the resume decision and the splicing.

The fixture (`fixture/rate0.05/seed{1,2,3}`) is the `summary.json` and
`series.csv` of three runs of `workflow/templates/shear_box.toml` (10
particles, shear 0.05 1/ns, 10 steps, seeds 1-3). The expected numbers
below were computed from those files with numpy (`np.mean`,
`np.std(ddof=1)`, `/ sqrt(3)`; the series row at t = 1 ns converted as
`F / 10 / 4.114`, docs/scenes.md's kBT/nm), not with the code under test.
"""

import math
import sys
from pathlib import Path

import pytest
import yaml

HERE = Path(__file__).parent
sys.path.insert(0, str(HERE.parent / "scripts"))

import aggregate  # noqa: E402
import ensemble  # noqa: E402
import expand_scene  # noqa: E402
import fit_window  # noqa: E402
import include_tables  # noqa: E402
import rupture  # noqa: E402
import shape  # noqa: E402
import summary_table  # noqa: E402
import run_member  # noqa: E402

SPEC = {
    "template": "workflow/templates/shear_box.toml",
    "fixed": {"count": 10, "steps": 10},
    "vary": {"rate": [0.05]},
    "seeds": [1, 2, 3],
    "quantities": ["F_per_particle_kBT_per_nm", "S2_local", "mu_asm"],
    "series": ["F"],
    "times": [1],
    "paper": {"F_per_particle_kBT_per_nm": 1.7, "mu_asm": 2.0},
    "single_seed": 2,
}

# numpy on the fixture: (mean, std, sem, min, max)
EXPECTED = {
    "F_per_particle_kBT_per_nm": (1.7213574987918763, 0.12283852726233822, 0.07092085678176815,
                                  1.5875831404721015, 1.8290811759906453),
    "S2_local": (0.6292647761543387, 0.10362906230258319, 0.059830267016264906,
                 0.5299995160225377, 0.7367661253346025),
    "mu_asm": (1.0109220935558454, 0.21428511502951866, 0.12371756884562253,
               0.7902064264809722, 1.2181383611813072),
    "F@1": (1.9483787566707393, 0.15330491390931192, 0.08851063331363364,
            1.8080913253987085, 2.1120209968890333),
}


def fixture_members():
    return [
        {"point": m.point, "params": m.params, "seed": m.seed, "dir": HERE / "fixture" / m.point / f"seed{m.seed}"}
        for m in ensemble.members(SPEC)
    ]


def test_the_fixture_ensemble_gives_numpys_mean_standard_error_and_spread():
    rows, member_rows, series = aggregate.aggregate(SPEC, fixture_members())
    assert [r["quantity"] for r in rows] == list(EXPECTED)
    assert [(m["point"], m["seed"]) for m in member_rows] == [("rate0.05", s) for s in (1, 2, 3)]
    for r in rows:
        mean, std, sem, lo, hi = EXPECTED[r["quantity"]]
        assert r["n"] == 3 and r["n_null"] == 0
        assert r["single"] == [m for m in member_rows if m["seed"] == 2][0][r["quantity"]]
        # the same formulas in another order and the runner's kBT/nm factor
        # against 1 / (10 x 4.114): a few ulps
        for got, want in ((r["mean"], mean), (r["std"], std), (r["sem"], sem), (r["min"], lo), (r["max"], hi)):
            assert got == pytest.approx(want, rel=1e-12)
    by = {r["quantity"]: r for r in rows}
    assert by["F_per_particle_kBT_per_nm"]["paper_inside"] is True
    assert by["mu_asm"]["paper_inside"] is False
    assert by["S2_local"]["paper_inside"] is None
    # the series is per particle in kBT/nm too; its last row is summary.json's F
    assert series["rate0.05"][0]["F"][-1] == pytest.approx(1.8290811759906453, rel=1e-15)


def test_the_report_files_hold_the_table(tmp_path):
    aggregate.write_report("fixture", SPEC, fixture_members(), tmp_path)
    table = (tmp_path / "fixture_table.md").read_text().splitlines()
    assert len(table) == 2 + len(EXPECTED)
    assert "| rate0.05 | `F_per_particle_kBT_per_nm` | 1.588 | 1.721 ± 0.07092 | 3 | 0.1228 | 1.588 – 1.829 | 1.7 | yes |" in table
    csv_rows = (tmp_path / "fixture.csv").read_text().splitlines()
    assert csv_rows[0].split(",")[:3] == ["point", "rate", "quantity"] and len(csv_rows) == 1 + len(EXPECTED)
    assert len((tmp_path / "fixture_members.csv").read_text().splitlines()) == 4
    for png in ("fixture.png", "fixture_series.png"):
        assert (tmp_path / "img" / png).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_statistics_of_few_and_missing_values():
    one = aggregate.stats([2.0, None, math.inf], paper=2.0)
    assert (one["n"], one["n_null"], one["mean"], one["std"], one["sem"]) == (1, 1, 2.0, None, None)
    assert one["paper_inside"] is True
    none = aggregate.stats([None, None], paper=1.0)
    assert (none["n"], none["n_null"], none["mean"], none["paper_inside"]) == (0, 2, None, None)
    two = aggregate.stats([1.0, 3.0])
    assert (two["mean"], two["std"], two["sem"]) == (2.0, math.sqrt(2.0), 1.0)


def test_a_missing_row_or_key_names_it(tmp_path):
    with pytest.raises(ValueError, match="no row at t = 3"):
        aggregate.aggregate({**SPEC, "times": [3]}, fixture_members())
    with pytest.raises(ValueError, match="no key 'mu'"):
        aggregate.aggregate({**SPEC, "quantities": ["mu"]}, fixture_members())


def test_points_and_members_of_a_grid():
    spec = {"vary": {"rate": [0.05, 0.1], "b": [1, 2]}, "seeds": [4, 5]}
    assert [p for p, _ in ensemble.points(spec)] == ["rate0.05_b1", "rate0.05_b2", "rate0.1_b1", "rate0.1_b2"]
    assert len(ensemble.members(spec)) == 8
    assert [p for p, _ in ensemble.points({"seeds": [1]})] == ["base"]
    for bad, key in (({"vary": {"rate": 0.05}, "seeds": [1]}, "vary.rate"), ({"seeds": []}, "seeds"),
                     ({"seeds": [-1]}, "seeds")):
        with pytest.raises(ValueError, match=key):
            ensemble.members(bad)
    m = ensemble.Member("rate0.05", {"rate": 0.05}, 1)
    with pytest.raises(ValueError, match="rate both fixed and varied"):
        ensemble.scene_values("e", {"fixed": {"rate": 1}}, m)
    with pytest.raises(ValueError, match="seed is the workflow's"):
        ensemble.scene_values("e", {"fixed": {"seed": 1}}, m)


def test_templates_need_every_placeholder_and_use_every_value():
    template = HERE.parent / "templates" / "shear_box.toml"
    values = {"name": "t", "seed": 2, "count": 10, "rate": 0.05, "steps": 20}
    scene = expand_scene.expand(template, values)
    assert "seed = 2\n" in scene and "rate = 0.05\n" in scene and "$" not in scene
    with pytest.raises(expand_scene.TemplateError, match="no value for placeholder rate"):
        expand_scene.expand(template, {k: v for k, v in values.items() if k != "rate"})
    with pytest.raises(expand_scene.TemplateError, match="no placeholder for parameter rat$"):
        expand_scene.expand(template, {**values, "rat": 1})
    with pytest.raises(expand_scene.TemplateError, match="not TOML"):
        expand_scene.expand(template, {**values, "rate": "[1"})


def test_the_relaxation_template_is_the_paper_scene_of_seed_1():
    """The ensemble's seed 1 is scenes/relax_60_b1.toml: same keys and
    values except the name, description, length and pictures, and an empty
    [numerics] (the runner's defaults, as the scene's absent one)."""
    import tomllib

    ours = tomllib.loads(expand_scene.expand(HERE.parent / "templates" / "relax_box.toml",
                                             {"name": "x", "seed": 1, "count": 60, "width": 30.0, "b": 1.0,
                                              "steps": 2000, "numerics": ""}))
    paper = tomllib.loads((HERE.parent.parent / "scenes" / "relax_60_b1.toml").read_text())
    for key in ("particles", "run"):
        assert ours[key] == paper[key]
    assert ours.pop("numerics") == {} and "numerics" not in paper
    assert ours.keys() - {"name", "description"} == paper.keys() - {"name", "description"}


def test_a_member_resumes_only_its_own_checkpoint(tmp_path):
    scene = tmp_path / "s.toml"
    scene.write_text('name = "s"\n')
    out = tmp_path / "run"
    out.mkdir()
    (out / "series.csv").write_text("kept when resuming\n")
    (out / "checkpoint.toml").write_text('format = "janus-checkpoint-2"\nscene = """\nname = "s"\n"""\n')
    args = run_member.command("runner", scene, out)
    assert args[-2:] == ["--resume", str(out / "checkpoint.toml")] and (out / "series.csv").exists()
    scene.write_text('name = "other"\n')
    assert "--resume" not in run_member.command("runner", scene, out)
    assert not out.exists()  # another scene's folder is cleared, not mixed
    out.mkdir()
    (out / "checkpoint.toml").write_text("cut [")
    assert "--resume" not in run_member.command("runner", scene, out) and not out.exists()


def test_tables_are_spliced_between_markers(tmp_path):
    (tmp_path / "e_table.md").write_text("| a |\n")
    doc = "x\n<!-- ensemble e -->\nold\n<!-- /ensemble -->\ny\n"
    assert include_tables.splice(doc, tmp_path) == "x\n<!-- ensemble e -->\n| a |\n<!-- /ensemble -->\ny\n"
    with pytest.raises(ValueError, match="no table"):
        include_tables.splice("<!-- ensemble f -->\n<!-- /ensemble -->", tmp_path)
    with pytest.raises(ValueError, match="without its"):
        include_tables.splice("<!-- ensemble e -->\nold\n", tmp_path)


def test_docs_reproduction_holds_the_generated_tables():
    """docs/reproduction.md's ensemble tables are the workflow's, as
    generated (docs/ensembles/*_table.md): nobody edited them by hand."""
    root = HERE.parent.parent
    doc = (root / "docs" / "reproduction.md").read_text()
    assert "<!-- ensemble relax_60_b1 -->" in doc
    assert include_tables.splice(doc, root / "docs" / "ensembles") == doc


def test_a_start_is_the_same_seed_of_another_ensembles_one_point():
    ensembles = {
        "relax": {"seeds": [1, 2]},
        "flow": {"start": "relax", "vary": {"rate": [0.05, 0.1]}, "seeds": [2]},
        "grid": {"vary": {"b": [1, 2]}, "seeds": [2]},
    }
    m = ensemble.members(ensembles["flow"])[1]
    assert ensemble.start_member(ensembles, "flow", m) == ("relax", ensemble.Member("base", {}, 2))
    assert ensemble.start_member(ensembles, "relax", m) is None
    values = ensemble.scene_values("flow", ensembles["flow"], m, start="runs/relax/base/seed2/checkpoint.toml")
    assert values["start"] == "runs/relax/base/seed2/checkpoint.toml" and values["rate"] == 0.1
    for start, message in (("nothing", "not another ensemble"), ("flow", "not another ensemble"),
                           ("grid", "must have one point and seed 2, found 2 members")):
        with pytest.raises(ValueError, match=message):
            ensemble.start_member({**ensembles, "flow": {**ensembles["flow"], "start": start}}, "flow", m)
    with pytest.raises(ValueError, match="seed 3, found 0"):
        ensemble.start_member(ensembles, "flow", ensemble.Member("rate0.1", {"rate": 0.1}, 3))
    chained = {**ensembles, "relax": {"seeds": [2], "start": "grid"}}
    with pytest.raises(ValueError, match="has a start itself"):
        ensemble.start_member(chained, "flow", m)
    with pytest.raises(ValueError, match="start is the workflow's"):
        ensemble.scene_values("flow", {"fixed": {"start": "x"}}, m)


def ring(n, r, gap_at=None, width=0.0):
    """A bilayer ring of `n` particles a leaflet (radius 1.25, inner at
    `r`, outer at `r + 3`), directors tail to tail; with `gap_at`, the
    particles at polar angles within `width / r` of it removed from both
    leaflets."""
    x, y, theta = [], [], []
    for radius, turn in ((r, 0.0), (r + 3.0, math.pi)):
        for k in range(n):
            phi = 2 * math.pi * k / n
            if gap_at is not None and abs(phi - gap_at) < width / r:
                continue
            x.append(radius * math.cos(phi))
            y.append(radius * math.sin(phi))
            theta.append(phi + turn)
    return x, y, theta, [1.25] * len(x)


def test_the_pore_of_a_ring_is_its_neighbour_gap_and_a_cut_opens_it():
    n, r = 30, 12.0
    inner_gap = 2 * r * math.sin(math.pi / n) - 2.5  # chords of the inner leaflet
    assert rupture.pore(*ring(n, r)) == pytest.approx(inner_gap, abs=1e-12)
    # a cut through both leaflets: the pore is the inner leaflet's hole
    x, y, theta, c = ring(n, r, gap_at=math.pi, width=4.0)
    assert rupture.pore(x, y, theta, c) > rupture.WIDTH
    # one leaflet cut, the other whole: no pore through the bilayer
    xo, yo, to, co = ring(n, r, gap_at=math.pi, width=4.0)
    whole = ring(n, r)
    keep = [i for i in range(len(xo)) if math.hypot(xo[i], yo[i]) > r + 1]  # cut outer leaflet
    inner = [i for i in range(len(whole[0])) if math.hypot(whole[0][i], whole[1][i]) < r + 1]
    mixed = [[v[i] for i in inner] + [w[i] for i in keep] for v, w in zip(whole, (xo, yo, to, co))]
    assert rupture.pore(*mixed) == pytest.approx(inner_gap, abs=1e-9)


def test_rupture_of_a_run_and_each_seeds_bracket(tmp_path):
    run = tmp_path / "run"
    (run / "particles").mkdir(parents=True)
    (run / "series.csv").write_text("step,t\n0,0.0\n10,2.0\n20,4.0\n")
    for step, state in ((0, ring(30, 12.0)), (10, ring(30, 12.0, math.pi, 4.0)), (20, ring(30, 12.0))):
        rows = ["i,x,y,theta,radius"] + [f"{i},{a},{b},{t},{c}" for i, (a, b, t, c) in enumerate(zip(*state))]
        (run / "particles" / f"step_{step:07d}.csv").write_text("\n".join(rows) + "\n")
    got = rupture.rupture(run)
    assert got["ruptured"] == 1 and got["t_rupture"] == 2.0 and got["pore_max"] > rupture.WIDTH
    assert got["pore_end"] == rupture.pore(*ring(30, 12.0))  # closed again at the last step
    assert rupture.rupture(run, width=1e3) == {**got, "ruptured": 0, "t_rupture": None}
    rows = [{"seed": 1, "rate": 0.05, "ruptured": 0}, {"seed": 1, "rate": 0.066, "ruptured": 1},
            {"seed": 1, "rate": 0.075, "ruptured": 1}, {"seed": 2, "rate": 0.05, "ruptured": 0},
            {"seed": 2, "rate": 0.066, "ruptured": 0}, {"seed": 3, "rate": 0.05, "ruptured": 1},
            {"seed": 3, "rate": 0.066, "ruptured": 0}]
    assert rupture.brackets(rows, "rate") == [
        {"seed": 1, "intact_up_to": 0.05, "ruptures_from": 0.066, "consistent": True},
        {"seed": 2, "intact_up_to": 0.066, "ruptures_from": None, "consistent": True},
        {"seed": 3, "intact_up_to": 0.066, "ruptures_from": 0.05, "consistent": False},
    ]


def square(points, angle=0.0, centre=(0.0, 0.0)):
    """`points` points evenly spaced in polar angle on the outline of the
    square of half-width 1 with its corners on the diagonals, turned by
    `angle` and moved to `centre`: `(x, y, phi, r)`."""
    phi = [2 * math.pi * k / points + 0.001 for k in range(points)]
    r = [1 / max(abs(math.cos(p)), abs(math.sin(p))) for p in phi]
    x = [centre[0] + a * math.cos(p + angle) for a, p in zip(r, phi)]
    y = [centre[1] + a * math.sin(p + angle) for a, p in zip(r, phi)]
    return x, y, phi, r


def test_the_outline_modes_are_the_fourier_coefficients_of_the_radius():
    np = pytest.importorskip("numpy")
    # evenly in angle about the centre (the square's is its centre of mass
    # for a point count divisible by 4): a_n is |c_n / c_0| of the discrete
    # Fourier transform of r(phi)
    x, y, _, r = square(400)
    c = np.fft.fft(r)
    for n in (2, 4):
        assert shape.mode(x, y, n)[0] == pytest.approx(abs(c[n] / c[0]), abs=1e-9)
    assert shape.mode(x, y, 4)[0] == pytest.approx(0.0697, abs=1e-4)  # the docstring's value
    # corners on the diagonals: psi_4 = +-pi/4; turned by 0.3: by 0.3 less
    # (mod pi/2); moved: the same
    assert abs(shape.mode(x, y, 4)[1]) == pytest.approx(math.pi / 4, abs=1e-3)
    xt, yt, _, _ = square(400, angle=0.3, centre=(5.0, -2.0))
    assert shape.mode(xt, yt, 4)[0] == pytest.approx(shape.mode(x, y, 4)[0], abs=1e-9)
    assert shape.mode(xt, yt, 4)[1] == pytest.approx(math.pi / 4 + 0.3 - math.pi / 2, abs=1e-3)
    # a square's outline with 60 points evenly spaced along it (as a
    # vesicle's particles are), at a few offsets along it: 0.215 (docstring)
    for offset in (0.0, 0.013, 0.07):
        along = []
        for k in range(60):
            u = (8 * k / 60 + offset) % 8  # arc length on the square of side 2
            side, t = int(u // 2), u % 2 - 1
            along.append([(1, t), (-t, 1), (-1, -t), (t, -1)][side])
        a4 = shape.mode([p[0] for p in along], [p[1] for p in along], 4)[0]
        assert a4 == pytest.approx(0.215, abs=1e-3)
    # a circle: nothing (both leaflets of a ring)
    xr, yr, _, _ = ring(30, 12.0)
    assert shape.mode(xr, yr, 4)[0] < 1e-12 and shape.mode(xr, yr, 2)[0] < 1e-12


def test_the_shape_of_a_run_is_its_last_outline_and_its_area_over_length(tmp_path):
    run = tmp_path / "run"
    (run / "particles").mkdir(parents=True)
    # a circle of radius 1 (A = pi, L = 2 pi) becoming the unit square's outline (A = 4, L = 8)
    (run / "series.csv").write_text(
        f"step,t,vesicle_area,vesicle_length\n0,0.0,{math.pi},{2 * math.pi}\n10,2.0,4.0,8.0\n")
    for step, (x, y) in ((0, ring(30, 12.0)[:2]), (10, square(400)[:2])):
        rows = ["i,x,y,theta,radius"] + [f"{i},{a},{b},0.0,1.25" for i, (a, b) in enumerate(zip(x, y))]
        (run / "particles" / f"step_{step:07d}.csv").write_text("\n".join(rows) + "\n")
    got = shape.shape(run)
    assert got["roundness"] == pytest.approx(math.pi / 4, abs=1e-12)
    assert got["a4"] == pytest.approx(shape.mode(*square(400)[:2], 4)[0], abs=1e-12)
    assert got["a2"] < 1e-9
    # a run without a vesicle's columns, and one without particle states, are named
    (run / "series.csv").write_text("step,t,vesicle_area,vesicle_length\n0,0.0,,\n")
    with pytest.raises(ValueError, match="no vesicle_area"):
        shape.shape(run)
    for f in (run / "particles").iterdir():
        f.unlink()
    with pytest.raises(ValueError, match="no particle states"):
        shape.shape(run)


def test_mu_asm_over_a_window_is_the_slope_of_that_window_only():
    # E = 0.002 t up to 100 ns, then flat: whole-run and windowed slopes differ
    t = [float(k) for k in range(0, 201, 10)]
    e = [0.002 * min(v, 100.0) for v in t]
    series = {"t": t, "E": e}
    assert fit_window.mu_asm(series, 0.1, 1.0, 0, 100) == pytest.approx(0.1 / 0.002, rel=1e-12)
    assert fit_window.mu_asm(series, 0.1, 1.0, 100, 200) is None  # E flat: effectively infinite
    whole = fit_window.slope(t, e)
    assert fit_window.mu_asm(series, -0.1, 2.0, 0, 200) == pytest.approx(0.2 / whole, rel=1e-12)
    assert fit_window.mu_asm(series, 0.1, 1.0, 300, 400) is None  # no rows
    assert fit_window.window_name([100, 600]) == "mu_asm[100-600]"


def test_the_summary_table_has_one_line_per_entry_from_the_ensembles_tables(tmp_path):
    aggregate.write_report("fix", SPEC, fixture_members(), tmp_path)
    lines = [{"line": "F per particle", "ensemble": "fix", "point": "rate0.05",
              "quantity": "F_per_particle_kBT_per_nm", "paper": "about 1.7"},
             {"line": "mu_asm", "ensemble": "fix", "point": "rate0.05", "quantity": "mu_asm"}]
    text = summary_table.table(lines, tmp_path)
    mean, _, sem, low, high = EXPECTED["F_per_particle_kBT_per_nm"]
    assert f"| F per particle | about 1.7 | {mean:.4g} ± {sem:.4g} (3) | {low:.4g} – {high:.4g} | yes | `fix` |" in text
    mean, _, sem, low, high = EXPECTED["mu_asm"]
    assert f"| mu_asm | 2 | {mean:.4g} ± {sem:.4g} (3) | {low:.4g} – {high:.4g} | no | `fix` |" in text
    with pytest.raises(ValueError, match="no point 'rate0.1'"):
        summary_table.table([{**lines[0], "point": "rate0.1"}], tmp_path)
    with pytest.raises(ValueError, match="no table"):
        summary_table.table([{**lines[0], "ensemble": "other"}], tmp_path)
    # the command line writes the same table from a configuration's summary
    config = tmp_path / "config.yaml"
    config.write_text(yaml.safe_dump({"summary": lines}))
    summary_table.main([str(config), str(tmp_path)])
    assert (tmp_path / "summary_table.md").read_text() == text
    # members without a finite value are counted beside n
    (tmp_path / "nulls.csv").write_text(
        "point,quantity,single,n,n_null,mean,std,sem,min,max,paper,paper_inside\n"
        "rate0.05,mu_asm,,5,3,135.5,117.9,52.71,32.37,299.2,401,False\n")
    line = {"line": "mu", "ensemble": "nulls", "point": "rate0.05", "quantity": "mu_asm"}
    assert "| mu | 401 | 135.5 ± 52.71 (5 +3 null) | 32.37 – 299.2 | no | `nulls` |" in summary_table.table([line], tmp_path)
    # a line it cannot fill stops the command line naming it, the table left as it was
    config.write_text(yaml.safe_dump({"summary": [{**lines[0], "ensemble": "other"}]}))
    with pytest.raises(SystemExit, match="no table .*other.csv"):
        summary_table.main([str(config), str(tmp_path)])
    assert (tmp_path / "summary_table.md").read_text() == text
    # members without a finite value are counted beside n
    (tmp_path / "nulls.csv").write_text(
        "point,quantity,single,n,n_null,mean,std,sem,min,max,paper,paper_inside\n"
        "rate0.05,mu_asm,,5,3,135.5,117.9,52.71,32.37,299.2,401,False\n")
    line = {"line": "mu", "ensemble": "nulls", "point": "rate0.05", "quantity": "mu_asm"}
    assert "| mu | 401 | 135.5 ± 52.71 (5 +3 null) | 32.37 – 299.2 | no | `nulls` |" in summary_table.table([line], tmp_path)
    with pytest.raises(SystemExit, match="usage"):
        summary_table.main([str(config)])

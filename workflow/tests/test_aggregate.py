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

HERE = Path(__file__).parent
sys.path.insert(0, str(HERE.parent / "scripts"))

import aggregate  # noqa: E402
import ensemble  # noqa: E402
import expand_scene  # noqa: E402
import include_tables  # noqa: E402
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
    values except the name, description, length and pictures."""
    import tomllib

    ours = tomllib.loads(expand_scene.expand(HERE.parent / "templates" / "relax_box.toml",
                                             {"name": "x", "seed": 1, "count": 60, "width": 30.0, "b": 1.0,
                                              "steps": 2000}))
    paper = tomllib.loads((HERE.parent.parent / "scenes" / "relax_60_b1.toml").read_text())
    for key in ("particles", "run"):
        assert ours[key] == paper[key]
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

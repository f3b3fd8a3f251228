"""Paper vs pipeline: rows per dissertation id, and second routes (``<id>@<route>``)."""

from __future__ import annotations

import pytest

from granular.io.paper import paper_vs_pipeline, write_table

PAPER = [
    {"chapter": "ch2", "id": "ch2.ratio", "quantity": "V ratio", "value": 0.26},
    {"chapter": "ch2", "id": "ch2.trend", "quantity": "a trend", "value": None},
    {"chapter": "ch4", "id": "ch4.n", "quantity": "exponent", "value": 0.985},
]


def test_a_second_route_gets_its_own_row_below_the_default_one(tmp_path):
    pipe = {"ch2.ratio": {"value": 1.59, "note": "as printed"},
            "ch2.ratio@mechanics": {"value": 0.38, "note": "FE laws"},
            "ch2.trend@mechanics": {"value": "holds", "note": ""}}
    df = paper_vs_pipeline(PAPER, pipe)
    assert list(zip(df.id, df.route, strict=True)) == [
        ("ch2.ratio", ""), ("ch2.ratio", "mechanics"), ("ch2.trend", ""),
        ("ch2.trend", "mechanics"), ("ch4.n", "")]
    mech = df[(df.id == "ch2.ratio") & (df.route == "mechanics")].iloc[0]
    assert mech.rel_diff == pytest.approx(0.38 / 0.26 - 1)
    assert df[(df.id == "ch2.trend") & (df.route == "")].iloc[0].status == "missing"
    write_table(df, tmp_path / "t.csv", tmp_path / "t.md")
    head = (tmp_path / "t.md").read_text().splitlines()[2]
    assert head.startswith("3 quantities, 1 with a pipeline value, 2 missing; 2 more rows")


def test_a_route_of_an_unknown_id_is_refused():
    with pytest.raises(KeyError, match="ch9.x@mechanics"):
        paper_vs_pipeline(PAPER, {"ch9.x@mechanics": {"value": 1.0}})


def test_route_counts_compare_a_route_with_the_default_on_the_same_ids(tmp_path):
    from granular.io.paper import DEFAULT_ROUTE, route_changes, route_counts

    paper = [{"chapter": "ch4", "id": f"ch4.x{k}", "quantity": "q", "source": "fe",
              "value": 1.0} for k in range(3)]
    pipe = {"ch4.x0": {"value": 1.01}, "ch4.x1": {"value": 1.5}, "ch4.x2": {"value": 1.05},
            "ch4.x1@first_max": {"value": 1.08}, "ch4.x2@first_max": {"value": 1.05}}
    df = paper_vs_pipeline(paper, pipe)
    c = route_counts(df, "chapter").set_index("route")
    assert c.loc[DEFAULT_ROUTE, ["numbers", "within 2 %", "within 10 %"]].tolist() == [3, 1, 2]
    assert c.loc["first_max", ["numbers", "within 2 %", "within 10 %",
                               "default within 10 %"]].tolist() == [2, 0, 2, 1]
    ch = route_changes(df, "first_max", 0.02)
    assert ch.id.tolist() == ["ch4.x1"] and ch["change (%)"].iloc[0] == pytest.approx(-28.0)
    write_table(df, tmp_path / "t.csv", tmp_path / "t.md")
    text = (tmp_path / "t.md").read_text()
    assert "per chapter and route" in text and "moves by more than 2 %" in text

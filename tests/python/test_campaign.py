"""columba.bench and columba.table: the CLI's campaign runner (resumable) and its statistics as
rows, or a pandas DataFrame."""

import json

import pandas
import pytest

import columba

CAMPAIGN = {
    "name": "tiny", "runs": 3, "seed": 7,
    "problems": [{"label": "sphere3", "problem": "sphere", "options": {"dim": 3}}],
    "pipelines": [{"label": "PSO", "solver": "pso", "options": {"population": 10,
                                                                "iterations": 10}},
                  {"label": "AOQPIO", "solver": "aoqpio", "options": {"population": 10, "Nc1": 10,
                                                                      "Nc2": 15}}],
}


def test_bench_runs_a_campaign_resumably_and_table_gives_its_statistics(tmp_path):
    campaign = tmp_path / "tiny.json"
    campaign.write_text(json.dumps(CAMPAIGN))
    results = columba.bench(campaign, tmp_path / "out", jobs=1)
    assert results == tmp_path / "out" / "results.jsonl"
    lines = results.read_text().splitlines()
    assert len(lines) == 6
    columba.bench(campaign, tmp_path / "out", jobs=1)  # resumed: nothing left to run
    assert results.read_text().splitlines() == lines
    rows = columba.table(tmp_path / "out", reference="AOQPIO")
    assert [(r["problem"], r["pipeline"]) for r in rows] == [("sphere3", "PSO"),
                                                             ("sphere3", "AOQPIO")]
    pso = rows[0]
    assert pso["runs"] == 3 and pso["reference"] == "AOQPIO"
    assert pso["cost_best"] <= pso["cost_median"] <= pso["cost_worst"]
    assert 0 <= pso["p"] <= 1 and rows[1]["p"] is None
    frame = columba.table(results, as_frame=True)
    assert isinstance(frame, pandas.DataFrame) and list(frame["pipeline"]) == ["PSO", "AOQPIO"]


def test_a_bad_campaign_or_results_file_raises_the_clis_message(tmp_path):
    campaign = tmp_path / "bad.json"
    campaign.write_text(json.dumps({**CAMPAIGN, "runs": 0}))
    with pytest.raises(columba.UsageError, match=r"runs"):
        columba.bench(campaign, tmp_path / "out")
    with pytest.raises(columba.UsageError, match=r"missing"):
        columba.table(tmp_path / "missing.jsonl")

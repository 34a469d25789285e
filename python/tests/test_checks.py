"""The theorem-check registry: the verdicts are the CLI's JSON objects."""

import pytest

import flowcert


def without_seconds(verdict):
    verdict = dict(verdict)
    verdict["measured"] = {k: v for k, v in verdict["measured"].items() if k != "seconds"}
    return verdict


def test_check_list_is_the_registry(cli):
    ids = [c["id"] for c in flowcert.check_list()]
    listed = [line.split()[0] for line in cli.run("check", "--list").stdout.splitlines()
              if line and not line.startswith(" ")]
    assert ids == listed and "thm-3.3" in ids


def test_check_on_a_surface_sample_equals_the_cli(cli):
    args = dict(surface="ellipse:a=2,b=1", eps=0.2, probes=100)
    verdict = flowcert.check("thm-3.3", **args)
    document = cli.json("check", "--theorem", "thm-3.3", "--surface", args["surface"], "--eps", args["eps"],
                        "--probes", args["probes"], "--json", "-", "--quiet")
    (expected,) = document["verdicts"]
    assert without_seconds(verdict) == without_seconds(expected)
    assert verdict["status"] in ("holds", "violated", "inconclusive", "degenerate", "hypothesis-unmet")
    assert verdict["id"] == "thm-3.3"


def test_check_on_points_without_a_surface_reports_the_unmet_hypothesis():
    verdict = flowcert.check("thm-3.3", points=[[0, 0], [4, 0], [2, 3]])
    assert verdict["status"] == "hypothesis-unmet"
    assert "needs a surface" in verdict["detail"]


def test_unknown_check_is_an_input_error_with_the_cli_message(cli):
    with pytest.raises(flowcert.InputError) as raised:
        flowcert.check("thm-9.99", surface="ellipse:a=2,b=1", eps=0.2)
    assert str(raised.value) == cli.error("check", "--theorem", "thm-9.99", "--surface", "ellipse:a=2,b=1",
                                          "--eps", "0.2")

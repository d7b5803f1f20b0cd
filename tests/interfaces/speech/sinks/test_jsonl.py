"""The JSON Lines sink: `tom run --json`'s schema, announcements not made among the records."""

from __future__ import annotations

import json

from tomcli.interfaces.speech.sinks.jsonl import JsonlSink
from tomcli.interfaces.speech.voice import Voice


def test_jsonl_prints_the_run_json_schema(replies, capsys):
    Voice([JsonlSink()]).speak(replies)
    records = [json.loads(line) for line in capsys.readouterr().out.splitlines()]
    assert [r["answer"] for r in records] == [["box 1"], True]
    assert set(records[0]) == {"file", "line", "question", "formula", "answer", "say"}


def test_run_json_logs_the_silences(tom_app, tmp_path):
    from typer.testing import CliRunner

    story = tmp_path / "quiet.tom"
    story.write_text("Sally enters.\nSally puts the cube in box 1.\nSally reaches for box 1.\n")
    plain = CliRunner().invoke(tom_app, ["run", str(story)])
    assert plain.exit_code == 0 and plain.stdout == ""
    logged = CliRunner().invoke(tom_app, ["run", "--json", str(story)])
    (record,) = [json.loads(line) for line in logged.stdout.splitlines()]
    assert (
        record["kind"] == "silent"
        and record["reason"] == "Sally holds no false belief about what is in box 1."
    )

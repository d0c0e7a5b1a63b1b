"""The parsed-YAML cache behind fast catalog loads: keyed by content, JSON only, exact
types or nothing, bounded against alias bombs, never in the way when it is broken."""

from __future__ import annotations

import yaml

from cua_bench.tasks.yaml_cache import load_cached


def parse(text):
    return yaml.load(text, Loader=yaml.SafeLoader)


def cached_files(tmp_path):
    return sorted((tmp_path / "yaml").glob("*.json"))


def test_a_parse_is_cached_by_content_and_an_edit_parses_again(tmp_path, monkeypatch):
    monkeypatch.setenv("CUA_BENCH_CACHE", str(tmp_path))
    calls = []

    def counting(text):
        calls.append(text)
        return parse(text)

    assert load_cached("a: [1, 2.5, yes, null]\n", counting) == {"a": [1, 2.5, True, None]}
    again = load_cached("a: [1, 2.5, yes, null]\n", counting)
    assert again == {"a": [1, 2.5, True, None]} and type(again["a"][1]) is float
    assert len(calls) == 1 and len(cached_files(tmp_path)) == 1
    assert load_cached("a: [3]\n", counting) == {"a": [3]} and len(calls) == 2


def test_what_json_cannot_hold_exactly_is_parsed_every_time(tmp_path, monkeypatch):
    monkeypatch.setenv("CUA_BENCH_CACHE", str(tmp_path))
    for text in ("when: 2026-12-22\n", "1: int key\n", "x: .nan\n"):
        first, second = load_cached(text, parse), load_cached(text, parse)
        assert type(first) is dict and first.keys() == second.keys()
    assert cached_files(tmp_path) == []


def test_an_alias_bomb_is_not_expanded_into_the_cache(tmp_path, monkeypatch):
    monkeypatch.setenv("CUA_BENCH_CACHE", str(tmp_path))
    lines = ["a0: &a0 [x, x, x, x, x, x, x, x, x, x]"]
    lines += [f"a{i}: &a{i} [{', '.join([f'*a{i - 1}'] * 10)}]" for i in range(1, 9)]
    data = load_cached("\n".join(lines) + "\n", parse)  # 10^9 values once expanded
    assert len(data) == 9 and cached_files(tmp_path) == []


def test_a_damaged_cache_file_is_parsed_again_and_off_writes_nothing(tmp_path, monkeypatch):
    monkeypatch.setenv("CUA_BENCH_CACHE", str(tmp_path))
    load_cached("k: v\n", parse)
    (path,) = cached_files(tmp_path)
    path.write_bytes(b"{not json")
    assert load_cached("k: v\n", parse) == {"k": "v"}
    monkeypatch.setenv("CUA_BENCH_CACHE", "off")
    assert load_cached("other: 1\n", parse) == {"other": 1}
    assert cached_files(tmp_path) == [path]

"""Checkers decide success from state; near-misses must fail them."""

from __future__ import annotations

import pytest
from pydantic import ValidationError

from cua_bench.checkers import DictState, apply_setup, evaluate, parse_checker, parse_setup


def state(**files):
    return DictState(files={k.replace("__", "/"): v for k, v in files.items()})


def check(spec, st):
    parse_checker(spec)
    return evaluate(spec, st).success


def test_file_content_equals_is_lenient_about_case_and_spacing_but_not_words():
    spec = {"kind": "file_content", "path": "~/Documents/a.txt", "equals": "Call the dentist"}
    assert check(spec, DictState(files={"~/Documents/a.txt": "call  the dentist\n"}))
    assert not check(spec, DictState(files={"~/Documents/a.txt": "Call the doctor"}))
    assert not check(
        spec, DictState(files={"~/Documents/b.txt": "Call the dentist"})
    )  # wrong file name


def test_file_content_exact_match_and_positions():
    st = DictState(files={"~/x.txt": "Title\nbody text\nEnd"})
    assert check({"kind": "file_content", "path": "~/x.txt", "starts_with": "title"}, st)
    assert not check({"kind": "file_content", "path": "~/x.txt", "starts_with": "body"}, st)
    assert check({"kind": "file_content", "path": "~/x.txt", "ends_with": "end"}, st)
    assert not check(
        {"kind": "file_content", "path": "~/x.txt", "contains": "title", "match": "exact"}, st
    )
    assert check({"kind": "file_content", "path": "~/x.txt", "not_contains": ["draft", "TODO"]}, st)


def test_state_comparisons():
    st = DictState(
        state={
            "calculator": {"display": "1,234.5"},
            "system": {"sound": {"volume": 40}, "theme": "Dark"},
        }
    )
    assert check({"kind": "state", "path": "calculator.display", "value": 1234.5}, st)
    assert not check({"kind": "state", "path": "calculator.display", "value": 1234}, st)
    assert check(
        {
            "kind": "state",
            "path": "calculator.display",
            "op": "approx",
            "value": 1234,
            "tolerance": 1,
        },
        st,
    )
    assert check({"kind": "state", "path": "system.theme", "value": "dark"}, st)
    assert not check(
        {"kind": "state", "path": "system.theme", "value": "dark", "match": "exact"}, st
    )
    assert check({"kind": "state", "path": "system.sound.volume", "op": "ge", "value": 40}, st)
    assert not check({"kind": "state", "path": "system.sound.missing", "value": 40}, st)
    assert check(
        {"kind": "state", "path": "system.theme", "op": "in", "value": ["light", "dark"]}, st
    )


def test_booleans_are_not_numbers():
    st = DictState(state={"system": {"wifi": {"enabled": True}}})
    assert check({"kind": "state", "path": "system.wifi.enabled", "value": True}, st)
    assert not check({"kind": "state", "path": "system.wifi.enabled", "value": 1}, st)
    assert not check({"kind": "state", "path": "system.wifi.enabled", "value": False}, st)


def test_item_present_absent_and_count():
    st = DictState(
        state={
            "contacts": {
                "people": [{"first": "Maria", "email": "m@example.com"}, {"first": "James"}]
            }
        }
    )
    assert check(
        {
            "kind": "item",
            "collection": "contacts.people",
            "where": {"first": "maria", "email": "M@example.com"},
        },
        st,
    )
    assert not check(
        {
            "kind": "item",
            "collection": "contacts.people",
            "where": {"first": "maria", "email": "x@example.com"},
        },
        st,
    )
    assert check(
        {
            "kind": "item",
            "collection": "contacts.people",
            "where": {"first": "Omar"},
            "present": False,
        },
        st,
    )
    assert check({"kind": "item", "collection": "contacts.people", "where": {}, "count": 2}, st)
    assert check(
        {
            "kind": "item",
            "collection": "contacts.people",
            "where": {"first": {"op": "ne", "value": "Maria"}},
            "count": 1,
        },
        st,
    )


def test_combinators():
    st = DictState(files={"~/a": "x"})
    a = {"kind": "file_exists", "path": "~/a"}
    b = {"kind": "file_exists", "path": "~/b"}
    assert check({"kind": "any", "checks": [a, b]}, st)
    assert not check({"kind": "all", "checks": [a, b]}, st)
    assert check({"kind": "not", "check": b}, st)
    assert check({"kind": "file_absent", "path": "~/b"}, st)


def test_folders_exist_through_their_files():
    st = DictState(files={"~/Documents/Invoices/a.pdf": ""})
    assert check({"kind": "file_exists", "path": "~/Documents/Invoices"}, st)
    assert not check({"kind": "file_exists", "path": "~/Documents/Inv"}, st)


@pytest.mark.parametrize(
    "spec",
    [
        {"kind": "file_exists"},
        {"kind": "file_exists", "path": "Documents/a"},
        {"kind": "file_content", "path": "~/a"},
        {"kind": "state", "path": "NoNamespace", "value": 1},
        {"kind": "teleport"},
        {"kind": "all", "checks": []},
        {"kind": "file_exists", "path": "~/a", "colour": "red"},
    ],
)
def test_invalid_specs_are_rejected(spec):
    with pytest.raises(ValidationError):
        parse_checker(spec)


def test_setup_builds_the_state_a_checker_reads():
    ops = [
        {"op": "file", "path": "~/Desktop/memo.txt", "content": "draft"},
        {"op": "folder", "path": "~/Documents/Empty"},
        {"op": "state", "path": "system.appearance.theme", "value": "light"},
        {"op": "item", "collection": "reminders.items", "value": {"title": "Pay rent"}},
    ]
    parse_setup(ops)
    st = DictState()
    apply_setup(ops, st)
    assert st.file_text("~/Desktop/memo.txt") == "draft"
    assert st.file_exists("~/Documents/Empty")
    assert check({"kind": "state", "path": "system.appearance.theme", "value": "light"}, st)
    assert check(
        {"kind": "item", "collection": "reminders.items", "where": {"title": "pay rent"}}, st
    )
    with pytest.raises(ValidationError):
        parse_setup([{"op": "file", "path": "relative.txt"}])


def test_archive_checks_the_members_not_just_the_file():
    spec = {
        "kind": "archive",
        "path": "~/Documents/Receipts.zip",
        "contains": ["Receipts/a.txt", "Receipts/b.txt"],
        "only": True,
    }
    good = DictState(
        files={"~/Documents/Receipts.zip": "zip"},
        archives={"~/Documents/Receipts.zip": ["Receipts/", "./Receipts/a.txt", "Receipts\\b.txt"]},
    )
    assert check(spec, good)
    empty = DictState(
        files={"~/Documents/Receipts.zip": "zip"}, archives={"~/Documents/Receipts.zip": []}
    )
    assert not check(spec, empty)  # an archive with the right name and nothing in it
    assert not check(spec, DictState(files={"~/Documents/Receipts.zip": "zip"}))  # not an archive
    extra = DictState(
        files={"~/Documents/Receipts.zip": "zip"},
        archives={"~/Documents/Receipts.zip": ["Receipts/a.txt", "Receipts/b.txt", "c.txt"]},
    )
    assert not check(spec, extra)  # only: no other members
    assert check({**spec, "only": False}, extra)
    assert not check({**spec, "only": False, "not_contains": "c.txt"}, extra)
    assert not check({**spec, "match": "exact", "contains": ["receipts/a.txt"]}, good)


@pytest.mark.parametrize(
    "spec",
    [
        {"kind": "archive", "path": "~/a.zip"},
        {"kind": "archive", "path": "~/a.zip", "contains": []},
        {"kind": "archive", "path": "a.zip", "contains": ["x"]},
    ],
)
def test_invalid_archive_specs_are_rejected(spec):
    with pytest.raises(ValidationError):
        parse_checker(spec)


def test_sim_archives_list_their_members():
    from cua_bench.envs.sim.fs import archive_members, archive_text

    text = archive_text("zip", ["Receipts/a.txt", "Receipts/b c, d.txt"])
    assert archive_members(text) == ["Receipts/a.txt", "Receipts/b c, d.txt"]
    assert archive_members("zip archive") is None and archive_members(None) is None

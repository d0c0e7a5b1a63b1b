"""The checker, phrasing and menu-path lints: each fails on a bad toy template and
passes on the shipped catalog."""

from __future__ import annotations

import pytest

from cua_bench.envs.sim.menu_lint import lint_menu_paths, quoted_paths
from cua_bench.tasks import check_generated, generate_detailed, load_catalog
from cua_bench.tasks.checker_lint import lint_checkers, lint_slot_use

from conftest import make_catalog


def toy(app: str, bad: str) -> str:
    """An ``app`` template file: 14 plain templates and the ``bad`` one."""
    body = [f"app: {app}", "templates:"]
    for i in range(14):
        vals = ", ".join(f"v{i}x{j}" for j in range(5))
        body += [
            f"  - id: t{i}",
            f"    text: ['Write {{title}} number {i} in {{app}}', 'In {{app}}, write {{title}} ({i})']",
            f"    slots: {{title: {{values: [{vals}]}}}}",
            f"    checker: {{kind: state, path: {app}.title, value: '{{title}}'}}",
        ]
    return "\n".join(body) + "\n" + bad


def toy_rules(tmp_path, app: str, bad: str) -> set[str]:
    cat = load_catalog(make_catalog(tmp_path / "cat", {app: toy(app, bad)}))
    generated = generate_detailed(cat)
    return {p.rule for p in check_generated(cat, generated, full=False) if p.template == "bad"}


ARCHIVE_BAD = """
  - id: bad
    text: ['Zip the {folder} folder into {folder}.zip in Documents with {app}.']
    slots: {folder: {values: [Receipts, Drafts, Photos, Taxes, Travel, Music]}}
    checker: {kind: file_exists, path: "~/Documents/{folder}.zip"}
"""
ARCHIVE_GOOD = """
  - id: bad
    text: ['Zip the {folder} folder into {folder}.zip in Documents with {app}.']
    slots: {folder: {values: [Receipts, Drafts, Photos, Taxes, Travel, Music]}}
    checker:
      kind: all
      checks:
        - {kind: file_exists, path: "~/Documents/{folder}.zip"}
        - {kind: archive, path: "~/Documents/{folder}.zip", contains: ["{folder}/a.txt"]}
"""
ARCHIVE_ITEM_BAD = """
  - id: bad
    text: ['Compress {folder} into {folder}.7z with {app}.']
    slots: {folder: {values: [Receipts, Drafts, Photos, Taxes, Travel, Music]}}
    checker: {kind: item, collection: archive_manager.archives, where: {path: "~/{folder}.7z"}}
"""
UNCHANGED_BAD = """
  - id: bad
    text: ['Favorite {photo} in {app} and leave the other photos as they are.']
    slots: {photo: {values: [a.jpg, b.jpg, c.jpg, d.jpg, e.jpg, f.jpg]}}
    checker: {kind: item, collection: photos.library, where: {name: "{photo}", favorite: true}}
"""
UNCHANGED_GOOD = """
  - id: bad
    text: ['Favorite {photo} in {app} and leave the other photos as they are.']
    slots: {photo: {values: [a.jpg, b.jpg, c.jpg, d.jpg, e.jpg, f.jpg]}}
    checker:
      kind: all
      checks:
        - {kind: item, collection: photos.library, where: {name: "{photo}", favorite: true}}
        - {kind: item, collection: photos.library, where: {}, count: 3}
"""
CONTRADICTION_BAD = """
  - id: bad
    text:
      - 'Update {file} with {app} so it also holds notes.txt.'
      - 'Put notes.txt into {file}. {app} cannot edit archives, so re-create {file}.'
    slots: {file: {values: [a.zip, b.zip, c.zip, d.zip, e.zip, f.zip]}}
    checker: {kind: item, collection: archive_manager.archives, where: {path: "~/{file}", entries: [notes.txt]}}
"""
CONTRADICTION_GOOD = """
  - id: bad
    text:
      - '{file} should also hold notes.txt; use {app}.'
      - 'Put notes.txt into {file}. {app} cannot edit archives, so re-create {file}.'
    slots: {file: {values: [a.zip, b.zip, c.zip, d.zip, e.zip, f.zip]}}
    checker: {kind: item, collection: archive_manager.archives, where: {path: "~/{file}", entries: [notes.txt]}}
"""

UNCHECKED_BAD = """
  - id: bad
    text: ['Capture {area} and save it as {name}.png with {app}.']
    slots:
      area: {values: [the clock, the dock, the title bar]}
      name: {values: [a, b, c, d, e, f]}
    checker: {kind: file_exists, path: "~/Pictures/{name}.png"}
"""
UNCHECKED_GOOD = """
  - id: bad
    text: ['Capture {area.text} and save it as {name}.png with {app}.']
    slots:
      area: {values: [{id: clock, text: the clock}, {id: dock, text: the dock}]}
      name: {values: [a, b, c, d, e, f]}
      path: {derive: "'~/Pictures/' + name + '.png'"}
    checker: {kind: item, collection: screenshot.captures, where: {area: "{area.id}", path: "{path}"}}
"""


@pytest.mark.parametrize(
    ("app", "bad", "good", "rule"),
    [
        ("terminal", ARCHIVE_BAD, ARCHIVE_GOOD, "archive_content"),
        ("archive_manager", ARCHIVE_ITEM_BAD, None, "archive_content"),
        ("photos", UNCHANGED_BAD, UNCHANGED_GOOD, "unchanged"),
        ("archive_manager", CONTRADICTION_BAD, CONTRADICTION_GOOD, "contradiction"),
        ("screenshot", UNCHECKED_BAD, UNCHECKED_GOOD, "unchecked_slot"),
    ],
)
def test_checker_lints_fail_on_a_bad_toy_template(tmp_path, app, bad, good, rule):
    assert rule in toy_rules(tmp_path / "bad", app, bad)
    if good is not None:
        assert rule not in toy_rules(tmp_path / "good", app, good)


def test_checker_lints_pass_on_the_shipped_catalog(catalog, generated):
    assert lint_checkers(generated) == []
    problems = lint_slot_use(catalog)
    assert problems == [], "\n".join(map(str, problems))


def test_a_context_slot_entry_that_no_longer_applies_is_reported(tmp_path, monkeypatch):
    from cua_bench.tasks import checker_lint

    cat = load_catalog(make_catalog(tmp_path / "cat", {"screenshot": toy("screenshot", "")}))
    monkeypatch.setitem(checker_lint.CONTEXT_SLOTS, ("screenshot", "t0", "title"), "stale")
    assert [p.message for p in lint_slot_use(cat)] == [
        "CONTEXT_SLOTS lists slot 'title', which is now checked or gone"
    ]


def test_quoted_paths_split_runs_of_menu_segments():
    paths = quoted_paths("Turn on the ruler with Format > Text > Show Ruler, then File > Save.")
    assert paths[0] == ("Turn on the ruler with Format", ["Text", "Show Ruler, then File"])
    assert paths[1][1] == ["Save."]


MENU_BAD = """
  - id: bad
    text: ['In {app}, open {file} and choose View > Ruler Guides.']
    slots: {file: {values: [a.txt, b.txt, c.txt, d.txt, e.txt, f.txt]}}
    checker: {kind: state, path: text_editor.title, value: '{file}'}
"""
MENU_GOOD = """
  - id: bad
    text:
      - macos: 'In {app}, open {file} and choose Format > Text > Show Ruler.'
        windows: 'In {app}, open {file} and choose View > Status Bar.'
        linux: 'In {app}, open {file} and choose View > Show Line Numbers.'
    slots: {file: {values: [a.txt, b.txt, c.txt, d.txt, e.txt, f.txt]}}
    checker: {kind: state, path: text_editor.title, value: '{file}'}
"""


def _menu_problems(tmp_path, bad: str):
    cat = load_catalog(make_catalog(tmp_path / "cat", {"text_editor": toy("text_editor", bad)}))
    tasks = [g.task for g in generate_detailed(cat) if g.task.template_id == "bad"]
    return lint_menu_paths(tasks)


def test_menu_path_lint_fails_on_a_path_the_sim_lacks(tmp_path):
    problems = _menu_problems(tmp_path / "bad", MENU_BAD)
    assert {p.os for p in problems} == {"macos", "windows", "linux"}, problems
    assert all(p.rule == "menu_path" and "Ruler Guides" in p.message for p in problems)
    assert _menu_problems(tmp_path / "good", MENU_GOOD) == []


def test_menu_path_lint_passes_on_the_shipped_catalog(generated):
    assert lint_menu_paths(g.task for g in generated) == []

"""Slot values that belong together are drawn together: the coherence lint on toy and
real catalogs, and the stories of real generated tasks (a mail's subject and body, a
note's title and text, a file's name and content, a document and its folder)."""

from __future__ import annotations

import shutil

import pytest

from cua_bench.tasks import check_generated, load_catalog
from cua_bench.tasks.coherence_lint import CoherenceRule, lint_coherence, load_rules

from conftest import SHIPPED, make_catalog

APPS = """
apps:
  - {id: notes, row: 1, category: productivity, names: {macos: Notes, windows: OneNote, linux: Gnote}}
"""


def toy(tmp_path, slots: str, text: str, checked: str = "{subject}"):
    """A one-app catalog with the shipped coherence rules and one template."""
    body = f"""
app: notes
templates:
  - id: t0
    text: '{text}'
    slots: {slots}
    checker: {{kind: item, collection: notes.notes, where: {{title: '{checked}'}}}}
"""
    root = make_catalog(tmp_path / "cat", {"notes": body}, apps_yaml=APPS)
    shutil.copy(SHIPPED / "coherence_lint.yaml", root / "coherence_lint.yaml")
    return load_catalog(root)


def test_independent_subject_and_body_pools_are_flagged(tmp_path):
    cat = toy(
        tmp_path,
        "{subject: {pool: email_subjects}, body: {pool: sentences}}",
        "Write {subject}: {body}",
    )
    problems = lint_coherence(cat, check_names=False)
    assert [(p.rule, p.app, p.template) for p in problems] == [("coherence", "notes", "t0")]
    assert "mail-subject-text" in problems[0].message
    assert "email_subjects and sentences" in problems[0].message
    # check_generated reports it with the other quality rules
    assert any(p.rule == "coherence" for p in check_generated(cat, [], full=False))


def test_a_hidden_slot_counts_and_folders_must_fit(tmp_path):
    cat = toy(
        tmp_path,
        "{subject: {pool: pdf_files}, where: {pool: work_folders, hidden: true}}",
        "Move {subject}",
        checked="{where}/{subject}",
    )
    assert [
        p.message.split("(rule ")[1].split(":")[0] for p in lint_coherence(cat, check_names=False)
    ] == ["file-folder"]


def test_one_record_and_one_group_pass(tmp_path):
    cat = toy(
        tmp_path,
        "{mail: {pool: mails}, subject: {derive: mail.subject}, body: {derive: mail.body}}",
        "Write {subject}: {body}",
    )
    assert lint_coherence(cat, check_names=False) == []
    two_notes = toy(
        tmp_path / "b",
        "{subject: {pool: short_notes}, other: {pool: short_notes}}",
        "Stick {subject} and {other}",
    )
    assert lint_coherence(two_notes, check_names=False) == []


def test_a_rule_naming_no_pool_is_reported(tmp_path):
    cat = toy(tmp_path, "{subject: {pool: headings}}", "Write {subject}")
    rule = CoherenceRule(id="typo", message="m", groups=[["headings"], ["sentencez"]])
    problems = lint_coherence(cat, [rule])  # check_names: the default
    assert len(problems) == 1 and "'sentencez'" in problems[0].message


def test_the_shipped_catalog_passes(catalog):
    assert load_rules(catalog.root), "tasks/coherence_lint.yaml has rules"
    problems = lint_coherence(catalog)
    assert not problems, "\n".join(map(str, problems))


# ------------------------------------------------------------- real generated tasks


def by(catalog, pool: str, key: str) -> dict[str, dict]:
    return {r[key]: r for r in catalog.shared_pools[pool]}


def tasks_of(generated, app: str):
    return [g.task for g in generated if g.task.app == app]


def test_every_mail_tells_one_story(catalog, generated):
    mails = by(catalog, "mails", "subject")
    fields = {"sentence": "body", "note": "body", "body": "body", "reply": "reply"}
    seen = 0
    for t in tasks_of(generated, "mail"):
        p = t.params
        if "subject" not in p:
            continue
        seen += 1
        rec = mails.get(p["subject"])
        assert rec is not None, f"{t.task_id}: subject {p['subject']!r} is in no mails record"
        for key, field in fields.items():
            if key in p:
                assert p[key] == rec[field], (t.task_id, key)
        if t.template_id == "save_attachment":
            assert p["file"] == rec["attachment"], t.task_id
        if t.template_id == "move_to_folder":
            assert p["folder"] == rec["folder"], t.task_id
    assert seen >= 30


def test_every_note_title_fits_its_text_and_folder(catalog, generated):
    pages = by(catalog, "note_pages", "title")
    seen = 0
    for t in tasks_of(generated, "notes"):
        p = t.params
        rec = pages.get(p.get("title"))
        if rec is None or "note" not in p:
            continue
        seen += 1
        for key, field in {"sentence": "body", "body": "body", "line": "more"}.items():
            if key in p:
                assert p[key] == rec[field], (t.task_id, key)
        if t.template_id in ("note_in_folder", "move_note"):
            assert p.get("folder", p.get("to_folder")) == rec["folder"], t.task_id
        if "other" in p:
            assert p["other_body"] == pages[p["other"]]["body"], t.task_id
    assert seen >= 20


@pytest.mark.parametrize("app", ["text_editor", "notes", "sticky_notes"])
def test_every_text_file_holds_what_its_name_says(catalog, generated, app):
    docs = by(catalog, "text_docs", "name")
    seen = 0
    for t in tasks_of(generated, app):
        p = t.params
        name = p.get("file", p.get("src"))
        if name not in docs or "doc" not in p:
            continue
        seen += 1
        rec = docs[name]
        for key, field in {"sentence": "content", "body": "content", "heading": "heading"}.items():
            if key in p:
                assert p[key] == rec[field], (t.task_id, key)
    assert seen >= 3


def test_every_moved_document_lands_in_a_folder_that_fits(catalog, generated):
    filed = by(catalog, "filed_documents", "file")
    moves = [t for t in tasks_of(generated, "file_manager") if t.template_id == "move_file"]
    assert moves
    for t in moves:
        assert filed[t.params["file"]]["folder"] == t.params["dest"], t.task_id


def test_every_revision_record_is_its_text_with_the_word_replaced(catalog):
    for rec in catalog.shared_pools["revisions"]:
        old, new = str(rec["old"]), str(rec["new"])
        assert rec["before"].count(old) >= 2, rec["title"]  # "every" means more than one
        assert rec["after"] == rec["before"].replace(old, new), rec["title"]
        assert old.casefold() not in rec["title"].casefold(), rec["title"]


@pytest.mark.parametrize(
    ("app", "template"), [("notes", "replace_text"), ("text_editor", "replace_word")]
)
def test_replace_tasks_seed_the_text_their_title_and_file_name_say(
    catalog, generated, app, template
):
    revisions = by(catalog, "revisions", "title")
    tasks = [t for t in tasks_of(generated, app) if t.template_id == template]
    assert tasks
    for t in tasks:
        rec = revisions[t.params["pair"]["title"]]
        assert t.params.get("title", rec["title"]) == rec["title"], t.task_id
        assert t.params.get("file", rec["file"]) == rec["file"], t.task_id
        assert rec["before"] in str(t.setup) and rec["after"] in str(t.checker), t.task_id

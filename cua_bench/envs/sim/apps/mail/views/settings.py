"""Mail's dialog forms: the settings dialog (its tabs: General, Rules, Signature as each
look names them, with Cancel and OK), the rule editor and the New Folder form. Each
edits its dialog's ``values``; what OK does is the app's."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from cua_bench.envs.sim.apps.mail.data import CHECK_OPTIONS, ME
from cua_bench.envs.sim.apps.mail.views.commands import MailCommands
from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.widgets import (
    Button,
    Checkbox,
    Dropdown,
    Label,
    ListView,
    Panel,
    Row,
    Tabs,
    TextField,
    Widget,
)
from cua_bench.envs.sim.window import Window


def settings(
    mail: MailCommands,
    dlg: Window,
    tabs: list[tuple[str, str]],
    ok: Callable[[], None],
    cancel: Callable[[], None],
) -> Widget:
    """The settings dialog: the tab strip, the open tab's page, Cancel and OK."""
    v = dlg.data["values"]
    c = dlg.content()
    kind = dict(tabs)[v["tab"]]
    widgets: list[Widget] = [
        Tabs(
            "settings.tabs",
            Rect(20, c.y + 10, c.w - 40, 30),
            [lbl for lbl, _ in tabs],
            v["tab"],
            lambda t: v.__setitem__("tab", t),
        )
    ]
    body = Rect(20, c.y + 56, c.w - 40, c.h - 110)
    widgets += {
        "general": general_tab,
        "rules": rules_tab,
        "signature": signature_tab,
    }[kind](mail, dlg, body, v)
    labels = dlg.theme.labels
    widgets += [
        Button(
            "settings.cancel",
            Rect(c.w - 220, c.bottom - 44, 96, 30),
            labels["cancel"],
            cancel,
        ),
        Button(
            "settings.ok",
            Rect(c.w - 116, c.bottom - 44, 96, 30),
            labels["ok"],
            ok,
            primary=True,
        ),
    ]
    return Panel("settings", c, widgets)


def general_tab(mail: MailCommands, dlg: Window, r: Rect, v: dict[str, Any]) -> list[Widget]:
    return [
        Label("settings.check_label", Rect(r.x, r.y, 200, 28), "Check for new messages:"),
        Dropdown(
            "settings.check",
            Rect(r.x + 210, r.y, 200, 28),
            CHECK_OPTIONS,
            v["check"],
            lambda o: v.__setitem__("check", o),
        ),
        Checkbox(
            "settings.sound",
            Rect(r.x, r.y + 44, 320, 28),
            "Play a sound when new messages arrive",
            v["sound"],
            lambda on: v.__setitem__("sound", on),
        ),
        Label(
            "settings.account",
            Rect(r.x, r.y + 88, r.w, 28),
            f"Account: {ME}",
            color=dlg.theme.color("muted"),
        ),
    ]


def rules_tab(mail: MailCommands, dlg: Window, r: Rect, v: dict[str, Any]) -> list[Widget]:
    w = mail.words
    rows = [
        Row(str(i), [rule.get("name", ""), rule.get("from", ""), rule.get("folder", "")])
        for i, rule in enumerate(mail.rules)
    ]
    list_h = r.h - 44

    return [
        ListView(
            "rules.list",
            Rect(r.x, r.y, r.w, list_h),
            rows,
            selected=v.get("rule"),
            on_select=lambda k: v.__setitem__("rule", k),
            columns=[("Name", 200), ("From", 220), ("Move to", r.w - 420)],
            empty_text="No rules yet.",
        ),
        Button(
            "rules.add",
            Rect(r.x, r.y + list_h + 10, 110, 28),
            w["rule_add"],
            lambda: mail.rule_dialog(dlg),
        ),
        Button(
            "rules.remove",
            Rect(r.x + 120, r.y + list_h + 10, 90, 28),
            w["rule_remove"],
            lambda: mail.remove_rule(v),
        ),
        Button(
            "rules.run",
            Rect(r.x + 220, r.y + list_h + 10, 130, 28),
            w["rule_run"],
            mail.apply_rules,
        ),
    ]


def signature_tab(mail: MailCommands, dlg: Window, r: Rect, v: dict[str, Any]) -> list[Widget]:
    return [
        Label("settings.signature_label", Rect(r.x, r.y, r.w, 24), mail.words["signature"]),
        TextField(
            "settings.signature",
            Rect(r.x, r.y + 30, r.w, 150),
            v["signature"],
            lambda t: v.__setitem__("signature", t),
            multiline=True,
            wrap=True,
        ),
        Label(
            "settings.signature_note",
            Rect(r.x, r.y + 190, r.w, 24),
            "New messages, replies and forwards end with this signature.",
            color=dlg.theme.color("muted"),
        ),
    ]


def rule_form(dlg: Window, c: Rect, w: dict[str, str], targets: list[str]) -> list[Widget]:
    """The rule editor: name, sender and the folder to move its mail to."""
    v = dlg.data["values"]
    return [
        Label("rule.name_label", Rect(20, c.y + 16, 140, 28), w["rule_name"]),
        TextField(
            "rule.name",
            Rect(170, c.y + 16, c.w - 190, 28),
            v["name"],
            lambda t: v.__setitem__("name", t),
        ),
        Label("rule.from_label", Rect(20, c.y + 56, 140, 28), w["rule_from"]),
        TextField(
            "rule.from",
            Rect(170, c.y + 56, c.w - 190, 28),
            v["from"],
            lambda t: v.__setitem__("from", t),
        ),
        Label("rule.folder_label", Rect(20, c.y + 96, 140, 28), w["rule_folder"]),
        Dropdown(
            "rule.folder",
            Rect(170, c.y + 96, c.w - 190, 28),
            targets,
            v["folder"],
            lambda o: v.__setitem__("folder", o),
        ),
    ]


def folder_form(dlg: Window, c: Rect, where: str, location: str) -> list[Widget]:
    """The New Folder form: the name (Return submits) and where it goes."""
    v = dlg.data["values"]
    return [
        Label("folder.name_label", Rect(20, c.y + 16, 100, 28), "Name:"),
        TextField(
            "folder.name",
            Rect(130, c.y + 16, c.w - 150, 28),
            v["name"],
            lambda t: v.__setitem__("name", t),
            on_submit=lambda: dlg.data["submit"](),
        ),
        Label("folder.where_label", Rect(20, c.y + 56, 100, 28), where),
        Dropdown(
            "folder.where",
            Rect(130, c.y + 56, c.w - 150, 28),
            [location],
            location,
            lambda o: None,
        ),
    ]

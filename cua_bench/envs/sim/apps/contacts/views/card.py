"""The shown card: avatar, name, work line and the filled-in fields, with each look's
buttons (Edit; People's Link and …; GNOME Contacts' ⋮), and People's Link form."""

from __future__ import annotations

from typing import Any

from cua_bench.envs.sim.apps.contacts.data import LABELS
from cua_bench.envs.sim.apps.contacts.fields import show_date, val
from cua_bench.envs.sim.apps.contacts.views.commands import ContactsCommands
from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.widgets import Button, Label, ListView, MenuItem, Panel, Row, Widget
from cua_bench.envs.sim.window import Window


def card_pane(cmd: ContactsCommands, win: Window, r: Rect) -> list[Widget]:
    theme = cmd.theme_name
    sel = win.data.get("selected") or []
    person = cmd.shown_person(win)
    out: list[Widget] = []
    muted = win.theme.color("muted")
    if person is None:
        checked = win.data.get("checked") or []
        if cmd.theme_name == "linux" and win.data.get("select_mode"):
            text = f"{len(checked)} selected"
        elif len(sel) > 1:
            text = f"{len(sel)} cards selected"
        else:
            text = "No Contact Selected"
        out.append(
            Label(
                "card.empty",
                Rect(r.x, r.y + r.h // 2 - 20, r.w, 28),
                text,
                color=muted,
                size=16,
                align="center",
            )
        )
    else:
        out += card_header(cmd, win, person, r)
        y = r.y + 110
        labels = LABELS[theme]
        for f in ("phone", "email", "address", "birthday", "nickname", "website", "notes"):
            value = val(person, f)
            if not value:
                continue
            shown = show_date(value) if f == "birthday" else value.replace("\n", " · ")
            out.append(
                Label(
                    f"card.{f}_label",
                    Rect(r.x + 20, y, 110, 26),
                    labels[f],
                    color=muted,
                    align="right" if theme == "macos" else "left",
                )
            )
            out.append(Label(f"card.{f}", Rect(r.x + 140, y, r.w - 160, 26), shown))
            y += 30
    out += card_buttons(cmd, win, r, person)
    return out


def card_header(
    cmd: ContactsCommands, win: Window, person: dict[str, Any], r: Rect
) -> list[Widget]:
    initials = "".join(val(person, f)[:1] for f in ("first", "last")).upper() or "?"
    work = " · ".join(val(person, f) for f in ("title", "company") if val(person, f))
    nick = f"“{person['nickname']}”" if person.get("nickname") else ""
    return [
        Panel(
            "card.avatar",
            Rect(r.x + 24, r.y + 22, 64, 64),
            [
                Label(
                    "card.initials",
                    Rect(r.x + 24, r.y + 22, 64, 64),
                    initials,
                    color=(255, 255, 255),
                    size=22,
                    bold=True,
                    align="center",
                ),
            ],
            color=(150, 156, 170),
            radius=32,
        ),
        Label(
            "card.name",
            Rect(r.x + 104, r.y + 28, r.w - 130, 30),
            cmd.display_name(person),
            size=20,
            bold=True,
        ),
        Label(
            "card.work",
            Rect(r.x + 104, r.y + 60, r.w - 130, 22),
            " ".join(x for x in (nick, work) if x),
            color=win.theme.color("muted"),
        ),
    ]


def card_buttons(
    cmd: ContactsCommands, win: Window, r: Rect, person: dict[str, Any] | None
) -> list[Widget]:
    theme = cmd.theme_name
    if theme == "macos":
        bar = Rect(r.x, r.bottom - 44, r.w, 44)
        return [
            Button(
                "contacts.new",
                Rect(bar.x + 12, bar.y + 8, 34, 28),
                "+",
                lambda: cmd.new_contact(win),
            ),
            Button(
                "contacts.edit",
                Rect(bar.x + 56, bar.y + 8, 70, 28),
                "Edit",
                lambda: cmd.start_edit(win),
                enabled=person is not None,
            ),
        ]
    if person is None:
        return []
    if theme == "windows":
        more = Rect(r.right - 48, r.y + 12, 36, 28)
        return [
            Button(
                "contacts.edit",
                Rect(r.right - 186, r.y + 12, 64, 28),
                "Edit",
                lambda: cmd.start_edit(win),
            ),
            Button(
                "contacts.link",
                Rect(r.right - 116, r.y + 12, 62, 28),
                "Link",
                lambda: cmd.link_dialog(win),
            ),
            Button(
                "contacts.card_more",
                more,
                "…",
                lambda: cmd.popup_below(
                    win, more, [MenuItem("Delete", action=lambda: cmd.ask_delete(win))], "card"
                ),
            ),
        ]
    more = Rect(r.right - 48, r.y + 12, 36, 28)
    return [
        Button(
            "contacts.edit",
            Rect(r.right - 120, r.y + 12, 64, 28),
            "Edit",
            lambda: cmd.start_edit(win),
        ),
        Button(
            "contacts.card_more",
            more,
            "⋮",
            lambda: cmd.popup_below(
                win,
                more,
                [MenuItem("Delete Contact", action=lambda: cmd.ask_delete(win))],
                "card",
            ),
        ),
    ]


def link_form(cmd: ContactsCommands, dlg: Window, c: Rect, person: dict[str, Any]) -> list[Widget]:
    """People's Link dialog: the cards ``person`` can be joined to."""
    v = dlg.data["values"]
    rows = [  # the cards there are now (the list is built again on every change)
        Row(cmd.key_of(p), [cmd.display_name(p), val(p, "email") or val(p, "phone")])
        for p in cmd.sorted_people()
        if p is not person
    ]
    return [
        Label(
            "link.prompt",
            Rect(20, c.y + 12, c.w - 40, 24),
            f"Choose a contact to link with {cmd.display_name(person)}",
        ),
        ListView(
            "link.list",
            Rect(20, c.y + 44, c.w - 40, c.h - 110),
            rows,
            selected=v.get("key"),
            on_select=lambda k: v.__setitem__("key", k),
            columns=[("Name", 200), ("Details", 240)],
        ),
    ]

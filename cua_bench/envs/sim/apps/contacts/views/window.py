"""The main window: the list column (People's heading, GNOME Contacts' selection mode,
the search field, the contact list) beside the shown card, its Edit form or People's
settings pane; and the macOS settings window."""

from __future__ import annotations

from cua_bench.envs.sim.apps.contacts.fields import matches
from cua_bench.envs.sim.apps.contacts.views.card import card_pane
from cua_bench.envs.sim.apps.contacts.views.commands import ContactsCommands
from cua_bench.envs.sim.apps.contacts.views.edit import edit_pane
from cua_bench.envs.sim.apps.contacts.views.settings import settings_pane, settings_window
from cua_bench.envs.sim.apps.contacts.widgets import ContactList
from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.widgets import Button, Label, MenuItem, Panel, Row, TextField, Widget
from cua_bench.envs.sim.window import Window


def build(cmd: ContactsCommands, win: Window) -> Widget:
    c = win.content()
    if win.data.get("kind") == "settings":
        return settings_window(cmd, win, c)
    list_w = 270
    left = Rect(c.x, c.y, list_w, c.h)
    right = Rect(c.x + list_w + 1, c.y, c.w - list_w - 1, c.h)
    children: list[Widget] = [
        Panel(
            "contacts.sidebar",
            left,
            list_column(cmd, win, left),
            color=win.theme.color("sidebar"),
        ),
        Panel(
            "contacts.divider",
            Rect(left.right, c.y, 1, c.h),
            color=win.theme.color("field_border"),
        ),
    ]
    if cmd.theme_name == "windows" and win.data.get("pane") == "settings":
        children.append(Panel("contacts.settings", right, settings_pane(cmd, win, right)))
    elif win.data.get("draft") is not None:
        children.append(Panel("contacts.editor", right, edit_pane(cmd, win, right)))
    else:
        children.append(Panel("contacts.card", right, card_pane(cmd, win, right)))
    return Panel("contacts", c, children)


def list_column(cmd: ContactsCommands, win: Window, r: Rect) -> list[Widget]:
    theme = cmd.theme_name
    data = win.data
    out: list[Widget] = []
    y = r.y + 8
    if theme == "windows":
        out.append(
            Label("contacts.heading", Rect(r.x + 12, y, 120, 28), "Contacts", bold=True, size=16)
        )
        out.append(
            Button(
                "contacts.new",
                Rect(r.right - 84, y, 34, 28),
                "+",
                lambda: cmd.new_contact(win),
            )
        )
        more = Rect(r.right - 44, y, 34, 28)
        out.append(
            Button(
                "contacts.more",
                more,
                "…",
                lambda: cmd.popup_below(
                    win,
                    more,
                    [MenuItem("Settings", action=lambda: cmd.show_pane(win, "settings"))],
                    "more",
                ),
            )
        )
        y += 36
    elif theme == "linux":
        out.append(
            Button("contacts.new", Rect(r.x + 8, y, 34, 28), "+", lambda: cmd.new_contact(win))
        )
        label = "Cancel" if data.get("select_mode") else "Select"
        out.append(
            Button(
                "contacts.select",
                Rect(r.right - 78, y, 70, 28),
                label,
                lambda: cmd.toggle_select_mode(win),
            )
        )
        y += 36

    def search(text: str) -> None:
        data["query"] = text

    placeholder = "Search" if theme != "linux" else "Search contacts"
    out.append(
        TextField(
            "contacts.search",
            Rect(r.x + 8, y, r.w - 16, 28),
            data.get("query", ""),
            search,
            placeholder=placeholder,
        )
    )
    y += 36
    bottom = r.bottom - (44 if theme == "linux" and data.get("select_mode") else 0)
    out.append(contact_list(cmd, win, Rect(r.x, y, r.w, bottom - y)))
    if theme == "linux" and data.get("select_mode"):
        checked = data.get("checked") or []
        bar = Rect(r.x, bottom, r.w, 44)
        out.append(
            Panel(
                "contacts.action_bar",
                bar,
                [
                    Button(
                        "contacts.link",
                        Rect(bar.x + 8, bar.y + 8, 80, 28),
                        "Link",
                        lambda: cmd.merge(win, list(checked)),
                        enabled=len(checked) >= 2,
                    ),
                    Button(
                        "contacts.delete_selected",
                        Rect(bar.right - 88, bar.y + 8, 80, 28),
                        "Delete",
                        lambda: cmd.ask_delete(win, list(checked)),
                        enabled=bool(checked),
                    ),
                ],
                color=win.theme.color("sidebar"),
            )
        )
    return out


def contact_list(cmd: ContactsCommands, win: Window, r: Rect) -> Widget:
    data = win.data
    query = data.get("query", "")
    shown = [p for p in cmd.sorted_people() if matches(p, query)]
    select_mode = cmd.theme_name == "linux" and data.get("select_mode")
    checked = data.get("checked") or []
    rows = [
        Row(
            cmd.key_of(p),
            [cmd.display_name(p)],
            icon=("☑" if any(p is q for q in checked) else "☐") if select_mode else None,
        )
        for p in shown
    ]
    sel = data.get("selected") or []

    def on_select(key: str) -> None:
        person = cmd.person_at(key)
        if person is None:
            return
        if select_mode:
            cmd.toggle_checked(win, person)
        else:
            cmd.select(win, person)

    def on_pick(key: str) -> None:
        person = cmd.person_at(key)
        if person is not None:
            cmd.pick(win, person)

    return ContactList(
        "contacts.list",
        r,
        rows,
        selected=cmd.key_of(sel[0]) if sel and not select_mode else None,
        on_select=on_select,
        picked=[cmd.key_of(p) for p in sel[1:]],
        on_pick=on_pick if cmd.theme_name == "macos" else None,
        on_delete=(lambda: cmd.ask_delete(win)) if cmd.theme_name != "linux" else None,
        row_height=28,
        empty_text="No Results" if query else "No Contacts",
    )

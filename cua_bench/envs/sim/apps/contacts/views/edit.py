"""The Edit form: a text field per card field (street and city for the address; month,
day and year for a birthday outside macOS), the optional fields once added, Add Field,
and Cancel / Done (Save in People). Typing edits the window's draft only."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from cua_bench.envs.sim.apps.contacts.data import ADD_FIELD, COMMIT, LABELS, MONTHS, OPTIONAL
from cua_bench.envs.sim.apps.contacts.views.commands import ContactsCommands
from cua_bench.envs.sim.apps.contacts.views.menus import add_field_items
from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.widgets import Button, Dropdown, Label, TextField, Widget
from cua_bench.envs.sim.window import Window


def edit_pane(cmd: ContactsCommands, win: Window, r: Rect) -> list[Widget]:
    theme = cmd.theme_name
    draft = win.data["draft"]
    labels = LABELS[theme]
    shown = win.data.get("shown") or []
    muted = win.theme.color("muted")
    out: list[Widget] = []
    top = r.y + (56 if theme == "linux" else 16)
    lx, fx = r.x + 16, r.x + 140
    fw = r.w - 160
    y = top

    def setter(key: str) -> Callable[[str], None]:
        return lambda text: draft.__setitem__(key, text)

    def field(key: str, label: str, rect: Rect, placeholder: str = "", **kw: Any) -> None:
        out.append(
            TextField(
                f"edit.{key}",
                rect,
                draft.get(key, ""),
                setter(key),
                placeholder=placeholder,
                **kw,
            )
        )

    def row_label(key: str, label: str) -> None:
        out.append(
            Label(
                f"edit.{key}_label",
                Rect(lx, y, 114, 26),
                label,
                color=muted,
                align="right" if theme == "macos" else "left",
            )
        )

    order = [
        "first",
        "last",
        "company",
        "title",
        "phone",
        "email",
        "address",
        "birthday",
        "nickname",
        "website",
        "notes",
    ]
    for f in order:
        if f in OPTIONAL and f not in shown:
            continue
        row_label(f, labels[f])
        if f == "address":
            sw = int(fw * 0.6)
            field("street", "Street", Rect(fx, y, sw - 6, 26), "Street")
            field("city", "City", Rect(fx + sw, y, fw - sw, 26), "City")
        elif f == "birthday" and theme != "macos":
            out.append(
                Dropdown(
                    "edit.bmonth",
                    Rect(fx, y, 130, 26),
                    MONTHS,
                    draft.get("bmonth") or None,
                    setter("bmonth"),
                )
            )
            field("bday", "Day", Rect(fx + 138, y, 56, 26), "Day")
            field("byear", "Year", Rect(fx + 202, y, 80, 26), "Year")
        elif f == "notes":
            field("notes", labels[f], Rect(fx, y, fw, 58), multiline=True)
            y += 32
        else:
            field(f, labels[f], Rect(fx, y, fw, 26), labels[f] if theme == "macos" else "")
        y += 32
    if theme != "macos":
        add = Rect(fx, y + 4, 130, 28)
        out.append(
            Button(
                "edit.add_field",
                add,
                ADD_FIELD[theme],
                lambda: cmd.popup_below(win, add, add_field_items(cmd, win), "add_field"),
            )
        )
    out += edit_buttons(cmd, win, r)
    if win.focus_id is None:
        win.focus_id = "edit.first"
    return out


def edit_buttons(cmd: ContactsCommands, win: Window, r: Rect) -> list[Widget]:
    theme = cmd.theme_name
    commit = COMMIT[theme]
    if theme == "macos":
        bar = Rect(r.x, r.bottom - 44, r.w, 44)
        return [
            Button(
                "contacts.cancel",
                Rect(bar.x + 12, bar.y + 8, 80, 28),
                "Cancel",
                lambda: cmd.cancel_edit(win),
            ),
            Button(
                "contacts.done",
                Rect(bar.x + 100, bar.y + 8, 70, 28),
                commit,
                lambda: cmd.commit_edit(win),
                primary=True,
            ),
        ]
    if theme == "windows":
        return [
            Button(
                "contacts.done",
                Rect(r.right - 196, r.bottom - 44, 88, 30),
                commit,
                lambda: cmd.commit_edit(win),
                primary=True,
            ),
            Button(
                "contacts.cancel",
                Rect(r.right - 100, r.bottom - 44, 88, 30),
                "Cancel",
                lambda: cmd.cancel_edit(win),
            ),
        ]
    return [
        Button(
            "contacts.cancel",
            Rect(r.x + 12, r.y + 12, 80, 30),
            "Cancel",
            lambda: cmd.cancel_edit(win),
        ),
        Button(
            "contacts.done",
            Rect(r.right - 92, r.y + 12, 80, 30),
            commit,
            lambda: cmd.commit_edit(win),
            primary=True,
        ),
    ]

"""The message viewer: toolbar with the search field, folder sidebar, message list and
reading pane, built from the mailbox and what the viewer window shows (its ``data``:
folder, selected message, search)."""

from __future__ import annotations

from typing import Any

from cua_bench.envs.sim.apps.mail.data import DRAFTS, ME, SENT, TOOLBAR, display_name
from cua_bench.envs.sim.apps.mail.views.commands import MailCommands
from cua_bench.envs.sim.apps.mail.views.menus import message_items
from cua_bench.envs.sim.apps.mail.widgets import KeyedList, WrappedText
from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.text import text_width
from cua_bench.envs.sim.widgets import (
    Button,
    Dropdown,
    Label,
    ListView,
    MenuItem,
    Panel,
    Row,
    TextField,
    Widget,
)
from cua_bench.envs.sim.window import Window


def toolbar(mail: MailCommands, win: Window, r: Rect) -> list[Widget]:
    w = mail.words
    sel = mail.selected(win)
    msg = mail.selected_message(win)
    has = msg is not None
    labels = {
        "new": w["new_btn"],
        "reply": "Reply",
        "reply_all": w["reply_all"],
        "forward": "Forward",
        "flag": w["unflag"] if has and msg.get("flagged") else w["flag"].replace("Add ", ""),
        "unread": ("Read" if has and not msg["read"] else "Unread"),
        "junk": w["not_junk"] if has and msg["folder"] == mail.junk_name else w["junk_btn"],
        "delete": "Delete",
    }
    actions = {
        "new": mail.composer.new_message,
        "reply": lambda: mail.composer.reply(win),
        "reply_all": lambda: mail.composer.reply(win, everyone=True),
        "forward": lambda: mail.composer.forward(win),
        "flag": lambda: mail.toggle_flag(win),
        "unread": lambda: mail.toggle_read(win),
        "junk": lambda: mail.toggle_junk(win),
        "delete": lambda: mail.delete(win),
    }
    out: list[Widget] = []
    x = r.x + 10
    for bid in TOOLBAR[mail.theme_name]:
        if bid == "move":
            width = text_width(w["move_btn"], 13) + 40
            out.append(
                Dropdown(
                    "toolbar.move",
                    Rect(x, r.y + 8, width, 28),
                    mail.move_targets(exclude=msg["folder"]) if has else [],
                    w["move_btn"],
                    lambda f: mail.move(msg, f) if msg is not None else None,
                    enabled=has,
                )
            )
        else:
            width = text_width(labels[bid], 13) + 24
            enabled = bid == "new" or has or (bid == "delete" and sel is not None)
            out.append(
                Button(
                    f"toolbar.{bid}",
                    Rect(x, r.y + 8, width, 28),
                    labels[bid],
                    actions[bid],
                    primary=bid == "new" and mail.theme_name == "windows",
                    enabled=enabled,
                )
            )
        x += width + 6

    def search(text: str) -> None:
        win.data.update(search=text, selected=None)

    sw = min(220, max(120, r.right - x - 20))
    out.append(
        TextField(
            "toolbar.search",
            Rect(r.right - sw - 10, r.y + 8, sw, 28),
            win.data.get("search", ""),
            search,
            placeholder="Search" if mail.theme_name != "linux" else "Quick Filter",
        )
    )
    return out


def sidebar(mail: MailCommands, win: Window, r: Rect) -> Widget:
    rows = []
    for key in mail.folder_keys():
        if key == DRAFTS:
            count = len(mail.drafts)
        elif key == SENT:
            count = 0
        else:
            count = sum(1 for m in mail.inbox if m.get("folder") == key and not m.get("read"))
        label = mail.folder_label(key)
        if mail.theme_name == "windows" and key in mail.user_folders():
            label = "    " + label
        if mail.theme_name == "macos" and key == (mail.user_folders() or [None])[0]:
            rows.append(Row("__hdr_local", ["On My Mac", ""], muted=True))
        rows.append(
            Row(key, [label, str(count) if count else ""], bold=bool(count) and key != DRAFTS)
        )

    def context(key: str) -> list[MenuItem]:
        if key.startswith("__"):
            return []
        mail.show_folder(win, key)
        items = [
            MenuItem(mail.words["all_read"], action=lambda: mail.mark_all_read(key)),
            MenuItem(mail.words["new_folder"], action=lambda: mail.new_folder_dialog(win)),
        ]
        if key in mail.user_folders():
            items.append(
                MenuItem(mail.words["delete_folder"], action=lambda: mail.delete_folder(win, key))
            )
        return items

    def drop(payload: Any, key: str | None) -> bool:
        target = mail.lookup(payload[2]) if payload and payload[0] == "row" else None
        if key is None or target is None or key.startswith("__"):
            return False
        box, _, rec = target
        if box != "inbox" or key in (DRAFTS, SENT):
            return False
        mail.move(rec, key)
        return True

    return ListView(
        "mail.sidebar",
        r,
        rows,
        selected=win.data.get("folder"),
        on_select=lambda k: mail.show_folder(win, k),
        context=context,
        columns=[(mail.words["folders_header"], r.w - 44), ("", 40)],
        row_height=26,
        on_drop=drop,
    )


def message_list(mail: MailCommands, win: Window, r: Rect) -> Widget:
    look = mail.theme_name
    folder = win.data.get("folder", "Inbox")
    outgoing = folder in (DRAFTS, SENT)
    rows = []
    for key, rec in mail.visible_messages(win):
        box, i, _ = mail.lookup(key)
        who = (
            ", ".join(display_name(a) for a in rec.get("to", [])) or "(no recipient)"
            if outgoing
            else display_name(rec.get("from", ""))
        )
        subject = rec.get("subject") or "(no subject)"
        cells = (
            [subject, who, mail.when(box, i)]
            if look == "linux"
            else [who, subject, mail.when(box, i)]
        )
        unread = box == "inbox" and not rec.get("read")
        icon = mail.words["flag_glyph"] if rec.get("flagged") else ("●" if unread else None)
        rows.append(Row(key, cells, bold=unread, icon=icon))
    who_title = "To" if outgoing else "From"
    wide, narrow = int(r.w * 0.42), int(r.w * 0.2)
    if look == "linux":
        columns = [("Subject", wide), ("Correspondents", r.w - wide - narrow), ("Date", narrow)]
    else:
        columns = [
            (who_title, r.w - wide - narrow),
            ("Subject", wide),
            ("Received" if look == "windows" else "Date", narrow),
        ]

    def context(key: str) -> list[MenuItem]:
        mail.select(win, key)
        box = key.split(":")[0]
        if box != "inbox":
            items = [MenuItem("Delete", action=lambda: mail.delete(win))]
            if box == "drafts":
                items.insert(
                    0,
                    MenuItem(
                        "Edit Draft", action=lambda: mail.composer.edit_draft(mail.selected(win)[2])
                    ),
                )
            return items
        return message_items(mail, win)

    def activate(key: str) -> None:
        sel = mail.lookup(key)
        if sel and sel[0] == "drafts":
            mail.composer.edit_draft(sel[2])

    empty = "No messages match your search." if win.data.get("search") else "No messages"
    return KeyedList(
        "mail.messages",
        r,
        rows,
        selected=win.data.get("selected"),
        on_select=lambda k: mail.select(win, k),
        on_activate=activate,
        context=context,
        columns=columns,
        row_height=26,
        draggable=True,
        empty_text=empty,
        on_keypress=lambda k, m: mail.list_key(win, k, m),
    )


def reading_pane(mail: MailCommands, win: Window, r: Rect) -> list[Widget]:
    t = win.theme
    sel = mail.selected(win)
    if sel is None:
        return [
            Label(
                "read.empty",
                Rect(r.x, r.y + r.h // 2 - 14, r.w, 28),
                "No Message Selected",
                color=t.color("muted"),
                align="center",
            )
        ]
    box, i, rec = sel
    x, y, w = r.x + 16, r.y + 12, r.w - 32
    out: list[Widget] = [
        Label(
            "read.subject",
            Rect(x, y, w, 26),
            rec.get("subject") or "(no subject)",
            bold=True,
            size=16,
        ),
    ]
    y += 32
    if box == "inbox":
        sender = rec.get("from", "")
        out.append(
            Label("read.from", Rect(x, y, w - 110, 20), f"From: {display_name(sender)} <{sender}>")
        )
        out.append(
            Label(
                "read.date",
                Rect(x + w - 100, y, 100, 20),
                mail.when(box, i),
                color=t.color("muted"),
                align="right",
            )
        )
        y += 22
    out.append(
        Label(
            "read.to",
            Rect(x, y, w, 20),
            "To: " + ", ".join(rec.get("to", [])),
            color=t.color("muted"),
        )
    )
    y += 22
    if rec.get("cc"):
        out.append(
            Label(
                "read.cc",
                Rect(x, y, w, 20),
                "Cc: " + ", ".join(rec["cc"]),
                color=t.color("muted"),
            )
        )
        y += 22
    if box == "drafts":
        out.append(
            Button(
                "read.edit",
                Rect(x, y + 4, 110, 28),
                "Edit Draft",
                lambda: mail.composer.edit_draft(rec),
            )
        )
        y += 36
    out.append(Panel("read.rule", Rect(x, y + 6, w, 1), color=t.color("field_border")))
    y += 14
    files = rec.get("attachments", [])
    if files:
        bx = x
        for j, name in enumerate(files):
            bw = min(w, text_width(name, 13) + 40)
            out.append(
                Button(
                    f"read.attachment.{j}",
                    Rect(bx, y, bw, 28),
                    f"⇩ {name}",
                    (lambda j=j: mail.save_attachment(win, rec, j)) if box == "inbox" else None,
                )
            )
            bx += bw + 8
        y += 38
    out.append(WrappedText("read.body", Rect(x, y, w, r.bottom - y - 8), rec.get("body", "")))
    return out


def build_viewer(mail: MailCommands, win: Window) -> Widget:
    c = win.content()
    t = win.theme
    folder = win.data.get("folder", "Inbox")
    visible = mail.visible_messages(win)
    unread = sum(1 for m in mail.inbox if m.get("folder") == folder and not m.get("read"))
    label = mail.folder_label(folder)
    win.title = {
        "macos": f"{label} – {len(visible)} messages" + (f", {unread} unread" if unread else ""),
        "windows": f"{label} - {ME} - Outlook",
        "linux": f"{label} - {ME} - Thunderbird",
    }[mail.theme_name]
    bar = Rect(c.x, c.y, c.w, 44)
    side_w = 190
    list_w = max(300, int((c.w - side_w) * 0.45))
    top = c.y + 44
    h = c.h - 44
    header = Rect(side_w + 1, top, list_w, 30)
    children: list[Widget] = [
        Panel("toolbar", bar, toolbar(mail, win, bar), color=t.color("sidebar")),
        Panel(
            "sidebar",
            Rect(0, top, side_w, h),
            [sidebar(mail, win, Rect(0, top, side_w, h))],
            color=t.color("sidebar"),
        ),
        Label("list.title", Rect(header.x + 10, header.y + 3, header.w - 20, 24), label, bold=True),
        message_list(mail, win, Rect(side_w + 1, top + 30, list_w, h - 30)),
        Panel("divider", Rect(side_w + list_w + 1, top, 1, h), color=t.color("field_border")),
    ]
    pane = Rect(side_w + list_w + 2, top, c.w - side_w - list_w - 2, h)
    children.append(Panel("reading", pane, reading_pane(mail, win, pane), color=t.color("field")))
    return Panel("viewer", c, children)

"""Mail / Outlook / Thunderbird (row 3).

State (``tasks/templates/mail.yaml``): ``inbox`` (every received message, wherever it
is now: its ``folder`` names Inbox, a user folder, the trash or the junk folder),
``sent``, ``drafts``, ``folders`` (user folders), ``rules`` (move mail from a sender to a
folder) and ``signature``. The account is alex@example.com.

Windows: one message viewer (folder sidebar, message list, reading pane, toolbar with a
search field), compose windows (To, Cc, Bcc, Subject, body, attachments; Send; closing
asks to save a draft) and dialogs (settings with rules and signature, rule editor, new
folder, save / open file). What the viewer shows (folder, selected message, search) is
kept in the viewer window's ``data``; everything a checker reads is in ``state``.

The app keeps the mailbox and what the viewer, folders and settings do to it; its
``composer`` (``compose.py``) runs the compose windows; ``views`` draws them all.
"""

from __future__ import annotations

import random
from typing import Any

from cua_bench.envs.sim import dialogs
from cua_bench.envs.sim.apps.base import App
from cua_bench.envs.sim.apps.mail.compose import Composer
from cua_bench.envs.sim.apps.mail.data import (
    DAYS,
    DISTRACTOR_DRAFTS,
    DISTRACTOR_FOLDERS,
    DISTRACTOR_MESSAGES,
    DISTRACTOR_SENT,
    DISTRACTOR_SPAM,
    DRAFTS,
    LOOK,
    ME,
    SENT,
    SETTINGS_TABS,
    TIMES,
    display_name,
    record,
)
from cua_bench.envs.sim.apps.mail.views import compose as compose_view
from cua_bench.envs.sim.apps.mail.views import menus as menu_views
from cua_bench.envs.sim.apps.mail.views import settings as settings_views
from cua_bench.envs.sim.apps.mail.views import viewer as viewer_views
from cua_bench.envs.sim.desktop import Desktop
from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.widgets import Menu, MenuItem, Widget
from cua_bench.envs.sim.window import Window


class MailApp(App):
    app_id = "mail"
    icon_color = (40, 130, 230)
    icon_glyph = "✉"
    default_size = (1120, 660)

    def __init__(self, desktop: Desktop, name: str) -> None:
        super().__init__(desktop, name)
        self.composer = Composer(self)

    def initial_state(self) -> dict[str, Any]:
        # The General tab's options: no checker reads them, so they live outside state.
        self.options = {"check": "Every 5 minutes", "sound": True}
        return {
            "inbox": [],
            "sent": [],
            "drafts": [],
            "folders": [],
            "rules": [],
            "signature": "",
        }

    def seed(self, rng: random.Random) -> None:
        msgs = rng.sample(DISTRACTOR_MESSAGES, k=rng.randint(8, 11))
        folders = rng.sample(DISTRACTOR_FOLDERS, k=rng.randint(1, 2))
        self.folders.extend({"name": f} for f in folders)
        for i, (sender, subject, body, files) in enumerate(msgs):
            folder = "Inbox"
            if i < len(folders):
                folder = folders[i]
            elif i == len(folders):
                folder = self.trash_name
            self.inbox.append(
                {
                    "from": sender,
                    "to": [ME],
                    "cc": [],
                    "subject": subject,
                    "body": body,
                    "attachments": list(files),
                    "read": folder != "Inbox" or rng.random() < 0.6,
                    "flagged": rng.random() < 0.15,
                    "folder": folder,
                }
            )
        sender, subject = rng.choice(DISTRACTOR_SPAM)
        self.inbox.insert(
            rng.randrange(len(self.inbox) + 1),
            {
                "from": sender,
                "to": [ME],
                "cc": [],
                "subject": subject,
                "body": "Act now to claim it.",
                "attachments": [],
                "read": False,
                "flagged": False,
                "folder": self.junk_name,
            },
        )
        for to, subject, body in rng.sample(DISTRACTOR_SENT, k=rng.randint(1, 2)):
            self.sent.append(record(to, [], [], subject, body, []))
        if rng.random() < 0.5:
            to, subject, body = rng.choice(DISTRACTOR_DRAFTS)
            self.drafts.append(record(to, [], [], subject, body, []))
        if rng.random() < 0.5:
            self.rules.append(
                {"name": "Tech news", "from": "news@technews.example.com", "folder": folders[0]}
            )

    # ---------------------------------------------------------------- state helpers

    @property
    def inbox(self) -> list[dict[str, Any]]:
        return self.state.setdefault("inbox", [])

    @property
    def drafts(self) -> list[dict[str, Any]]:
        return self.state.setdefault("drafts", [])

    @property
    def sent(self) -> list[dict[str, Any]]:
        return self.state.setdefault("sent", [])

    @property
    def folders(self) -> list[dict[str, Any]]:
        return self.state.setdefault("folders", [])

    @property
    def rules(self) -> list[dict[str, Any]]:
        return self.state.setdefault("rules", [])

    @property
    def words(self) -> dict[str, str]:
        return LOOK[self.theme_name]

    @property
    def trash_name(self) -> str:
        return self.words["trash"]

    @property
    def junk_name(self) -> str:
        return self.words["junk"]

    def user_folders(self) -> list[str]:
        return [f["name"] for f in self.folders]

    def folder_label(self, key: str) -> str:
        return {DRAFTS: "Drafts", SENT: self.words["sent"]}.get(key, key)

    def folder_keys(self) -> list[str]:
        """Sidebar order of the folders (real folders by name, Drafts / Sent by marker)."""
        system = ["Inbox", DRAFTS, SENT, self.junk_name, self.trash_name]
        user = self.user_folders()
        if self.theme_name == "windows":  # Outlook files user folders under the Inbox
            return ["Inbox", *user, DRAFTS, SENT, self.trash_name, self.junk_name]
        return system + user

    def move_targets(self, exclude: str | None = None) -> list[str]:
        return [
            f
            for f in ["Inbox", *self.user_folders(), self.junk_name, self.trash_name]
            if f != exclude
        ]

    def lookup(self, key: str | None) -> tuple[str, int, dict[str, Any]] | None:
        """(box, index, record) of a message-list key ('inbox:3', 'drafts:0', 'sent:1')."""
        if not key or ":" not in key:
            return None
        box, _, i = key.partition(":")
        items = {"inbox": self.inbox, "drafts": self.drafts, "sent": self.sent}.get(box)
        if items is None or not i.isdigit() or int(i) >= len(items):
            return None
        return box, int(i), items[int(i)]

    def when(self, box: str, index: int) -> str:
        """A received / sent time derived from the position in its list (newest last)."""
        items = {"inbox": self.inbox, "drafts": self.drafts, "sent": self.sent}[box]
        age = len(items) - 1 - index
        if age < len(TIMES):
            return TIMES[age]
        age -= len(TIMES)
        return DAYS[age] if age < len(DAYS) else f"3/{max(1, 20 - age)}/26"

    # ---------------------------------------------------------------- windows

    def viewer(self) -> Window | None:
        wins = [w for w in self.main_windows() if w.data.get("kind") == "viewer"]
        return wins[-1] if wins else None

    def open_main(self, rng: random.Random | None = None) -> Window:
        return self.open_window(
            self.name,
            rng=rng,
            data={"kind": "viewer", "folder": "Inbox", "selected": None, "search": ""},
        )

    def activate(self) -> None:
        win = self.viewer()
        if win is not None:
            self.desktop.raise_window(win)
        else:
            self.open_main()

    def sync(self) -> None:
        keys = self.folder_keys()
        for win in self.main_windows():
            if win.data.get("kind") != "viewer":
                continue
            if win.data.get("folder") not in keys:
                win.data.update(folder="Inbox", selected=None)
                win.invalidate()
            if win.data.get("selected") and self.lookup(win.data["selected"]) is None:
                win.data["selected"] = None
                win.invalidate()

    def forget_selection(self, box: str) -> None:
        """A list shrank: its index keys now point elsewhere, so clear them."""
        for win in self.main_windows():
            if str(win.data.get("selected") or "").startswith(box + ":"):
                win.data["selected"] = None
        self.touch()

    def request_close(self, win: Window) -> None:
        if win.is_dialog:
            return self.dialog_cancel(win)
        if win.data.get("kind") == "compose":
            return self.composer.close_compose(win)
        self.desktop.close_window(win)

    # ---------------------------------------------------------------- message actions

    def selected(self, win: Window) -> tuple[str, int, dict[str, Any]] | None:
        return self.lookup(win.data.get("selected"))

    def selected_message(self, win: Window) -> dict[str, Any] | None:
        """The selected received message (not a draft or a sent one)."""
        sel = self.selected(win)
        return sel[2] if sel and sel[0] == "inbox" else None

    def select(self, win: Window, key: str) -> None:
        if key.startswith("__"):
            return
        win.data["selected"] = key
        msg = self.selected_message(win)
        if msg is not None:
            msg["read"] = True  # viewing a message marks it read
        self.touch()

    def show_folder(self, win: Window, key: str) -> None:
        if key.startswith("__hdr"):
            return
        win.data.update(folder=key, selected=None)
        self.touch()

    def move(self, msg: dict[str, Any], folder: str) -> None:
        if msg.get("folder") == folder:
            return
        msg["folder"] = folder
        for win in self.main_windows():
            if self.selected_message(win) is msg:
                win.data["selected"] = None
        self.touch()

    def delete(self, win: Window) -> None:
        sel = self.selected(win)
        if sel is None:
            return
        box, i, rec = sel
        if box in ("drafts", "sent"):
            del {"drafts": self.drafts, "sent": self.sent}[box][i]
            self.forget_selection(box)
        elif rec.get("folder") == self.trash_name:
            self.confirm_erase(win, i)
        else:
            self.move(rec, self.trash_name)

    def confirm_erase(self, win: Window, index: int) -> None:
        def erase() -> None:
            del self.inbox[index]
            self.forget_selection("inbox")

        dialogs.confirm_dialog(
            win,
            "Are you sure you want to permanently delete this message?",
            [("cancel", "Cancel", None, False), ("delete", "Delete", erase, True)],
        )

    def drop_on_trash(self, win: Window, payload: Any) -> None:
        """A message dragged onto the Dock's Trash is deleted."""
        target = self.lookup(payload[2]) if payload and payload[0] == "row" else None
        if target is not None and target[0] == "inbox":
            self.move(target[2], self.trash_name)

    def toggle_junk(self, win: Window) -> None:
        msg = self.selected_message(win)
        if msg is not None:
            self.move(msg, "Inbox" if msg["folder"] == self.junk_name else self.junk_name)

    def toggle_flag(self, win: Window) -> None:
        msg = self.selected_message(win)
        if msg is not None:
            msg["flagged"] = not msg.get("flagged")
            self.touch()

    def toggle_read(self, win: Window) -> None:
        msg = self.selected_message(win)
        if msg is not None:
            msg["read"] = not msg.get("read")
            self.touch()

    def mark_all_read(self, folder: str) -> None:
        for msg in self.inbox:
            if msg.get("folder") == folder:
                msg["read"] = True
        self.touch()

    def apply_rules(self) -> None:
        """Run every rule on the Inbox now (Apply Rules / Run Rules Now / Run Now)."""
        folders = set(self.move_targets())
        for rule in self.rules:
            needle = str(rule.get("from", "")).strip().lower()
            if not needle or rule.get("folder") not in folders:
                continue
            for msg in self.inbox:
                if msg.get("folder") == "Inbox" and needle in msg.get("from", "").lower():
                    self.move(msg, rule["folder"])
        self.touch()

    def move_popup(self, win: Window) -> None:
        """The 'Move to' submenu: a menu of folders where the pointer is."""
        msg = self.selected_message(win)
        if msg is None:
            return
        x, y = self.desktop.pointer
        items = [
            MenuItem(f, action=lambda f=f: self.move(msg, f), id=f"move:{f}")
            for f in self.move_targets(exclude=msg["folder"])
        ]
        self.desktop.open_popup(items, Rect(int(x), int(y), 0, 0), owner=win, popup_id="ctx:move")

    def list_key(self, win: Window, key: str, mods: frozenset[str]) -> bool:
        """Keys on the message list: Delete / Backspace everywhere, M / S / J in Thunderbird,
        Insert (flag) in Outlook."""
        if key in ("delete", "backspace") and not mods:
            self.delete(win)
            return True
        linux = {"m": self.toggle_read, "s": self.toggle_flag, "j": self.toggle_junk}
        if self.theme_name == "linux" and key in linux and not mods:
            linux[key](win)
            return True
        if self.theme_name == "windows" and key == "insert" and not mods:
            self.toggle_flag(win)
            return True
        return False

    def error(self, win: Window, message: str) -> None:
        dialogs.confirm_dialog(win, message, [("ok", "OK", None, True)])

    # ---------------------------------------------------------------- attachments

    def save_attachment(self, win: Window, msg: dict[str, Any], index: int) -> None:
        files = msg.get("attachments", [])
        if not 0 <= index < len(files):
            return
        name = files[index]

        def write(path: str) -> None:
            self.desktop.fs.write(path, f"Attachment {name} from {msg['from']}")
            self.touch()

        dialogs.save_dialog(win, name=name, folder="Downloads", on_save=write)

    # ---------------------------------------------------------------- folders

    def new_folder_dialog(self, win: Window) -> None:
        w = self.words
        location = {"macos": "On My Mac", "windows": "Inbox", "linux": "Local Folders"}[
            self.theme_name
        ]
        where = {
            "macos": "Location:",
            "windows": "Place under:",
            "linux": "Subfolder of:",
        }[self.theme_name]

        def build(dlg: Window, c: Rect) -> list[Widget]:
            return settings_views.folder_form(dlg, c, where, location)

        def ok(values: dict[str, Any]) -> None:
            name = values["name"].strip()
            if not name:
                return
            taken = {k.lower() for k in self.move_targets()} | {
                "drafts",
                self.words["sent"].lower(),
            }
            if name.lower() in taken:
                return self.error(win, f"A {w['folder_word']} named “{name}” already exists.")
            self.folders.append({"name": name})
            self.touch()

        dlg = dialogs.form_dialog(win, w["new_folder_title"], (460, 200), build, ok, {"name": ""})
        dlg.focus_id = "folder.name"

    def delete_folder(self, win: Window, name: str) -> None:
        def erase() -> None:
            for msg in self.inbox:
                if msg.get("folder") == name:
                    msg["folder"] = self.trash_name
            self.folders[:] = [f for f in self.folders if f["name"] != name]
            self.touch()

        dialogs.confirm_dialog(
            win,
            f"Delete the {self.words['folder_word']} “{name}”? Its messages go to {self.trash_name}.",
            [("cancel", "Cancel", None, False), ("delete", "Delete", erase, True)],
        )

    # ---------------------------------------------------------------- settings

    def settings_dialog(self, win: Window, tab: str = "general") -> Window:
        tabs = SETTINGS_TABS[self.theme_name]
        label = self.tab_label(tab)
        w = self.words

        def view(dlg: Window) -> Widget:
            v = dlg.data["values"]

            def ok() -> None:
                dialogs.close_dialog(dlg)
                self.state["signature"] = v["signature"]
                self.options.update(check=v["check"], sound=v["sound"])
                self.touch()

            def cancel() -> None:
                dialogs.close_dialog(dlg)

            dlg.data["submit"], dlg.data["cancel"] = ok, cancel
            return settings_views.settings(self, dlg, tabs, ok, cancel)

        values = {
            "tab": label,
            "signature": self.state.get("signature") or "",
            "check": self.options["check"],
            "sound": self.options["sound"],
            "rule": None,
        }
        return dialogs.open_dialog(win, w["settings_title"], (620, 440), view, {"values": values})

    def remove_rule(self, v: dict[str, Any]) -> None:
        """The Rules tab's Remove: the rule selected in the settings dialog's values."""
        if v.get("rule") is not None and v["rule"].isdigit() and int(v["rule"]) < len(self.rules):
            del self.rules[int(v["rule"])]
            v["rule"] = None
            self.touch()

    def rule_dialog(self, parent: Window) -> None:
        w = self.words
        targets = self.move_targets(exclude="Inbox")
        default_name = {
            "macos": f"Rule #{len(self.rules) + 1}",
            "windows": "",
            "linux": "Untitled Filter",
        }[self.theme_name]

        def build(dlg: Window, c: Rect) -> list[Widget]:
            return settings_views.rule_form(dlg, c, w, targets)

        def ok(values: dict[str, Any]) -> None:
            sender = values["from"].strip()
            if not sender or not values["folder"]:
                return
            name = values["name"].strip() or sender
            self.rules.append({"name": name, "from": sender, "folder": values["folder"]})
            self.touch()

        values = {"name": default_name, "from": "", "folder": targets[0] if targets else None}

        dlg = dialogs.form_dialog(parent, w["rule_title"], (520, 250), build, ok, values)
        dlg.focus_id = "rule.from"

    def tab_label(self, kind: str) -> str:
        """The settings tab holding ``kind`` ('general', 'rules', 'signature') in this look."""
        return next(lbl for lbl, k in SETTINGS_TABS[self.theme_name] if k == kind)

    def app_menu_items(self, win: Window) -> list[MenuItem]:
        return [
            MenuItem("Settings…", action=lambda: self.settings_dialog(win), shortcut=("mod", ","))
        ]

    # ---------------------------------------------------------------- menus

    def menus(self, win: Window) -> list[Menu]:
        if win.is_dialog:
            return []
        if win.data.get("kind") == "compose":
            return menu_views.compose_menus(self, win)
        return menu_views.viewer_menus(self, win)

    def save_all(self, win: Window) -> None:
        msg = self.selected_message(win)
        if msg and msg.get("attachments"):
            self.save_attachment(win, msg, 0)

    # ---------------------------------------------------------------- view

    def build(self, win: Window) -> Widget:
        if win.data.get("kind") == "compose":
            return compose_view.build_compose(self, win)
        return viewer_views.build_viewer(self, win)

    def visible_messages(self, win: Window) -> list[tuple[str, dict[str, Any]]]:
        """(key, record) of the current folder's list, newest first, filtered by search."""
        folder = win.data.get("folder", "Inbox")
        if folder == DRAFTS:
            items = [(f"drafts:{i}", d) for i, d in enumerate(self.drafts)]
        elif folder == SENT:
            items = [(f"sent:{i}", s) for i, s in enumerate(self.sent)]
        else:
            items = [
                (f"inbox:{i}", m) for i, m in enumerate(self.inbox) if m.get("folder") == folder
            ]
        query = (win.data.get("search") or "").strip().lower()
        if query:

            def hit(rec: dict[str, Any]) -> bool:
                people = [rec.get("from", ""), *rec.get("to", []), *rec.get("cc", [])]
                text = " ".join(
                    [
                        rec.get("subject", ""),
                        rec.get("body", ""),
                        *people,
                        *map(display_name, people),
                    ]
                )
                return query in text.lower()

            items = [(k, r) for k, r in items if hit(r)]
        return list(reversed(items))

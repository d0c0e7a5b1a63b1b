"""The mail app's oracle: every template of ``tasks/templates/mail.yaml`` solved through
the GUI, with the near misses 'skip_commit' (not sent, not saved, not confirmed) and
'wrong_place' (the right value in another field, folder or message).

Each look takes a different route where the real apps differ (Command-R on macOS, the
Reply button elsewhere; drag and drop, the Move to button, the Move To submenu), so the
tests exercise every path.
"""

from __future__ import annotations

from collections.abc import Callable, Iterator
from typing import Any

from cua_bench.envs.sim.oracle import Driver, OracleError, first_of
from cua_bench.envs.sim.window import Window
from cua_bench.schema import Action, Task


class MailOracle:
    """Mixed into :class:`~cua_bench.envs.sim.apps.mail.MailApp`."""

    # The app's state and view helpers it relies on (see MailApp).
    inbox: list[dict[str, Any]]
    words: dict[str, str]
    name: str
    app_id: str
    theme_name: str
    junk_name: str

    def oracle(self, task: Task, d: Driver) -> Iterator[Action]:
        p = task.params
        steps: dict[str, Callable[[], Iterator[Action]]] = {
            "compose_send": lambda: self._o_compose(
                d, p["person"]["email"], p["subject"], p["sentence"]
            ),
            "send_with_cc": lambda: self._o_compose(
                d, p["to"]["email"], p["subject"], p["note"], cc=p["cc"]["email"]
            ),
            "save_draft": lambda: self._o_draft(d, p["person"]["email"], p["subject"], p["note"]),
            "reply": lambda: self._o_reply(d, p["subject"], p["person"]["email"], p["reply"]),
            "reply_all": lambda: self._o_reply(
                d, p["subject"], p["sender"]["email"], p["reply"], everyone=p["other"]["email"]
            ),
            "forward": lambda: self._o_forward(
                d, p["subject"], p["sender"]["email"], p["to"]["email"]
            ),
            "send_attachment": lambda: self._o_attach(
                d, p["person"]["email"], f"{p['person']['first']}, here is {p['file']}", p["file"]
            ),
            "save_attachment": lambda: self._o_save_attachment(
                d, p["subject"], p["person"]["email"], p["file"], p["folder"]
            ),
            "flag_message": lambda: self._o_flag(d, p["subject"], p["person"]["email"]),
            "mark_unread": lambda: self._o_unread(d, p["subject"], p["person"]["email"]),
            "move_to_folder": lambda: self._o_move(
                d, p["subject"], p["person"]["email"], p["folder"]
            ),
            "create_folder": lambda: self._o_create_folder(d, p["folder"]),
            "delete_message": lambda: self._o_delete(d, p["subject"], p["person"]["email"]),
            "mark_junk": lambda: self._o_junk(d, p["spam"]["subject"], p["spam"]["from"]),
            "rule_move_from_sender": lambda: self._o_rule(d, p["person"], p["folder"]),
            "signature": lambda: self._o_signature(d, p["sig"]),
            "mark_folder_read": lambda: self._o_folder_read(d, p["folder"]),
            "move_all_from_sender": lambda: self._o_move_all(d, p["person"]["email"], p["folder"]),
        }
        if task.template_id not in steps:
            raise OracleError(f"mail has no oracle for template {task.template_id!r}")
        yield from steps[task.template_id]()
        yield d.finish()

    # -- finding things

    def _find(self, subject: str | None, sender: str | None = None, folder: str = "Inbox") -> int:
        """Index of the message with this subject (newest first, its folder preferred).
        A subject the mailbox lacks (a wrong value) picks another sender's oldest message:
        the near miss's wrong item."""
        sender = (sender or "").lower()
        for where in (folder, None):
            hits = [
                i
                for i, m in enumerate(self.inbox)
                if m.get("subject") == subject and where in (None, m.get("folder"))
            ]
            exact = [i for i in hits if self.inbox[i].get("from", "").lower() == sender]
            if exact or hits:
                return (exact or hits)[-1]
        others = [
            i
            for i, m in enumerate(self.inbox)
            if m.get("folder") == folder and m.get("from", "").lower() != sender
        ]
        if others:
            return others[0]
        raise OracleError(f"no message {subject!r} in {folder}")

    def _launch(self, d: Driver) -> Iterator[Action]:
        """Dock, taskbar or Activities: bring up the viewer (the app may be closed)."""
        yield from d.launch(self.app_id)

    def _viewer(self, d: Driver) -> Iterator[Action]:
        """Focus the viewer with no dialog in front (a replan may find one open)."""
        yield from d.clear_overlays()
        for _ in range(6):
            dlg = next((w for w in d.desk.windows_of(self.app_id) if w.is_dialog), None)
            if dlg is None:
                break
            if d.desk.focused_window is not dlg:
                yield from d.focus(dlg.modal_for)
            yield d.keys("escape")
        win = self.viewer()
        if win is None:
            yield from self._launch(d)
            win = self.viewer()
            if win is None:
                raise OracleError("the mail viewer did not open")
        yield from d.focus(win)
        return win

    def _folder(self, d: Driver, win: Window, folder: str) -> Iterator[Action]:
        if win.data.get("folder") != folder:
            yield from d.select_row(win, "mail.sidebar", folder)

    def _select(self, d: Driver, win: Window, index: int) -> Iterator[Action]:
        msg = self.inbox[index]
        yield from self._folder(d, win, msg["folder"])
        key = f"inbox:{index}"
        if win.data.get("search") and all(k != key for k, _ in self.visible_messages(win)):
            yield from d.set_field(win, "toolbar.search", "")
        yield from d.select_row(win, "mail.messages", key)

    def _open_message(self, d: Driver, subject: str, sender: str | None) -> Iterator[Action]:
        win = yield from self._viewer(d)
        index = self._find(subject, sender)
        yield from self._select(d, win, index)
        return win, index

    def _ensure_folder(self, d: Driver, win: Window, name: str) -> Iterator[Action]:
        """A folder the task names but the mailbox lacks (a wrong value): create it."""
        if name not in self.user_folders():
            yield from self._o_new_folder_dialog(d, win, name, commit=True)

    def _other_folder(self, target: str) -> str:
        others = [f for f in self.user_folders() if f != target]
        return others[0] if others else self.junk_name

    # -- composing

    def _new_compose(self, d: Driver, win: Window) -> Iterator[Action]:
        if self.theme_name == "macos":
            yield d.keys("mod", "n")
        else:
            yield d.click(win, "toolbar.new")
        cw = d.desk.focused_window
        if cw is None or cw.data.get("kind") != "compose":
            raise OracleError("no compose window opened")
        return cw

    def _type_body(self, d: Driver, cw: Window, text: str) -> Iterator[Action]:
        yield d.click(cw, "compose.body")
        yield d.keys(*(("mod", "up") if self.theme_name == "macos" else ("ctrl", "home")))
        yield d.type(text)

    def _fill(self, d: Driver, cw: Window, **fields: str | None) -> Iterator[Action]:
        for key in ("to", "cc", "bcc", "subject"):
            if fields.get(key) is not None:
                yield from d.set_field(cw, f"compose.{key}", fields[key])
        if fields.get("body"):
            yield from self._type_body(d, cw, fields["body"])

    def _send(self, d: Driver, cw: Window) -> Iterator[Action]:
        if d.mistake != "skip_commit":  # the near miss: written but never sent
            yield d.click(cw, "compose.send")

    def _o_compose(
        self, d: Driver, to: str, subject: str, body: str, cc: str | None = None
    ) -> Iterator[Action]:
        win = yield from self._viewer(d)
        cw = yield from self._new_compose(d, win)
        fields: dict[str, str | None] = {"to": to, "cc": cc, "subject": subject, "body": body}
        if d.mistake == "wrong_place":  # the address in the wrong field
            if cc is None:
                fields.update(to=None, cc=to)
            else:
                fields.update(cc=None, bcc=cc)
        yield from self._fill(d, cw, **fields)
        yield from self._send(d, cw)

    def _o_draft(self, d: Driver, to: str, subject: str, body: str) -> Iterator[Action]:
        win = yield from self._viewer(d)
        cw = yield from self._new_compose(d, win)
        if d.mistake == "wrong_place":  # subject and text swapped
            subject, body = body, subject
        yield from self._fill(d, cw, to=to, subject=subject, body=body)
        yield d.chrome(cw, "close")
        dlg = d.dialog(cw)
        yield d.click(dlg, "confirm.dont_save" if d.mistake == "skip_commit" else "confirm.save")

    def _o_reply(
        self, d: Driver, subject: str, sender: str, text: str, everyone: str | None = None
    ) -> Iterator[Action]:
        win, _ = yield from self._open_message(d, subject, sender)
        wrong = d.mistake == "wrong_place" and everyone is not None
        if self.theme_name == "macos":
            yield d.keys(*(("mod", "shift", "r") if everyone and not wrong else ("mod", "r")))
        else:
            yield d.click(win, "toolbar.reply_all" if everyone and not wrong else "toolbar.reply")
        cw = d.desk.focused_window
        if wrong:  # Reply instead of Reply All, the other person added as Bcc
            yield from d.set_field(cw, "compose.bcc", everyone)
        if d.mistake == "wrong_place" and everyone is None:  # the answer typed as the subject
            yield from d.set_field(cw, "compose.subject", text)
        else:
            yield from self._type_body(d, cw, text)
        yield from self._send(d, cw)

    def _o_forward(self, d: Driver, subject: str, sender: str, to: str) -> Iterator[Action]:
        win, _ = yield from self._open_message(d, subject, sender)
        shortcut = {"macos": ("mod", "shift", "f"), "linux": ("mod", "l")}.get(self.theme_name)
        if shortcut:
            yield d.keys(*shortcut)
        else:
            yield d.click(win, "toolbar.forward")
        cw = d.desk.focused_window
        yield from d.set_field(cw, "compose.cc" if d.mistake == "wrong_place" else "compose.to", to)
        yield from self._send(d, cw)

    def _o_attach(self, d: Driver, to: str, subject: str, file: str) -> Iterator[Action]:
        win = yield from self._viewer(d)
        cw = yield from self._new_compose(d, win)
        field = "cc" if d.mistake == "wrong_place" else "to"
        yield from self._fill(d, cw, **{field: to, "subject": subject})
        yield d.click(cw, "compose.attach")
        dlg = d.dialog(cw)
        if dlg.data["folder"] != "Documents":
            yield from d.choose(dlg, "open.folder", "Documents")
        names = [n for n, is_dir in d.desk.fs.listdir("~/Documents") if not is_dir]
        if file in names:
            yield from d.select_row(dlg, "open.files", file, kind="double_click")
        else:  # a file that is not there (a wrong value): sent without it
            yield d.click(dlg, "open.cancel")
        yield from self._send(d, cw)

    # -- one message

    def _o_save_attachment(
        self, d: Driver, subject: str, sender: str, file: str, folder: str
    ) -> Iterator[Action]:
        win, index = yield from self._open_message(d, subject, sender)
        files = self.inbox[index].get("attachments", [])
        if not files:
            raise OracleError("the message has no attachment")
        j = files.index(file) if file in files else 0
        yield d.click(win, f"read.attachment.{j}")
        dlg = d.dialog(win)
        if files[j] != file:
            yield from d.set_field(dlg, "save.name", file)
        if d.mistake == "wrong_place":  # saved, but to another folder
            folder = "Documents" if folder != "Documents" else "Downloads"
        if dlg.data["folder"] != folder:
            yield from d.choose(dlg, "save.folder", folder)
        yield d.click(dlg, "save.cancel" if d.mistake == "skip_commit" else "save.ok")

    def _neighbour(self, win: Window, index: int) -> int:
        """Another message of the same list: the wrong_place near miss for one-message tasks."""
        keys = [k for k, _ in self.visible_messages(win)]
        others = [int(k.split(":")[1]) for k in keys if k != f"inbox:{index}"]
        if not others:
            raise OracleError("no other message to pick")
        return others[0]

    def _o_flag(self, d: Driver, subject: str, sender: str) -> Iterator[Action]:
        win, index = yield from self._open_message(d, subject, sender)
        if d.mistake == "skip_commit":
            return
        if d.mistake == "wrong_place":
            yield from self._select(d, win, self._neighbour(win, index))
        if self.theme_name == "macos":
            yield from d.menu(win, "Message", self.words["flag"])
        elif self.theme_name == "windows":
            yield d.click(win, "toolbar.flag")
        else:
            key = win.data["selected"]
            yield from d.context(win, "mail.messages", key, self.words["flag"])

    def _o_unread(self, d: Driver, subject: str, sender: str) -> Iterator[Action]:
        win, index = yield from self._open_message(d, subject, sender)
        if d.mistake == "skip_commit":
            return
        if d.mistake == "wrong_place":
            index = self._neighbour(win, index)
            yield from self._select(d, win, index)
        # The row is named by the message, not read back from the selection: an action in
        # between (an epsilon policy's) may have moved or cleared the selection. The
        # right-click selects the row, and selecting a message marks it read, so its menu
        # then offers "Mark as Unread".
        yield from d.context(win, "mail.messages", f"inbox:{index}", self.words["unread"])

    def _drag_to_folder(self, d: Driver, win: Window, key: str, folder: str) -> Iterator[Action]:
        yield from d.drag_row(win, "mail.messages", key, "mail.sidebar", folder)

    def _o_move(self, d: Driver, subject: str, sender: str, folder: str) -> Iterator[Action]:
        win = yield from self._viewer(d)
        yield from self._ensure_folder(d, win, folder)
        win, index = yield from self._open_message(d, subject, sender)
        if d.mistake == "skip_commit":
            return
        if d.mistake == "wrong_place":
            folder = self._other_folder(folder)
        if self.theme_name == "macos":  # drag and drop onto the mailbox
            yield from self._drag_to_folder(d, win, f"inbox:{index}", folder)
        elif self.theme_name == "windows":  # the Move to button of the ribbon
            yield from d.choose(win, "toolbar.move", folder)
        else:  # the context menu's Move To submenu
            yield from d.context(win, "mail.messages", f"inbox:{index}", self.words["move_to"])
            yield from self._popup_choose(d, folder)

    def _popup_choose(self, d: Driver, label: str) -> Iterator[Action]:
        popup = d.desk.popup
        if popup is None:
            raise OracleError("no menu open")
        for item, r in popup.item_rects():
            if item.label == label:
                yield d.click_at(*r.center)
                return
        raise OracleError(f"no {label!r} in the open menu")

    def _o_delete(self, d: Driver, subject: str, sender: str) -> Iterator[Action]:
        win, _ = yield from self._open_message(d, subject, sender)
        if d.mistake == "skip_commit":
            return
        if d.mistake == "wrong_place":  # into Junk instead of the trash
            yield d.click(win, "toolbar.junk")
            return
        yield d.keys("backspace" if self.theme_name == "macos" else "delete")

    def _o_junk(self, d: Driver, subject: str, sender: str) -> Iterator[Action]:
        win, _ = yield from self._open_message(d, subject, sender)
        if d.mistake == "skip_commit":
            return
        if d.mistake == "wrong_place":  # deleted instead of reported as junk
            yield d.click(win, "toolbar.delete")
        elif self.theme_name == "windows":
            yield from d.menu(win, "Home", "Report Junk")
        else:
            yield d.click(win, "toolbar.junk")

    # -- folders

    def _o_new_folder_dialog(
        self, d: Driver, win: Window, name: str, *, commit: bool
    ) -> Iterator[Action]:
        if self.theme_name == "macos":
            yield from d.menu(win, "Mailbox", self.words["new_folder"])
        elif self.theme_name == "windows":
            yield from d.context(win, "mail.sidebar", "Inbox", self.words["new_folder"])
        else:
            yield from d.menu(win, "File", self.words["new_folder"])
        dlg = d.dialog(win)
        yield from d.set_field(dlg, "folder.name", name)
        yield d.click(dlg, "form.ok" if commit else "form.cancel")

    def _o_create_folder(self, d: Driver, name: str) -> Iterator[Action]:
        win = yield from self._viewer(d)
        if d.mistake == "wrong_place":  # typed into the search field instead
            yield from d.set_field(win, "toolbar.search", name)
            return
        yield from self._o_new_folder_dialog(d, win, name, commit=d.mistake != "skip_commit")

    def _o_folder_read(self, d: Driver, folder: str) -> Iterator[Action]:
        win = yield from self._viewer(d)
        yield from self._ensure_folder(d, win, folder)
        if d.mistake == "wrong_place":  # the Inbox marked read instead
            folder = "Inbox"
        if d.mistake == "skip_commit":  # opened one message only
            yield from self._folder(d, win, folder)
            keys = [k for k, _ in self.visible_messages(win)]
            if keys:
                yield from d.select_row(win, "mail.messages", keys[0])
            return
        yield from d.context(win, "mail.sidebar", folder, self.words["all_read"])

    def _o_move_all(self, d: Driver, sender: str, folder: str) -> Iterator[Action]:
        win = yield from self._viewer(d)
        yield from self._ensure_folder(d, win, folder)
        yield from self._folder(d, win, "Inbox")
        yield from d.set_field(win, "toolbar.search", sender)
        if d.mistake == "wrong_place":
            folder = self._other_folder(folder)
        for _ in range(20):
            keys = [
                k
                for k, m in self.visible_messages(win)
                if m.get("from", "").lower() == sender.lower()
            ]
            if not keys:
                break
            yield from self._drag_to_folder(d, win, keys[0], folder)
            if d.mistake == "skip_commit":  # only the first one moved
                break
        yield from d.set_field(win, "toolbar.search", "")

    # -- settings

    def _open_settings(self, d: Driver, win: Window, tab: str) -> Iterator[Action]:
        look = self.theme_name
        if look == "macos":
            yield from d.menu(win, self.name, "Settings…")
        elif look == "windows":
            yield from d.menu(
                win, "File", "Manage Rules & Alerts…" if tab == "rules" else "Options"
            )
        else:
            yield from d.menu(
                win, "Tools", "Message Filters" if tab == "rules" else "Account Settings"
            )
        dlg = d.dialog(win)
        label = self.tab_label(tab)
        if dlg.data["values"]["tab"] != label:
            tabs = d.widget(dlg, "settings.tabs")
            r = first_of((r for lbl, r in tabs.tab_rects() if lbl == label), f"tab {label!r}")
            yield d.click_at(*d.visible_point(dlg, r, "settings.tabs"))
        return dlg

    def _o_rule(self, d: Driver, person: dict[str, Any], folder: str) -> Iterator[Action]:
        win = yield from self._viewer(d)
        yield from self._ensure_folder(d, win, folder)
        dlg = yield from self._open_settings(d, win, "rules")
        yield d.click(dlg, "rules.add")
        form = d.dialog(dlg)
        yield from d.set_field(form, "rule.name", f"Mail from {person['first']}")
        yield from d.set_field(form, "rule.from", person["email"])
        if d.mistake == "wrong_place":
            folder = self._other_folder(folder)
        if form.data["values"]["folder"] != folder:
            yield from d.choose(form, "rule.folder", folder)
        yield d.click(form, "form.cancel" if d.mistake == "skip_commit" else "form.ok")
        yield d.click(dlg, "settings.ok")

    def _o_signature(self, d: Driver, sig: str) -> Iterator[Action]:
        win = yield from self._viewer(d)
        if d.mistake == "wrong_place":  # typed into a new message instead of the settings
            cw = yield from self._new_compose(d, win)
            yield from self._type_body(d, cw, sig)
            return
        dlg = yield from self._open_settings(d, win, "signature")
        yield from d.set_field(dlg, "settings.signature", sig)
        yield d.click(dlg, "settings.cancel" if d.mistake == "skip_commit" else "settings.ok")

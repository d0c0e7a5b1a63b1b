"""The mail app's oracle: every template of ``tasks/templates/mail.yaml`` solved through
the GUI, with the near misses 'skip_commit' (not sent, not saved, not confirmed) and
'wrong_place' (the right value in another field, folder or message).

Each look takes a different route where the real apps differ (Command-R on macOS, the
Reply button elsewhere; drag and drop, the Move to button, the Move To submenu), so the
tests exercise every path.
"""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

from cua_bench.envs.sim.apps.base import AppOracle
from cua_bench.envs.sim.apps.mail.app import MailApp
from cua_bench.envs.sim.oracle import OracleError, first_of
from cua_bench.envs.sim.window import Window
from cua_bench.schema import Action

Steps = Iterator[Action]


class MailOracle(AppOracle[MailApp]):
    near_misses = ("skip_commit", "wrong_place")

    # -- templates

    def solve_compose_send(self, p: dict[str, Any]) -> Steps:
        yield from self._compose(p["person"]["email"], p["subject"], p["sentence"])

    def solve_send_with_cc(self, p: dict[str, Any]) -> Steps:
        yield from self._compose(p["to"]["email"], p["subject"], p["note"], cc=p["cc"]["email"])

    def solve_save_draft(self, p: dict[str, Any]) -> Steps:
        yield from self._draft(p["person"]["email"], p["subject"], p["note"])

    def solve_reply(self, p: dict[str, Any]) -> Steps:
        yield from self._reply(p["subject"], p["person"]["email"], p["reply"])

    def solve_reply_all(self, p: dict[str, Any]) -> Steps:
        yield from self._reply(
            p["subject"], p["sender"]["email"], p["reply"], everyone=p["other"]["email"]
        )

    def solve_forward(self, p: dict[str, Any]) -> Steps:
        yield from self._forward(p["subject"], p["sender"]["email"], p["to"]["email"])

    def solve_send_attachment(self, p: dict[str, Any]) -> Steps:
        yield from self._attach(
            p["person"]["email"], f"{p['person']['first']}, here is {p['file']}", p["file"]
        )

    def solve_save_attachment(self, p: dict[str, Any]) -> Steps:
        yield from self._save_attachment(p["subject"], p["person"]["email"], p["file"], p["folder"])

    def solve_flag_message(self, p: dict[str, Any]) -> Steps:
        yield from self._flag(p["subject"], p["person"]["email"])

    def solve_mark_unread(self, p: dict[str, Any]) -> Steps:
        yield from self._unread(p["subject"], p["person"]["email"])

    def solve_move_to_folder(self, p: dict[str, Any]) -> Steps:
        yield from self._move(p["subject"], p["person"]["email"], p["folder"])

    def solve_create_folder(self, p: dict[str, Any]) -> Steps:
        yield from self._create_folder(p["folder"])

    def solve_delete_message(self, p: dict[str, Any]) -> Steps:
        yield from self._delete(p["subject"], p["person"]["email"])

    def solve_mark_junk(self, p: dict[str, Any]) -> Steps:
        yield from self._junk(p["spam"]["subject"], p["spam"]["from"])

    def solve_rule_move_from_sender(self, p: dict[str, Any]) -> Steps:
        yield from self._rule(p["person"], p["folder"])

    def solve_signature(self, p: dict[str, Any]) -> Steps:
        yield from self._signature(p["sig"])

    def solve_mark_folder_read(self, p: dict[str, Any]) -> Steps:
        yield from self._folder_read(p["folder"])

    def solve_move_all_from_sender(self, p: dict[str, Any]) -> Steps:
        yield from self._move_all(p["person"]["email"], p["folder"])

    # -- finding things

    def _find(self, subject: str | None, sender: str | None = None, folder: str = "Inbox") -> int:
        """Index of the message with this subject (newest first, its folder preferred).
        A subject the mailbox lacks (a wrong value) picks another sender's oldest message:
        the near miss's wrong item."""
        sender = (sender or "").lower()
        for where in (folder, None):
            hits = [
                i
                for i, m in enumerate(self.app.inbox)
                if m.get("subject") == subject and where in (None, m.get("folder"))
            ]
            exact = [i for i in hits if self.app.inbox[i].get("from", "").lower() == sender]
            if exact or hits:
                return (exact or hits)[-1]
        others = [
            i
            for i, m in enumerate(self.app.inbox)
            if m.get("folder") == folder and m.get("from", "").lower() != sender
        ]
        if others:
            return others[0]
        raise OracleError(f"no message {subject!r} in {folder}")

    def _launch(self) -> Iterator[Action]:
        """Dock, taskbar or Activities: bring up the viewer (the app may be closed)."""
        yield from self.d.launch(self.app.app_id)

    def _viewer(self) -> Iterator[Action]:
        """Focus the viewer with no dialog in front (a replan may find one open)."""
        d = self.d
        yield from d.clear_overlays()
        for _ in range(6):
            dlg = next((w for w in d.desk.windows_of(self.app.app_id) if w.is_dialog), None)
            if dlg is None:
                break
            if d.desk.focused_window is not dlg:
                yield from d.focus(dlg.modal_for)
            yield d.keys("escape")
        win = self.app.viewer()
        if win is None:
            yield from self._launch()
            win = self.app.viewer()
            if win is None:
                raise OracleError("the mail viewer did not open")
        yield from d.focus(win)
        return win

    def _folder(self, win: Window, folder: str) -> Iterator[Action]:
        if win.data.get("folder") != folder:
            yield from self.d.select_row(win, "mail.sidebar", folder)

    def _select(self, win: Window, index: int) -> Iterator[Action]:
        d = self.d
        msg = self.app.inbox[index]
        yield from self._folder(win, msg["folder"])
        key = f"inbox:{index}"
        if win.data.get("search") and all(k != key for k, _ in self.app.visible_messages(win)):
            yield from d.set_field(win, "toolbar.search", "")
        yield from d.select_row(win, "mail.messages", key)

    def _open_message(self, subject: str, sender: str | None) -> Iterator[Action]:
        win = yield from self._viewer()
        index = self._find(subject, sender)
        yield from self._select(win, index)
        return win, index

    def _ensure_folder(self, win: Window, name: str) -> Iterator[Action]:
        """A folder the task names but the mailbox lacks (a wrong value): create it."""
        if name not in self.app.user_folders():
            yield from self._new_folder_dialog(win, name, commit=True)

    def _other_folder(self, target: str) -> str:
        others = [f for f in self.app.user_folders() if f != target]
        return others[0] if others else self.app.junk_name

    # -- composing

    def _new_compose(self, win: Window) -> Iterator[Action]:
        d = self.d
        if self.app.theme_name == "macos":
            yield d.keys("mod", "n")
        else:
            yield d.click(win, "toolbar.new")
        cw = d.desk.focused_window
        if cw is None or cw.data.get("kind") != "compose":
            raise OracleError("no compose window opened")
        return cw

    def _type_body(self, cw: Window, text: str) -> Iterator[Action]:
        d = self.d
        yield d.click(cw, "compose.body")
        yield d.keys(*(("mod", "up") if self.app.theme_name == "macos" else ("ctrl", "home")))
        yield d.type(text)

    def _fill(self, cw: Window, **fields: str | None) -> Iterator[Action]:
        for key in ("to", "cc", "bcc", "subject"):
            if fields.get(key) is not None:
                yield from self.d.set_field(cw, f"compose.{key}", fields[key])
        if fields.get("body"):
            yield from self._type_body(cw, fields["body"])

    def _send(self, cw: Window) -> Iterator[Action]:
        if not self.skip_commit:  # the near miss: written but never sent
            yield self.d.click(cw, "compose.send")

    def _compose(self, to: str, subject: str, body: str, cc: str | None = None) -> Iterator[Action]:
        win = yield from self._viewer()
        cw = yield from self._new_compose(win)
        fields: dict[str, str | None] = {"to": to, "cc": cc, "subject": subject, "body": body}
        if self.wrong_place:  # the address in the wrong field
            if cc is None:
                fields.update(to=None, cc=to)
            else:
                fields.update(cc=None, bcc=cc)
        yield from self._fill(cw, **fields)
        yield from self._send(cw)

    def _draft(self, to: str, subject: str, body: str) -> Iterator[Action]:
        d = self.d
        win = yield from self._viewer()
        cw = yield from self._new_compose(win)
        if self.wrong_place:  # subject and text swapped
            subject, body = body, subject
        yield from self._fill(cw, to=to, subject=subject, body=body)
        yield d.chrome(cw, "close")
        dlg = d.dialog(cw)
        yield d.click(dlg, "confirm.dont_save" if self.skip_commit else "confirm.save")

    def _reply(
        self, subject: str, sender: str, text: str, everyone: str | None = None
    ) -> Iterator[Action]:
        d = self.d
        win, _ = yield from self._open_message(subject, sender)
        wrong = self.wrong_place and everyone is not None
        if self.app.theme_name == "macos":
            yield d.keys(*(("mod", "shift", "r") if everyone and not wrong else ("mod", "r")))
        else:
            yield d.click(win, "toolbar.reply_all" if everyone and not wrong else "toolbar.reply")
        cw = d.desk.focused_window
        if wrong:  # Reply instead of Reply All, the other person added as Bcc
            yield from d.set_field(cw, "compose.bcc", everyone)
        if self.wrong_place and everyone is None:  # the answer typed as the subject
            yield from d.set_field(cw, "compose.subject", text)
        else:
            yield from self._type_body(cw, text)
        yield from self._send(cw)

    def _forward(self, subject: str, sender: str, to: str) -> Iterator[Action]:
        d = self.d
        win, _ = yield from self._open_message(subject, sender)
        shortcut = {"macos": ("mod", "shift", "f"), "linux": ("mod", "l")}.get(self.app.theme_name)
        if shortcut:
            yield d.keys(*shortcut)
        else:
            yield d.click(win, "toolbar.forward")
        cw = d.desk.focused_window
        yield from d.set_field(cw, "compose.cc" if self.wrong_place else "compose.to", to)
        yield from self._send(cw)

    def _attach(self, to: str, subject: str, file: str) -> Iterator[Action]:
        d = self.d
        win = yield from self._viewer()
        cw = yield from self._new_compose(win)
        field = "cc" if self.wrong_place else "to"
        yield from self._fill(cw, **{field: to, "subject": subject})
        yield d.click(cw, "compose.attach")
        dlg = d.dialog(cw)
        if dlg.data["folder"] != "Documents":
            yield from d.choose(dlg, "open.folder", "Documents")
        names = [n for n, is_dir in d.desk.fs.listdir("~/Documents") if not is_dir]
        if file in names:
            yield from d.select_row(dlg, "open.files", file, kind="double_click")
        else:  # a file that is not there (a wrong value): sent without it
            yield d.click(dlg, "open.cancel")
        yield from self._send(cw)

    # -- one message

    def _save_attachment(
        self, subject: str, sender: str, file: str, folder: str
    ) -> Iterator[Action]:
        d = self.d
        win, index = yield from self._open_message(subject, sender)
        files = self.app.inbox[index].get("attachments", [])
        if not files:
            raise OracleError("the message has no attachment")
        j = files.index(file) if file in files else 0
        yield d.click(win, f"read.attachment.{j}")
        dlg = d.dialog(win)
        if files[j] != file:
            yield from d.set_field(dlg, "save.name", file)
        if self.wrong_place:  # saved, but to another folder
            folder = "Documents" if folder != "Documents" else "Downloads"
        if dlg.data["folder"] != folder:
            yield from d.choose(dlg, "save.folder", folder)
        yield d.click(dlg, "save.cancel" if self.skip_commit else "save.ok")

    def _neighbour(self, win: Window, index: int, unless: str | None = None) -> int:
        """Another message of the same list: the wrong_place near miss for one-message
        tasks; one whose ``unless`` flag is not already set, so the action applies."""
        others = [
            int(k.split(":")[1])
            for k, m in self.app.visible_messages(win)
            if k != f"inbox:{index}" and not (unless and m.get(unless))
        ]
        if not others:
            raise OracleError("no other message to pick")
        return others[0]

    def _flag(self, subject: str, sender: str) -> Iterator[Action]:
        d = self.d
        win, index = yield from self._open_message(subject, sender)
        if self.skip_commit:
            return
        if self.wrong_place:
            yield from self._select(win, self._neighbour(win, index, unless="flagged"))
        if self.app.theme_name == "macos":
            yield from d.menu(win, "Message", self.app.words["flag"])
        elif self.app.theme_name == "windows":
            yield d.click(win, "toolbar.flag")
        else:
            key = win.data["selected"]
            yield from d.context(win, "mail.messages", key, self.app.words["flag"])

    def _unread(self, subject: str, sender: str) -> Iterator[Action]:
        win, index = yield from self._open_message(subject, sender)
        if self.skip_commit:
            return
        if self.wrong_place:
            index = self._neighbour(win, index)
            yield from self._select(win, index)
        # The row is named by the message, not read back from the selection: an action in
        # between (an epsilon policy's) may have moved or cleared the selection. The
        # right-click selects the row, and selecting a message marks it read, so its menu
        # then offers "Mark as Unread".
        yield from self.d.context(win, "mail.messages", f"inbox:{index}", self.app.words["unread"])

    def _drag_to_folder(self, win: Window, key: str, folder: str) -> Iterator[Action]:
        yield from self.d.drag_row(win, "mail.messages", key, "mail.sidebar", folder)

    def _move(self, subject: str, sender: str, folder: str) -> Iterator[Action]:
        d = self.d
        win = yield from self._viewer()
        yield from self._ensure_folder(win, folder)
        win, index = yield from self._open_message(subject, sender)
        if self.skip_commit:
            return
        if self.wrong_place:
            folder = self._other_folder(folder)
        if self.app.theme_name == "macos":  # drag and drop onto the mailbox
            yield from self._drag_to_folder(win, f"inbox:{index}", folder)
        elif self.app.theme_name == "windows":  # the Move to button of the ribbon
            yield from d.choose(win, "toolbar.move", folder)
        else:  # the context menu's Move To submenu
            yield from d.context(win, "mail.messages", f"inbox:{index}", self.app.words["move_to"])
            yield from self._popup_choose(folder)

    def _popup_choose(self, label: str) -> Iterator[Action]:
        d = self.d
        popup = d.desk.popup
        if popup is None:
            raise OracleError("no menu open")
        for item, r in popup.item_rects():
            if item.label == label:
                yield d.click_at(*r.center)
                return
        raise OracleError(f"no {label!r} in the open menu")

    def _delete(self, subject: str, sender: str) -> Iterator[Action]:
        d = self.d
        win, _ = yield from self._open_message(subject, sender)
        if self.skip_commit:
            return
        if self.wrong_place:  # into Junk instead of the trash
            yield d.click(win, "toolbar.junk")
            return
        yield d.keys("backspace" if self.app.theme_name == "macos" else "delete")

    def _junk(self, subject: str, sender: str) -> Iterator[Action]:
        d = self.d
        win, _ = yield from self._open_message(subject, sender)
        if self.skip_commit:
            return
        if self.wrong_place:  # deleted instead of reported as junk
            yield d.click(win, "toolbar.delete")
        elif self.app.theme_name == "windows":
            yield from d.menu(win, "Home", "Report Junk")
        else:
            yield d.click(win, "toolbar.junk")

    # -- folders

    def _new_folder_dialog(self, win: Window, name: str, *, commit: bool) -> Iterator[Action]:
        d = self.d
        if self.app.theme_name == "macos":
            yield from d.menu(win, "Mailbox", self.app.words["new_folder"])
        elif self.app.theme_name == "windows":
            yield from d.context(win, "mail.sidebar", "Inbox", self.app.words["new_folder"])
        else:
            yield from d.menu(win, "File", self.app.words["new_folder"])
        dlg = d.dialog(win)
        yield from d.set_field(dlg, "folder.name", name)
        yield d.click(dlg, "form.ok" if commit else "form.cancel")

    def _create_folder(self, name: str) -> Iterator[Action]:
        win = yield from self._viewer()
        if self.wrong_place:  # typed into the search field instead
            yield from self.d.set_field(win, "toolbar.search", name)
            return
        yield from self._new_folder_dialog(win, name, commit=not self.skip_commit)

    def _folder_read(self, folder: str) -> Iterator[Action]:
        d = self.d
        win = yield from self._viewer()
        yield from self._ensure_folder(win, folder)
        if self.wrong_place:  # the Inbox marked read instead
            folder = "Inbox"
        if self.skip_commit:  # opened one message only
            yield from self._folder(win, folder)
            keys = [k for k, _ in self.app.visible_messages(win)]
            if keys:
                yield from d.select_row(win, "mail.messages", keys[0])
            return
        yield from d.context(win, "mail.sidebar", folder, self.app.words["all_read"])

    def _move_all(self, sender: str, folder: str) -> Iterator[Action]:
        d = self.d
        win = yield from self._viewer()
        yield from self._ensure_folder(win, folder)
        yield from self._folder(win, "Inbox")
        yield from d.set_field(win, "toolbar.search", sender)
        if self.wrong_place:
            folder = self._other_folder(folder)
        for _ in range(20):
            keys = [
                k
                for k, m in self.app.visible_messages(win)
                if m.get("from", "").lower() == sender.lower()
            ]
            if not keys:
                break
            yield from self._drag_to_folder(win, keys[0], folder)
            if self.skip_commit:  # only the first one moved
                break
        yield from d.set_field(win, "toolbar.search", "")

    # -- settings

    def _open_settings(self, win: Window, tab: str) -> Iterator[Action]:
        d = self.d
        look = self.app.theme_name
        if look == "macos":
            yield from d.menu(win, self.app.name, "Settings…")
        elif look == "windows":
            yield from d.menu(
                win, "File", "Manage Rules & Alerts…" if tab == "rules" else "Options"
            )
        else:
            yield from d.menu(
                win, "Tools", "Message Filters" if tab == "rules" else "Account Settings"
            )
        dlg = d.dialog(win)
        label = self.app.tab_label(tab)
        if dlg.data["values"]["tab"] != label:
            tabs = d.widget(dlg, "settings.tabs")
            r = first_of((r for lbl, r in tabs.tab_rects() if lbl == label), f"tab {label!r}")
            yield d.click_at(*d.visible_point(dlg, r, "settings.tabs"))
        return dlg

    def _rule(self, person: dict[str, Any], folder: str) -> Iterator[Action]:
        d = self.d
        win = yield from self._viewer()
        yield from self._ensure_folder(win, folder)
        dlg = yield from self._open_settings(win, "rules")
        yield d.click(dlg, "rules.add")
        form = d.dialog(dlg)
        yield from d.set_field(form, "rule.name", f"Mail from {person['first']}")
        yield from d.set_field(form, "rule.from", person["email"])
        if self.wrong_place:
            folder = self._other_folder(folder)
        if form.data["values"]["folder"] != folder:
            yield from d.choose(form, "rule.folder", folder)
        yield d.click(form, "form.cancel" if self.skip_commit else "form.ok")
        yield d.click(dlg, "settings.ok")

    def _signature(self, sig: str) -> Iterator[Action]:
        d = self.d
        win = yield from self._viewer()
        if self.wrong_place:  # typed into a new message instead of the settings
            cw = yield from self._new_compose(win)
            yield from self._type_body(cw, sig)
            return
        dlg = yield from self._open_settings(win, "signature")
        yield from d.set_field(dlg, "settings.signature", sig)
        yield d.click(dlg, "settings.cancel" if self.skip_commit else "settings.ok")

"""Compose windows, owned by :class:`Composer` (the app's ``composer``): new messages,
replies and forwards (the signature, then the quoted message), drafts, Send with its
address checks, Attach, and the save-a-draft question on close.

A compose window's fields live in its ``data["c"]``; what a checker reads (``drafts``,
``sent``) is the app's state, reached through :class:`MailHost`.
"""

from __future__ import annotations

from typing import Any, Protocol

from cua_bench.envs.sim import dialogs
from cua_bench.envs.sim import fs as paths
from cua_bench.envs.sim.apps.mail.data import ME, display_name, parse_addresses, record
from cua_bench.envs.sim.desktop import Desktop
from cua_bench.envs.sim.window import Window


class MailHost(Protocol):
    """What the composer needs of the app (``MailApp``)."""

    desktop: Desktop
    state: dict[str, Any]

    @property
    def drafts(self) -> list[dict[str, Any]]: ...
    @property
    def sent(self) -> list[dict[str, Any]]: ...
    @property
    def words(self) -> dict[str, str]: ...
    @property
    def theme_name(self) -> str: ...
    def open_window(
        self,
        title: str,
        *,
        size: tuple[int, int] | None = None,
        data: dict[str, Any] | None = None,
    ) -> Window: ...
    def main_windows(self) -> list[Window]: ...
    def selected_message(self, win: Window) -> dict[str, Any] | None: ...
    def forget_selection(self, box: str) -> None: ...
    def touch(self) -> None: ...
    def error(self, win: Window, message: str) -> None: ...


class Composer:
    """The compose windows of one mail app."""

    def __init__(self, mail: MailHost) -> None:
        self.mail = mail

    def compose(
        self,
        *,
        to: list[str] | None = None,
        cc: list[str] | None = None,
        subject: str = "",
        body: str = "",
        files: list[str] | None = None,
        draft: dict[str, Any] | None = None,
        focus: str = "compose.to",
    ) -> Window:
        if draft is None:  # a new message: the signature, then the quoted message
            parts = [p for p in (self.mail.state.get("signature") or "", body) if p]
            body = "\n\n" + "\n\n".join(parts) if parts else ""
        c = {
            "to": ", ".join(to or []),
            "cc": ", ".join(cc or []),
            "bcc": ", ".join(draft.get("bcc", []) if draft else []),
            "subject": subject,
            "body": body,
            "attachments": list(files or []),
            "draft": draft,
            "modified": False,
        }
        win = self.mail.open_window(
            self.compose_title(c), size=(680, 540), data={"kind": "compose", "c": c}
        )
        win.focus_id = focus
        win.ui["compose.body"] = {"caret": 0, "anchor": None}  # the caret starts above the quote
        return win

    def new_message(self) -> Window:
        return self.compose()

    def edit_draft(self, draft: dict[str, Any]) -> None:
        for win in self.mail.main_windows():
            if win.data.get("kind") == "compose" and win.data["c"]["draft"] is draft:
                self.mail.desktop.raise_window(win)
                return
        self.compose(
            to=draft["to"],
            cc=draft["cc"],
            subject=draft["subject"],
            body=draft["body"],
            files=draft["attachments"],
            draft=draft,
        )

    def _quote(self, msg: dict[str, Any], forward: bool) -> str:
        sender = f"{display_name(msg['from'])} <{msg['from']}>"
        if self.mail.theme_name == "windows":
            head = (
                f"From: {sender}\nSent: Today\nTo: {', '.join(msg['to'])}\n"
                f"Subject: {msg['subject']}"
            )
            return "________________________________\n" + head + "\n\n" + msg["body"]
        if forward:
            title = (
                "Begin forwarded message:"
                if self.mail.theme_name == "macos"
                else "-------- Forwarded Message --------"
            )
            return f"{title}\n\nFrom: {sender}\nSubject: {msg['subject']}\n\n{msg['body']}"
        quoted = "\n".join("> " + line for line in msg["body"].split("\n"))
        return f"On Today, {sender} wrote:\n\n{quoted}"

    def _prefixed(self, prefix: str, subject: str) -> str:
        return subject if subject.lower().startswith(prefix.strip().lower()) else prefix + subject

    def reply(self, win: Window, everyone: bool = False) -> None:
        msg = self.mail.selected_message(win)
        if msg is None:
            return
        to, cc = [msg["from"]], []
        if everyone:
            to += [a for a in msg.get("to", []) if a.lower() != ME and a not in to]
            cc = [a for a in msg.get("cc", []) if a.lower() != ME]
        self.compose(
            to=to,
            cc=cc,
            subject=self._prefixed(self.mail.words["re"], msg["subject"]),
            body=self._quote(msg, forward=False),
            focus="compose.body",
        )

    def forward(self, win: Window) -> None:
        msg = self.mail.selected_message(win)
        if msg is None:
            return
        self.compose(
            subject=self._prefixed(self.mail.words["fwd"], msg["subject"]),
            body=self._quote(msg, forward=True),
            files=msg.get("attachments", []),
        )

    def compose_title(self, c: dict[str, Any]) -> str:
        subject = c["subject"].strip()
        if self.mail.theme_name == "macos":
            return subject or "New Message"
        if self.mail.theme_name == "windows":
            return f"{subject or 'Untitled'} - Message"
        return f"Write: {subject or '(no subject)'} - Thunderbird"

    def _compose_record(self, c: dict[str, Any]) -> dict[str, Any]:
        fields = [parse_addresses(c[k])[0] for k in ("to", "cc", "bcc")]
        return record(*fields, c["subject"].strip(), c["body"], c["attachments"])

    def save_draft(self, win: Window) -> None:
        c = win.data["c"]
        rec = self._compose_record(c)
        draft = c.get("draft")
        if draft is not None and any(d is draft for d in self.mail.drafts):
            draft.clear()
            draft.update(rec)
        else:
            self.mail.drafts.append(rec)
            c["draft"] = rec
        c["modified"] = False
        self.mail.touch()

    def send(self, win: Window) -> None:
        c = win.data["c"]
        problems = [t for k in ("to", "cc", "bcc") for t in parse_addresses(c[k])[1]]
        if problems:
            return self.mail.error(
                win, f"“{problems[0]}” does not appear to be a valid email address."
            )
        rec = self._compose_record(c)
        if not (rec["to"] or rec["cc"] or rec["bcc"]):
            return self.mail.error(win, "This message has no recipients. Add at least one address.")
        draft = c.get("draft")
        if draft is not None and any(d is draft for d in self.mail.drafts):
            self.mail.drafts[:] = [d for d in self.mail.drafts if d is not draft]
            self.mail.forget_selection("drafts")
        self.mail.sent.append(rec)
        self.mail.desktop.close_window(win)
        self.mail.touch()

    def error(self, win: Window, message: str) -> None:
        dialogs.confirm_dialog(win, message, [("ok", "OK", None, True)])

    def close_compose(self, win: Window) -> None:
        c = win.data["c"]
        if not c.get("modified"):
            self.mail.desktop.close_window(win)
            return

        def save_and_close() -> None:
            self.save_draft(win)
            self.mail.desktop.close_window(win)

        look = self.mail.theme_name
        message = {
            "macos": "Do you want to save this message as a draft?",
            "windows": "Want to save your changes to this message?",
            "linux": "Save this message to your Drafts folder?",
        }[look]
        discard = ("dont_save", "No" if look == "windows" else "Don't Save")
        save = ("save", "Yes" if look == "windows" else "Save")
        buttons = [
            (discard[0], discard[1], lambda: self.mail.desktop.close_window(win), False),
            ("cancel", "Cancel", None, False),
            (save[0], save[1], save_and_close, True),
        ]
        if look == "windows":
            buttons = [buttons[2], buttons[0], buttons[1]]
        dialogs.confirm_dialog(win, message, buttons)

    def attach_dialog(self, win: Window) -> None:
        def attach(path: str) -> None:
            c = win.data["c"]
            c["attachments"] = [*c["attachments"], paths.name(path)]
            c["modified"] = True
            self.mail.touch()

        dialogs.open_file_dialog(win, folder="Documents", on_open=attach)

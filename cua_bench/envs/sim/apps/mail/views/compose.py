"""The compose window: Send / Attach (/ Save) toolbar, To, Cc, Bcc, Subject, the
attachments line and the body, editing the window's compose data (``win.data["c"]``)."""

from __future__ import annotations

from collections.abc import Callable

from cua_bench.envs.sim.apps.mail.views.commands import MailCommands
from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.text import text_width
from cua_bench.envs.sim.widgets import Button, Label, Panel, TextField, Widget
from cua_bench.envs.sim.window import Window


def build_compose(mail: MailCommands, win: Window) -> Widget:
    c = win.content()
    t = win.theme
    data = win.data["c"]
    w = mail.words
    win.title = mail.composer.compose_title(data)

    def setter(key: str) -> Callable[[str], None]:
        def set_(text: str) -> None:
            data[key] = text
            data["modified"] = True

        return set_

    bar = Rect(c.x, c.y, c.w, 44)
    tools: list[Widget] = [
        Button(
            "compose.send",
            Rect(10, c.y + 8, 80, 28),
            w["send"],
            lambda: mail.composer.send(win),
            primary=True,
        ),
        Button(
            "compose.attach",
            Rect(98, c.y + 8, text_width(w["attach"], 13) + 24, 28),
            w["attach"],
            lambda: mail.composer.attach_dialog(win),
        ),
    ]
    if mail.theme_name == "linux":
        tools.append(
            Button(
                "compose.save",
                Rect(200, c.y + 8, 70, 28),
                "Save",
                lambda: mail.composer.save_draft(win),
            )
        )
    children: list[Widget] = [Panel("compose.toolbar", bar, tools, color=t.color("sidebar"))]
    y = c.y + 52
    for key, label in (("to", "To:"), ("cc", "Cc:"), ("bcc", "Bcc:"), ("subject", "Subject:")):
        children.append(
            Label(f"compose.{key}_label", Rect(14, y, 70, 28), label, color=t.color("muted"))
        )
        children.append(
            TextField(f"compose.{key}", Rect(90, y, c.w - 104, 28), data[key], setter(key))
        )
        y += 34
    if data["attachments"]:
        children.append(
            Label(
                "compose.attachments",
                Rect(14, y, c.w - 28, 24),
                "Attachments: " + ", ".join(data["attachments"]),
            )
        )
        y += 28
    children.append(
        TextField(
            "compose.body",
            Rect(0, y + 4, c.w, c.bottom - y - 4),
            data["body"],
            setter("body"),
            multiline=True,
            wrap=True,
        )
    )
    return Panel("compose", c, children)

"""Mail's menus: the viewer's (File, Mailbox / Home / Folder, Message, Tools as each look
names them), the compose window's, and the items of the selected message shared by the
menus and the message list's context menu."""

from __future__ import annotations

from cua_bench.envs.sim.apps.mail.views.commands import MailCommands
from cua_bench.envs.sim.widgets import Menu, MenuItem
from cua_bench.envs.sim.window import Window


def message_items(mail: MailCommands, win: Window) -> list[MenuItem]:
    """What can be done to the selected message (menus and the context menu)."""
    w = mail.words
    msg = mail.selected_message(win)
    has = msg is not None
    look = mail.theme_name
    fwd_key = {"macos": ("mod", "shift", "f"), "windows": ("mod", "f"), "linux": ("mod", "l")}[look]
    unread_key = {"macos": ("mod", "shift", "u"), "windows": ("mod", "u"), "linux": None}[look]
    junk = has and msg["folder"] == mail.junk_name
    return [
        MenuItem(
            "Reply", action=lambda: mail.composer.reply(win), shortcut=("mod", "r"), enabled=has
        ),
        MenuItem(
            w["reply_all"],
            action=lambda: mail.composer.reply(win, everyone=True),
            shortcut=("mod", "shift", "r"),
            enabled=has,
        ),
        MenuItem(
            "Forward", action=lambda: mail.composer.forward(win), shortcut=fwd_key, enabled=has
        ),
        MenuItem(
            w["read"] if has and not msg["read"] else w["unread"],
            action=lambda: mail.toggle_read(win),
            shortcut=unread_key,
            enabled=has,
            separator_before=True,
        ),
        MenuItem(
            w["unflag"] if has and msg.get("flagged") else w["flag"],
            action=lambda: mail.toggle_flag(win),
            shortcut=("mod", "shift", "l") if look == "macos" else None,
            enabled=has,
        ),
        MenuItem(
            w["not_junk"]
            if junk
            else {"macos": "Move to Junk", "windows": "Report Junk", "linux": "Mark as Junk"}[look],
            action=lambda: mail.toggle_junk(win),
            shortcut=("mod", "shift", "j") if look == "macos" else None,
            enabled=has,
            separator_before=True,
        ),
        MenuItem(w["move_to"], action=lambda: mail.move_popup(win), enabled=has),
        MenuItem(
            "Delete" if look != "linux" else "Delete Message",
            action=lambda: mail.delete(win),
            enabled=mail.selected(win) is not None,
        ),
    ]


def viewer_menus(mail: MailCommands, win: Window) -> list[Menu]:
    w = mail.words
    look = mail.theme_name
    msg = mail.selected_message(win)
    files = bool(msg and msg.get("attachments"))
    new = MenuItem(w["new"], action=mail.composer.new_message, shortcut=("mod", "n"))
    save_files = MenuItem("Save Attachments…", action=lambda: mail.save_all(win), enabled=files)
    new_folder = MenuItem(w["new_folder"], action=lambda: mail.new_folder_dialog(win))
    all_read = MenuItem(w["all_read"], action=lambda: mail.mark_all_read(win.data["folder"]))
    close = MenuItem(
        "Close",
        action=lambda: mail.request_close(win),
        shortcut=("mod", "w"),
        separator_before=True,
    )
    if look == "macos":
        return [
            Menu("File", [new, save_files, close]),
            Menu("Mailbox", [new_folder, all_read]),
            Menu(
                "Message",
                [
                    *message_items(mail, win),
                    MenuItem(
                        "Apply Rules",
                        action=mail.apply_rules,
                        shortcut=("mod", "alt", "l"),
                        separator_before=True,
                    ),
                ],
            ),
        ]
    if look == "windows":
        return [
            Menu(
                "File",
                [
                    new,
                    save_files,
                    MenuItem(
                        "Options",
                        action=lambda: mail.settings_dialog(win),
                        separator_before=True,
                    ),
                    MenuItem(
                        "Manage Rules & Alerts…",
                        action=lambda: mail.settings_dialog(win, "rules"),
                    ),
                    close,
                ],
            ),
            Menu("Home", [*message_items(mail, win)]),
            Menu(
                "Folder",
                [
                    MenuItem(
                        w["new_folder"],
                        action=lambda: mail.new_folder_dialog(win),
                        shortcut=("mod", "shift", "e"),
                    ),
                    all_read,
                    MenuItem("Run Rules Now", action=mail.apply_rules),
                ],
            ),
        ]
    return [
        Menu("File", [new, new_folder, save_files, close]),
        Menu("Message", [*message_items(mail, win), all_read]),
        Menu(
            "Tools",
            [
                MenuItem(
                    "Message Filters",
                    action=lambda: mail.settings_dialog(win, "rules"),
                    separator_before=True,
                ),
                MenuItem("Run Filters on Folder", action=mail.apply_rules),
                MenuItem("Account Settings", action=lambda: mail.settings_dialog(win, "signature")),
            ],
        ),
    ]


def compose_menus(mail: MailCommands, win: Window) -> list[Menu]:
    look = mail.theme_name
    send_key = ("mod", "shift", "d") if look == "macos" else ("mod", "enter")
    send = MenuItem(
        "Send" if look != "linux" else "Send Now",
        action=lambda: mail.composer.send(win),
        shortcut=send_key,
    )
    attach = MenuItem(
        "Attach Files…" if look == "macos" else "Attach File…",
        action=lambda: mail.composer.attach_dialog(win),
        shortcut=("mod", "shift", "a"),
    )
    save = MenuItem(
        "Save" if look != "linux" else "Save as Draft",
        action=lambda: mail.composer.save_draft(win),
        shortcut=("mod", "s"),
    )
    close = MenuItem(
        "Close",
        action=lambda: mail.request_close(win),
        shortcut=("mod", "w"),
        separator_before=True,
    )
    if look == "macos":
        return [
            Menu(
                "File",
                [
                    MenuItem(
                        "New Message", action=mail.composer.new_message, shortcut=("mod", "n")
                    ),
                    attach,
                    save,
                    close,
                ],
            ),
            Menu("Message", [send]),
        ]
    if look == "windows":
        return [Menu("File", [save, close]), Menu("Message", [send]), Menu("Insert", [attach])]
    return [Menu("File", [send, attach, save, close])]

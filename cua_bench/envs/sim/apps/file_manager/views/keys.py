"""The file manager's keyboard shortcuts in each look: the keys the file list and the
sidebar answer (Finder's Command keys, File Explorer's F2 / Delete / Alt+arrows, Files'
Ctrl keys), as a table from (key, modifiers) to what the key does."""

from __future__ import annotations

from collections.abc import Callable

from cua_bench.envs.sim.apps.file_manager.data import TRASH, VIEWS
from cua_bench.envs.sim.apps.file_manager.views.commands import FileManagerCommands
from cua_bench.envs.sim.window import Window


def shortcuts(
    cmd: FileManagerCommands, win: Window
) -> dict[tuple[str, frozenset[str]], Callable[[], None]]:
    """(key, modifiers) -> what it does, in this look (File Explorer has no menu bar)."""
    look = cmd.theme_name
    sel = lambda: cmd.selected(win)  # noqa: E731
    in_trash = cmd.here == TRASH

    def on_sel(fn: Callable[[str], None]) -> Callable[[], None]:
        return lambda: sel() and fn(sel())

    m = frozenset
    table: dict[tuple[str, frozenset[str]], Callable[[], None]] = {
        ("c", m({"mod"})): on_sel(lambda k: cmd.copy(win, k)),
        ("v", m({"mod"})): lambda: cmd.paste(win),
        ("f", m({"mod"})): lambda: cmd.start_search(win),
        ("n", m({"mod", "shift"})): lambda: cmd.new_folder(win),
    }
    if look == "macos":
        delete = (
            on_sel(lambda k: cmd.files.restore(k))
            if in_trash
            else on_sel(lambda k: cmd.files.trash(k))
        )
        table.update(
            {
                ("enter", m()): on_sel(lambda k: cmd.start_rename(win, k)),
                ("down", m({"mod"})): on_sel(lambda k: cmd.activate_entry(win, k)),
                ("o", m({"mod"})): on_sel(lambda k: cmd.activate_entry(win, k)),
                ("up", m({"mod"})): lambda: cmd.go_up(win),
                ("[", m({"mod"})): lambda: cmd.go_back(win),
                ("]", m({"mod"})): lambda: cmd.go_back(win, forward=True),
                ("backspace", m({"mod"})): delete,
                ("delete", m({"mod"})): delete,
                ("backspace", m({"mod", "alt"})): on_sel(lambda k: cmd.confirm_delete(win, k)),
                ("delete", m({"mod", "alt"})): on_sel(lambda k: cmd.confirm_delete(win, k)),
                ("backspace", m({"mod", "shift"})): lambda: cmd.confirm_empty_trash(win),
                ("d", m({"mod"})): on_sel(lambda k: cmd.duplicate(win, k)),
                ("i", m({"mod"})): on_sel(lambda k: cmd.info_dialog(win, k)),
                ("v", m({"mod", "alt"})): lambda: cmd.paste(win, move=True),
                (".", m({"mod", "shift"})): lambda: cmd.toggle_hidden(),
                ("period", m({"mod", "shift"})): lambda: cmd.toggle_hidden(),
                ("t", m({"mod", "ctrl"})): on_sel(lambda k: cmd.files.add_favorite(k)),
                ("g", m({"mod", "shift"})): lambda: cmd.go_to_folder_dialog(win),
                ("h", m({"mod", "shift"})): lambda: cmd.navigate(win, "~"),
                ("o", m({"mod", "shift"})): lambda: cmd.navigate(win, "~/Documents"),
                ("d", m({"mod", "shift"})): lambda: cmd.navigate(win, "~/Desktop"),
                ("l", m({"mod", "alt"})): lambda: cmd.navigate(win, "~/Downloads"),
            }
        )
        for i, (view, _) in enumerate(VIEWS["macos"], start=1):
            table[(str(i), m({"mod"}))] = lambda v=view: cmd.set_view(v)
        return table
    delete = (
        on_sel(lambda k: cmd.confirm_delete(win, k))
        if in_trash
        else on_sel(lambda k: cmd.files.trash(k))
    )
    table.update(
        {
            ("enter", m()): on_sel(lambda k: cmd.activate_entry(win, k)),
            ("f2", m()): on_sel(lambda k: cmd.start_rename(win, k)),
            ("delete", m()): delete,
            ("delete", m({"shift"})): on_sel(lambda k: cmd.confirm_delete(win, k)),
            ("x", m({"mod"})): on_sel(lambda k: cmd.copy(win, k, cut=True)),
            ("up", m({"alt"})): lambda: cmd.go_up(win),
            ("left", m({"alt"})): lambda: cmd.go_back(win),
            ("right", m({"alt"})): lambda: cmd.go_back(win, forward=True),
            ("enter", m({"alt"})): on_sel(lambda k: cmd.properties(win, k)),
            ("l", m({"mod"})): lambda: cmd.start_location(win),
        }
    )
    if look == "windows":
        table.update(
            {
                ("backspace", m()): lambda: cmd.go_up(win),
                ("d", m({"alt"})): lambda: cmd.start_location(win),
                ("e", m({"mod"})): lambda: cmd.start_search(win),
                ("d", m({"mod"})): delete,
            }
        )
        for i, (view, _) in enumerate(VIEWS["windows"], start=1):
            table[(str(i), m({"mod", "shift"}))] = lambda v=view: cmd.set_view(v)
    else:
        table.update(
            {
                ("h", m({"mod"})): lambda: cmd.toggle_hidden(),
                ("d", m({"mod"})): lambda: cmd.files.add_favorite(cmd.real_folder() or ""),
                ("i", m({"mod"})): on_sel(lambda k: cmd.properties(win, k)),
                ("1", m({"mod"})): lambda: cmd.set_view("list"),
                ("2", m({"mod"})): lambda: cmd.set_view("grid"),
            }
        )
    return table

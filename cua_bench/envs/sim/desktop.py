"""The desktop: windows with focus and z-order, OS bars, menus, notifications, clipboard.

``Desktop.dispatch(action)`` is the only way state changes: a structured
:class:`~cua_bench.schema.Action` is routed to the popup menu, the launcher, the OS bars,
a notification, a window's chrome or the widget under the pointer, the way a real
window manager would. Keys are named as in the schema ('cmd', 'ctrl', 'alt', 'shift',
'enter', 'a'); the theme decides which modifier is the shortcut modifier ("mod").
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from cua_bench.envs.sim import shell
from cua_bench.envs.sim.fs import FileSystem
from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.keys import KEY_ALIASES, MODIFIERS, normalize_keys, shortcut_matches
from cua_bench.envs.sim.shell import ITEM_H, Launcher, Notification, Popup
from cua_bench.envs.sim.text import text_width
from cua_bench.envs.sim.theme import Theme
from cua_bench.envs.sim.widgets import Menu, MenuItem, Widget
from cua_bench.envs.sim.window import AppLike, Window
from cua_bench.schema import Action

STEP_S = 1.0  # simulated seconds one action takes; a wait takes its own duration
WAIT_S = 5.0  # a wait without a duration (UI-TARS's wait() sleeps about 5 s)


class Desktop:
    """All windows and OS-level UI of one simulated session."""

    def __init__(self, theme: Theme, size: tuple[int, int], fs: FileSystem | None = None) -> None:
        self.theme = theme
        self.width, self.height = size
        self.fs = fs or FileSystem()
        self.windows: list[Window] = []  # bottom to top
        self.apps: dict[str, AppLike] = {}
        self.system: dict[str, Any] = {"clipboard": ""}
        self.popup: Popup | None = None
        self.launcher: Launcher | None = None
        self.notifications: list[Notification] = []
        self.held: set[str] = set()
        self.mouse_down_at: tuple[float, float] | None = None
        self.pointer: tuple[float, float] = (self.width / 2, self.height / 2)
        self.terminated: str | None = None  # 'finished' or 'fail' once the agent says so
        self.log: list[str] = []
        self.chrome_version = 0
        self._next_id = 0

    # ---------------------------------------------------------------- basics

    @property
    def clipboard(self) -> str:
        return self.system.get("clipboard", "")

    @clipboard.setter
    def clipboard(self, text: str) -> None:
        self.system["clipboard"] = text

    def new_id(self, prefix: str) -> str:
        self._next_id += 1
        return f"{prefix}{self._next_id}"

    @property
    def work_area(self) -> Rect:
        top, bottom = self.theme.top_height, self.theme.bottom_height
        return Rect(0, top, self.width, self.height - top - bottom)

    @property
    def focused_window(self) -> Window | None:
        for win in reversed(self.windows):
            if not win.minimized:
                return win
        return None

    @property
    def focused_app(self) -> AppLike | None:
        win = self.focused_window
        return win.app if win else None

    def changed(self) -> None:
        self.chrome_version += 1

    def add_window(self, win: Window) -> Window:
        self.windows.append(win)
        win.dirty, win.closed = True, False
        self.changed()
        return win

    def raise_window(self, win: Window) -> None:
        # A window and its dialogs come to the front together, dialogs on top.
        group = [w for w in self.windows if w is win or w.modal_for is win]
        for w in group:
            self.windows.remove(w)
            w.minimized = False
        self.windows.extend(sorted(group, key=lambda w: w.modal_for is not None))
        self.changed()

    def close_window(self, win: Window) -> None:
        for child in [w for w in self.windows if w.modal_for is win]:
            self.close_window(child)
        if win in self.windows:
            self.windows.remove(win)
        win.closed = True
        self.changed()

    def dialog_of(self, win: Window) -> Window | None:
        for w in reversed(self.windows):
            if w.modal_for is win:
                return w
        return None

    def windows_of(self, app_id: str) -> list[Window]:
        return [w for w in self.windows if w.app.app_id == app_id]

    def open_popup(
        self, items: list[MenuItem], anchor: Rect, *, owner: Window | None, popup_id: str
    ) -> None:
        """Open a menu below ``anchor`` (screen rect; a local rect is moved by the owner)."""
        width = max(
            [anchor.w, 160] + [text_width(i.label, self.theme.font_size) + 90 for i in items]
        )
        height = 8 + sum(ITEM_H + (8 if i.separator_before else 0) for i in items)
        x, y = anchor.x, anchor.y
        if owner is not None and popup_id.startswith(("dropdown:",)):
            x, y = x + owner.rect.x, y + owner.rect.y
        x = min(max(0, x), self.width - width)
        y = min(max(self.theme.top_height, y), max(self.theme.top_height, self.height - height))
        self.popup = Popup(items, Rect(int(x), int(y), int(width), int(height)), owner, popup_id)
        self.changed()

    def close_popup(self) -> None:
        if self.popup is not None:
            self.popup = None
            self.changed()

    def notify(self, title: str, body: str) -> Notification:
        rect = shell.notification_rect(
            self.theme, (self.width, self.height), len(self.notifications)
        )
        n = Notification(title, body, rect)
        self.notifications.append(n)
        self.changed()
        return n

    # ---------------------------------------------------------------- OS bars

    def launchable(self) -> list[AppLike]:
        return [a for a in self.apps.values() if a.launchable]

    def dock_icons(self) -> list[tuple[str, Rect]]:
        """(app id, screen rect) of the Dock / taskbar icons."""
        return shell.dock_icons(self.theme, (self.width, self.height), self.launchable())

    def start_button(self) -> Rect | None:
        return shell.start_button(self.theme, (self.width, self.height), len(self.launchable()))

    def activities_button(self) -> Rect | None:
        return shell.activities_button(self.theme)

    def top_menu_titles(self) -> list[tuple[str, Rect]]:
        """macOS menu bar: (title, rect) of the app name and the focused app's menus."""
        if not self.theme.global_menu_bar:
            return []
        win = self.focused_window
        if win is not None and win.modal_for is not None:
            win = win.modal_for  # a dialog keeps its app's menus in the menu bar
        out, x = [], 40
        app_name = win.app.name if win else "Finder"
        w = text_width(app_name, self.theme.font_size, True) + 20
        out.append(("__app__", Rect(x, 0, w, self.theme.top_height)))
        x += w
        if win is not None:
            for menu in win.menus():
                w = text_width(menu.title, self.theme.font_size) + 20
                out.append((menu.title, Rect(x, 0, w, self.theme.top_height)))
                x += w
        return out

    def open_launcher(self) -> None:
        self.launcher = shell.launcher(self.theme, (self.width, self.height), self.launchable())
        self.changed()

    # ---------------------------------------------------------------- hit testing

    def window_at(self, x: float, y: float) -> Window | None:
        for win in reversed(self.windows):
            if not win.minimized and win.rect.contains(x, y):
                return win
        return None

    def widget_path(self, win: Window, x: float, y: float) -> list[Widget]:
        """Widgets under a screen point, outermost first."""
        if win.root is None or win.dirty:
            win.rebuild()
        lx, ly = win.to_local(x, y)
        path: list[Widget] = []
        node: Widget | None = win.root
        while node is not None and node.visible and node.rect.contains(lx, ly):
            path.append(node)
            node = next(
                (c for c in reversed(node.children) if c.visible and c.rect.contains(lx, ly)), None
            )
        return path

    # ---------------------------------------------------------------- dispatch

    def dispatch(self, action: Action) -> str:
        """Apply one action; returns a short description of what it hit (for logs)."""
        kind = action.kind
        handler: Callable[[Action], str] | None = getattr(self, f"_on_{kind}", None)
        result = handler(action) if handler else "ignored"
        seconds = STEP_S
        if kind == "wait":
            seconds = action.duration_s if action.duration_s is not None else WAIT_S
        for app in list(self.apps.values()):
            app.advance(seconds)
        for app in list(self.apps.values()):
            app.sync()
        self.log.append(f"{kind}: {result}")
        return result

    def _xy(self, action: Action) -> tuple[float, float]:
        x = self.pointer[0] if action.x is None else action.x
        y = self.pointer[1] if action.y is None else action.y
        self.pointer = (x, y)
        return x, y

    def _on_click(self, a: Action) -> str:
        return self._press(*self._xy(a), clicks=1)

    def _on_double_click(self, a: Action) -> str:
        return self._press(*self._xy(a), clicks=2)

    def _on_triple_click(self, a: Action) -> str:
        return self._press(*self._xy(a), clicks=3)

    def _on_right_click(self, a: Action) -> str:
        return self._press(*self._xy(a), clicks=1, right=True)

    def _on_middle_click(self, a: Action) -> str:
        self._xy(a)
        return "middle click ignored"

    def _on_move(self, a: Action) -> str:
        self._xy(a)
        return "pointer moved"

    def _on_mouse_down(self, a: Action) -> str:
        self.mouse_down_at = self._xy(a)
        return "button down"

    def _on_mouse_up(self, a: Action) -> str:
        x, y = self._xy(a)
        start, self.mouse_down_at = self.mouse_down_at, None
        if start is None:
            return "button up"
        if abs(start[0] - x) <= 3 and abs(start[1] - y) <= 3:
            return self._press(x, y, clicks=1, right=a.button == "right")
        return self._drag(start[0], start[1], x, y)

    def _on_drag(self, a: Action) -> str:
        x0, y0 = self._xy(a)
        x1 = a.end_x if a.end_x is not None else x0
        y1 = a.end_y if a.end_y is not None else y0
        self.pointer = (x1, y1)
        return self._drag(x0, y0, x1, y1)

    def _on_wait(self, a: Action) -> str:
        return "waited"

    def _on_noop(self, a: Action) -> str:
        return "no-op"

    def _on_finished(self, a: Action) -> str:
        self.terminated = "finished"
        return "agent finished"

    def _on_fail(self, a: Action) -> str:
        self.terminated = "fail"
        return "agent gave up"

    def _on_key_down(self, a: Action) -> str:
        names = [KEY_ALIASES.get(k.lower(), k.lower()) for k in a.keys]
        if all(n in MODIFIERS for n in names):
            self.held.update(names)
            return "modifier held"
        return self._key(list(self.held) + list(a.keys))

    def _on_key_up(self, a: Action) -> str:
        for k in a.keys:
            self.held.discard(KEY_ALIASES.get(k.lower(), k.lower()))
        return "key released"

    def _on_hotkey(self, a: Action) -> str:
        return self._key(list(self.held) + list(a.keys))

    def _on_type(self, a: Action) -> str:
        text = a.text or ""
        win = self.focused_window
        if self.popup is not None or win is None:
            return "typed into nothing"
        target = win.widget(win.focus_id) if win.focus_id else None
        if target is None or not target.on_type(text, win):
            return "typed into nothing"
        self._touch(win)
        return f"typed into {target.id}"

    def _on_scroll(self, a: Action) -> str:
        x, y = self._xy(a)
        win = self.window_at(x, y)
        if win is None:
            return "scrolled nothing"
        for w in reversed(self.widget_path(win, x, y)):
            if w.on_scroll(a.direction or "down", a.amount or 3, win):
                self._touch(win)
                return f"scrolled {w.id}"
        return "scrolled nothing"

    # ---------------------------------------------------------------- pointer routing

    def _touch(self, win: Window) -> None:
        win.dirty = True
        win.app.touch()

    def _press(self, x: float, y: float, *, clicks: int, right: bool = False) -> str:
        if self.popup is not None:
            popup = self.popup
            if popup.rect.contains(x, y) and not right:
                for item, r in popup.item_rects():
                    if r.contains(x, y) and item.enabled and item.submenu is not None:
                        self.open_popup(
                            item.submenu,
                            Rect(popup.rect.right - 4, r.y - 4, 0, 0),
                            owner=popup.owner,
                            popup_id=f"submenu:{popup.id}>{item.label}",
                        )
                        return f"opened submenu {item.label!r}"
                    if r.contains(x, y) and item.enabled:
                        self.close_popup()
                        if item.action:
                            item.action()
                        if popup.owner is not None:
                            self._touch(popup.owner)
                        return f"chose menu item {item.label!r}"
                return "clicked inside menu"
            self.close_popup()
            if self.theme.name == "macos":
                return "closed menu"
        if self.launcher is not None:
            launcher = self.launcher
            self.launcher = None
            self.changed()
            for app_id, r in launcher.entries:
                if r.contains(x, y):
                    self.apps[app_id].activate()
                    return f"launched {app_id}"
            if launcher.rect.contains(x, y):
                return "clicked launcher"
        for n in reversed(self.notifications):
            if n.rect.contains(x, y):
                self.notifications.remove(n)
                self.changed()
                return "dismissed notification"
        if y < self.theme.top_height:
            return self._press_top_bar(x, y)
        if y >= self.height - self.theme.bottom_height:
            return self._press_bottom_bar(x, y)
        win = self.window_at(x, y)
        if win is None:
            return "clicked desktop"
        dialog = self.dialog_of(win)
        if dialog is not None:
            self.raise_window(win)
            return "window blocked by its dialog"
        self.raise_window(win)
        lx, ly = win.to_local(x, y)
        for name, r in win.chrome_buttons():
            if r.inset(-2).contains(lx, ly):
                return self._chrome_button(win, name)
        if win.title_bar().contains(lx, ly):
            if clicks == 2 and not win.is_dialog:
                self._toggle_maximize(win)
                return f"toggled maximize of {win.id}"
            return f"focused {win.id}"
        for menu, r in win.menu_titles():
            if r.contains(lx, ly):
                self.open_popup(
                    menu.items,
                    win.to_screen(Rect(r.x, r.bottom, r.w, 0)),
                    owner=win,
                    popup_id=f"menu:{menu.title}",
                )
                return f"opened menu {menu.title}"
        path = self.widget_path(win, x, y)
        if not path:
            return f"clicked {win.id}"
        leaf = path[-1]
        focus_target = next((w for w in reversed(path) if w.focusable and w.enabled), None)
        if focus_target is not None and not right:
            win.focus(focus_target.id)
        if right:
            for w in reversed(path):
                items = w.context_items(lx, ly, win)
                if items:
                    self._touch(win)
                    self.open_popup(
                        items, Rect(int(x), int(y), 0, 0), owner=win, popup_id=f"ctx:{w.id}"
                    )
                    return f"context menu of {w.id}"
            self._touch(win)
            return f"right-clicked {leaf.id}"
        for w in reversed(path):
            hook = {1: w.on_click, 2: w.on_double_click, 3: w.on_triple_click}[min(clicks, 3)]
            if w.enabled and hook(lx, ly, win):
                self._touch(win)
                return f"{'double-' if clicks == 2 else ''}clicked {w.id}"
        self._touch(win)
        return f"clicked {leaf.id}"

    def _chrome_button(self, win: Window, name: str) -> str:
        if name == "close":
            win.app.request_close(win)
            return f"close button of {win.id}"
        if name == "minimize":
            win.minimized = True
            self.changed()
            return f"minimized {win.id}"
        if name == "maximize":
            self._toggle_maximize(win)
            return f"toggled maximize of {win.id}"
        if name == "menu":
            items: list[MenuItem] = []
            for menu in win.menus():
                for i, item in enumerate(menu.items):
                    items.append(
                        MenuItem(
                            item.label,
                            item.action,
                            item.shortcut,
                            item.enabled,
                            item.checked,
                            separator_before=(i == 0 and bool(items)) or item.separator_before,
                            id=f"{menu.title}:{item.key}",
                            submenu=item.submenu,
                        )
                    )
            r = next(r for n, r in win.chrome_buttons() if n == "menu")
            self.open_popup(
                items,
                win.to_screen(Rect(r.x - 120, r.bottom + 4, 0, 0)),
                owner=win,
                popup_id="menu:__hamburger__",
            )
            return "opened header-bar menu"
        return "clicked chrome"

    def _toggle_maximize(self, win: Window) -> None:
        if win.maximized_from is not None:
            win.rect, win.maximized_from = win.maximized_from, None
        else:
            win.maximized_from = win.rect
            win.rect = self.work_area
        win.dirty = True
        self.changed()

    def _press_top_bar(self, x: float, y: float) -> str:
        act = self.activities_button()
        if act is not None and act.contains(x, y):
            if self.launcher is None:
                self.open_launcher()
            return "opened Activities"
        for title, r in self.top_menu_titles():
            if r.contains(x, y):
                win = self.focused_window
                if win is not None and win.modal_for is not None:
                    return "menu bar blocked by a dialog"
                if title == "__app__":
                    extra = win.app.app_menu_items(win) if win else []
                    items = (
                        [
                            *extra,
                            MenuItem(
                                f"Quit {win.app.name}",
                                action=(lambda w=win: w.app.quit()),
                                shortcut=("mod", "q"),
                                separator_before=bool(extra),
                            ),
                        ]
                        if win
                        else []
                    )
                    if items:
                        self.open_popup(
                            items, Rect(r.x, r.bottom, 0, 0), owner=win, popup_id="menu:__app__"
                        )
                    return "opened app menu"
                menu = next(m for m in win.menus() if m.title == title) if win else None
                if menu:
                    self.open_popup(
                        menu.items, Rect(r.x, r.bottom, 0, 0), owner=win, popup_id=f"menu:{title}"
                    )
                    return f"opened menu {title}"
        return "clicked top bar"

    def _press_bottom_bar(self, x: float, y: float) -> str:
        start = self.start_button()
        if start is not None and start.contains(x, y):
            if self.launcher is None:
                self.open_launcher()
            return "opened Start"
        for app_id, r in self.dock_icons():
            if r.contains(x, y):
                if app_id == "__trash__":
                    if "file_manager" in self.apps:
                        self.apps["file_manager"].open_trash()
                    return "opened Trash"
                self.apps[app_id].activate()
                return f"activated {app_id}"
        return "clicked bar"

    def _drag(self, x0: float, y0: float, x1: float, y1: float) -> str:
        if self.popup is not None:
            self.close_popup()
        win = self.window_at(x0, y0)
        if win is None or y0 < self.theme.top_height:
            return "dragged nothing"
        if self.dialog_of(win) is not None:
            return "window blocked by its dialog"
        self.raise_window(win)
        lx, ly = win.to_local(x0, y0)
        if win.title_bar().contains(lx, ly) and not any(
            r.contains(lx, ly) for _, r in win.chrome_buttons()
        ):
            area = self.work_area
            nx = int(min(max(win.rect.x + x1 - x0, area.x - win.rect.w + 80), area.right - 80))
            ny = int(min(max(win.rect.y + y1 - y0, area.y), area.bottom - 40))
            win.rect = Rect(nx, ny, win.rect.w, win.rect.h)
            win.maximized_from = None
            self.changed()
            return f"moved {win.id}"
        path = self.widget_path(win, x0, y0)
        payload, source = None, None
        for w in reversed(path):
            payload = w.drag_payload(lx, ly, win)
            if payload is not None:
                source = w
                break
        if payload is None or source is None:
            return "dragged nothing"
        if payload[0] in ("slider", "text-select"):
            ex, ey = win.to_local(x1, y1)
            source.on_drag_select(lx, ly, ex, ey, win)
            win.focus(source.id)
            self._touch(win)
            return f"dragged in {source.id}"
        if y1 >= self.height - self.theme.bottom_height:
            for app_id, r in self.dock_icons():
                if r.contains(x1, y1) and app_id == "__trash__":
                    win.app.drop_on_trash(win, payload)
                    self._touch(win)
                    return "dropped on Trash"
        target_win = self.window_at(x1, y1)
        if target_win is None:
            return "dropped on desktop"
        tx, ty = target_win.to_local(x1, y1)
        for w in reversed(self.widget_path(target_win, x1, y1)):
            if w.on_drop(payload, tx, ty, target_win):
                self._touch(target_win)
                self._touch(win)
                return f"dropped on {w.id}"
        return "dropped on nothing"

    # ---------------------------------------------------------------- keys

    def _key(self, keys: list[str]) -> str:
        key, mods = normalize_keys(keys, self.theme)
        if self.popup is not None:
            if key == "escape":
                self.close_popup()
                return "closed menu"
            self.close_popup()
        if self.launcher is not None and key == "escape":
            self.launcher = None
            self.changed()
            return "closed launcher"
        win = self.focused_window
        if win is None:
            return f"pressed {key} with no window"
        dialog = self.dialog_of(win)
        if dialog is not None:
            win = dialog
        if win.is_dialog and key == "escape" and not mods:
            win.app.dialog_cancel(win)
            return "cancelled dialog"
        if mods:
            on_bar = self.theme.global_menu_bar and not win.is_dialog
            app_items = win.app.app_menu_items(win) if on_bar else []
            for menu in [*win.menus(), Menu("__app__", app_items)]:
                for item in [i for top in menu.items for i in [top, *(top.submenu or [])]]:
                    if (
                        item.shortcut
                        and item.enabled
                        and shortcut_matches(item.shortcut, key, mods)
                    ):
                        if item.action:
                            item.action()
                        self._touch(win)
                        return f"shortcut {'+'.join(item.shortcut)} -> {item.label!r}"
        target = win.widget(win.focus_id) if win.focus_id else None
        if target is not None and target.on_key(key, mods, win):
            self._touch(win)
            return f"key {key} to {target.id}"
        if key == "tab" and not (mods - {"shift"}):
            order = win.focusables()
            if order:
                ids = [w.id for w in order]
                i = ids.index(win.focus_id) if win.focus_id in ids else -1
                step = -1 if "shift" in mods else 1
                win.focus(ids[(i + step) % len(ids)])
                return f"focus moved to {win.focus_id}"
        if key == "enter" and not mods:
            default = next(
                (
                    w
                    for w in (win.root.walk() if win.root else [])
                    if getattr(w, "primary", False) and w.enabled
                ),
                None,
            )
            if default is not None:
                default.on_click(0, 0, win)
                self._touch(win)
                return f"pressed default button {default.id}"
        if "mod" in mods and key == "w" and not win.is_dialog:
            win.app.request_close(win)
            return "closed window"
        if "mod" in mods and key == "q":
            win.app.quit()
            return "quit app"
        return f"pressed {'+'.join(sorted(mods) + [key])}"

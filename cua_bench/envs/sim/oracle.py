"""The oracle's hands: turn "click the Save button" into a real action at real pixels.

Oracles (each app's ``oracle``) are generators. Before each ``yield`` they ask the
:class:`Driver` where things are on the live desktop *now*, so the action they yield is
the one a person would take on this very screen: raise the window first if it is
covered, open the menu where this OS keeps it (the macOS menu bar, the Windows menu row,
the GNOME header-bar menu), scroll a list until the row shows.

An oracle may be resumed after actions that are not its own (an epsilon policy's random
ones), so it never trusts what it saw before a ``yield``: windows, dialogs, rows and
selections are looked up again, and when what the plan needs is gone the lookup raises
:class:`OracleError` (:meth:`Driver.live`, :func:`first_of`, the Driver's lookups), after
which the policy plans again from the screen as it is.
"""

from __future__ import annotations

import random
from collections.abc import Iterable, Iterator
from typing import TypeVar

from cua_bench.envs.sim.desktop import Desktop
from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.widgets import ListView, Widget
from cua_bench.envs.sim.window import Window
from cua_bench.schema import Action


class OracleError(RuntimeError):
    """The oracle could not find what it needed on the screen."""


T = TypeVar("T")


def first_of(items: Iterable[T], missing: str) -> T:
    """The first of ``items``; an :class:`OracleError` naming what is ``missing`` if none.

    Oracles use this instead of a bare ``next()``: an action in between two of theirs
    (an epsilon policy's random one) may have closed the window or deleted the item
    they look for, and a StopIteration raised inside a generator becomes a
    RuntimeError that would end the episode instead of a new plan."""
    for item in items:
        return item
    raise OracleError(f"no {missing}")


class Driver:
    """Geometry lookups and action builders for oracles."""

    def __init__(
        self, desktop: Desktop, *, mistake: str | None = None, rng: random.Random | None = None
    ) -> None:
        self.desk = desktop
        self.mistake = mistake
        self.rng = rng or random.Random(0)

    # ---------------------------------------------------------------- lookups

    def windows(self, app_id: str) -> list[Window]:
        return [w for w in self.desk.windows_of(app_id) if not w.is_dialog]

    def window(self, app_id: str, **data: object) -> Window:
        """The topmost main window of ``app_id`` whose data matches ``data``."""
        for win in reversed(self.windows(app_id)):
            if all(win.data.get(k) is v or win.data.get(k) == v for k, v in data.items()):
                return win
        raise OracleError(f"no window of {app_id} with {data}")

    def live(self, win: Window | None) -> Window:
        """``win`` if it is still open; the oracle's plan no longer fits otherwise.

        Oracles hold on to windows across actions, and any action in between (an epsilon
        policy's random one) may have closed them; what a closed window would show is
        built from state that may be gone, so nothing is looked up in it."""
        if win is None:
            raise OracleError("the window the plan needs is not there")
        if win.closed:
            raise OracleError(f"{win.id} was closed")
        return win

    def front(self, app_id: str) -> Window:
        """The window in front, which must be a main window of ``app_id`` (the one the
        last action opened or raised: keys the plan sends next go to it)."""
        win = self.desk.focused_window
        if win is None or win.app.app_id != app_id or win.is_dialog:
            raise OracleError(f"no window of {app_id} in front")
        return win

    def dialog(self, parent: Window) -> Window:
        dlg = self.desk.dialog_of(self.live(parent))
        if dlg is None:
            raise OracleError(f"no dialog in front of {parent.id}")
        return dlg

    def widget(self, win: Window, widget_id: str) -> Widget:
        """The widget ``widget_id`` that ``win`` shows now."""
        w = self.live(win).widget(widget_id)
        if w is None or not w.visible:
            raise OracleError(f"no widget {widget_id!r} in {win.id}")
        return w

    def local_rect(self, win: Window, widget_id: str) -> Rect:
        return self.widget(win, widget_id).rect

    def _visible(self, win: Window, x: float, y: float, widget_id: str | None = None) -> bool:
        desk = self.desk
        if desk.popup is not None and desk.popup.rect.contains(x, y):
            return False
        if any(n.rect.contains(x, y) for n in desk.notifications):
            return False
        if desk.launcher is not None and desk.launcher.rect.contains(x, y):
            return False
        if y < desk.theme.top_height or y >= desk.height - desk.theme.bottom_height:
            return False
        if desk.window_at(x, y) is not win:
            return False
        if widget_id is None:
            return True
        return any(w.id == widget_id for w in desk.widget_path(win, x, y))

    def visible_point(
        self, win: Window, local: Rect, widget_id: str | None = None
    ) -> tuple[int, int]:
        """A screen point inside ``local`` (window-local) that reaches ``win`` unobstructed."""
        r = self.live(win).to_screen(local)
        candidates = [r.center]
        for fx in (0.25, 0.75, 0.1, 0.9, 0.5):
            for fy in (0.5, 0.25, 0.75):
                candidates.append((int(r.x + fx * r.w), int(r.y + fy * r.h)))
        for x, y in candidates:
            if self._visible(win, x, y, widget_id):
                return x, y
        raise OracleError(f"{widget_id or 'area'} of {win.id} is covered")

    # ---------------------------------------------------------------- atomic actions

    def click_at(self, x: float, y: float, kind: str = "click") -> Action:
        return Action(kind=kind, x=float(x), y=float(y))

    def chrome(self, win: Window, name: str) -> Action:
        """A click on ``win``'s close / minimize / maximize / header-bar menu button."""
        r = first_of((r for n, r in self.live(win).chrome_buttons() if n == name), f"{name} button")
        return self.click_at(*self.visible_point(win, r))

    def click(self, win: Window, widget_id: str, *, kind: str = "click") -> Action:
        x, y = self.visible_point(win, self.local_rect(win, widget_id), widget_id)
        return self.click_at(x, y, kind)

    def row_point(self, win: Window, list_id: str, key: str, width: int = 200) -> tuple[int, int]:
        """An unobstructed screen point on ``key``'s row (its first ``width`` pixels)."""
        lv = self.live(win).widget(list_id)
        if not isinstance(lv, ListView):
            raise OracleError(f"{list_id!r} is not a list")
        r = lv.row_rect(key, win)
        if r is None:
            raise OracleError(f"row {key!r} of {list_id!r} is not in view")
        return self.visible_point(win, Rect(r.x, r.y, min(r.w, width), r.h), list_id)

    def click_row(self, win: Window, list_id: str, key: str, *, kind: str = "click") -> Action:
        return self.click_at(*self.row_point(win, list_id, key), kind)

    def type(self, text: str) -> Action:
        return Action(kind="type", text=text)

    def keys(self, *keys: str) -> Action:
        mod = self.desk.theme.modifier
        return Action(kind="hotkey", keys=[mod if k == "mod" else k for k in keys])

    def finish(self) -> Action:
        return Action(kind="finished", text="Done.")

    # ---------------------------------------------------------------- composites

    def clear_overlays(self) -> Iterator[Action]:
        """Close an open menu or launcher, dismiss notifications."""
        if self.desk.popup is not None or self.desk.launcher is not None:
            yield self.keys("escape")
        while self.desk.notifications:
            n = self.desk.notifications[-1]
            yield self.click_at(*n.close_rect.center)

    def focus(self, win: Window) -> Iterator[Action]:
        """Bring ``win`` (or its dialog) to the front by clicking its title bar, and back
        inside the work area if it was dragged partly off screen."""
        yield from self._raise(win)
        top = self.desk.focused_window
        if top is not None and (top is win or top.modal_for is win):
            yield from self._bring_inside(top)

    def _bring_inside(self, win: Window) -> Iterator[Action]:
        """Drag ``win`` by its title bar until all of it is inside the work area (an
        action in between may have dragged it partly off screen, out of reach)."""
        area, r = self.desk.work_area, win.rect
        x = max(area.x, min(r.x, area.right - r.w))
        y = max(area.y, min(r.y, area.bottom - r.h))
        if (x, y) == (r.x, r.y):
            return
        buttons = [b.inset(-4) for _, b in win.chrome_buttons()]
        tb = win.title_bar()
        for fx in (0.5, 0.3, 0.7, 0.15, 0.85, 0.05, 0.95):
            lx, ly = int(tb.x + fx * tb.w), tb.y + tb.h // 2
            sx, sy = r.x + lx, r.y + ly
            if not any(b.contains(lx, ly) for b in buttons) and self._visible(win, sx, sy):
                yield Action(
                    kind="drag",
                    x=float(sx),
                    y=float(sy),
                    end_x=float(sx + x - r.x),
                    end_y=float(sy + y - r.y),
                )
                return
        raise OracleError(f"the title bar of {win.id} is out of reach")

    def _raise(self, win: Window) -> Iterator[Action]:
        self.live(win)
        yield from self.clear_overlays()
        if self.desk.focused_window is win:
            return
        if win.minimized:
            yield from self._dock_click(win.app.app_id)
            if self.desk.focused_window is win:
                return
        tb = win.title_bar()
        try:
            x, y = self.visible_point(win, Rect(tb.x + 90, tb.y, max(10, tb.w - 180), tb.h))
        except OracleError:
            yield from self._dock_click(win.app.app_id)
            if self.desk.focused_window is not win:
                raise
            return
        yield self.click_at(x, y)

    def _dock_click(self, app_id: str) -> Iterator[Action]:
        yield from self.launch(app_id, clear=False)

    def launch(self, app_id: str, *, clear: bool = True) -> Iterator[Action]:
        """Click the app's Dock / taskbar icon, or its entry in the Start menu or the
        Activities overview (opening that first).

        Between two actions anything may have happened (an epsilon policy's random
        action closing the launcher, or launching another app from it), so the launcher
        is looked up again after every yield and reopened when it is gone."""
        if clear:
            yield from self.clear_overlays()
        icon = next((r for aid, r in self.desk.dock_icons() if aid == app_id), None)
        if icon is not None:
            yield self.click_at(*icon.center)
            return
        act = self.desk.activities_button() or self.desk.start_button()
        if act is None:
            raise OracleError(f"no way to launch {app_id}")
        for _ in range(3):
            if self.desk.launcher is None:
                yield self.click_at(*act.center)
            launcher = self.desk.launcher
            if launcher is None:  # closed again before the entry could be clicked
                continue
            entry = next((r for aid, r in launcher.entries if aid == app_id), None)
            if entry is None:
                raise OracleError(f"{app_id} is not in the launcher")
            yield self.click_at(*entry.center)
            return
        raise OracleError(f"the launcher did not stay open to launch {app_id}")

    def open_app(self, app_id: str) -> Iterator[Action]:
        """Focus the app's window, launching the app from the Dock / taskbar / launcher."""
        yield from self.clear_overlays()
        wins = self.windows(app_id)
        if wins:
            yield from self.focus(wins[-1])
            return
        yield from self.launch(app_id, clear=False)

    def menu(self, win: Window, title: str, label: str, *deeper: str) -> Iterator[Action]:
        """Choose ``title`` > ``label`` (> ``deeper``... through cascading submenus) where
        this OS shows the window's menus."""
        yield from self.focus(win)
        self.live(win)
        theme = self.desk.theme.name
        if theme == "macos":
            wanted_title = "__app__" if title == win.app.name else title  # the app-name menu
            r = next((r for t, r in self.desk.top_menu_titles() if t == wanted_title), None)
            if r is None:
                raise OracleError(f"no menu {title!r} in the menu bar")
            yield self.click_at(*r.center)
            wanted = label
        elif theme == "windows":
            r = next((r for m, r in win.menu_titles() if m.title == title), None)
            if r is None:
                raise OracleError(f"no menu {title!r} in {win.id}")
            yield self.click_at(*win.to_screen(r).center)
            wanted = label
        else:
            r = next((r for n, r in win.chrome_buttons() if n == "menu"), None)
            if r is None:
                raise OracleError(f"{win.id} has no menu button")
            yield self.click_at(*win.to_screen(r).center)
            wanted = label
        popup = self.desk.popup
        if popup is None:
            raise OracleError("the menu did not open")
        for step in (wanted, *deeper):
            popup = self.desk.popup
            if popup is None:
                raise OracleError(f"the menu closed before {step!r}")
            r = next((r for item, r in popup.item_rects() if item.label == step), None)
            if r is None:
                raise OracleError(f"no item {step!r} in menu {title!r}")
            yield self.click_at(*r.center)

    def choose(self, win: Window, dropdown_id: str, option: str) -> Iterator[Action]:
        """Pick ``option`` from a dropdown."""
        yield self.click(win, dropdown_id)
        popup = self.desk.popup
        if popup is None:
            raise OracleError(f"dropdown {dropdown_id!r} did not open")
        for item, r in popup.item_rects():
            if item.label == option:
                yield self.click_at(*r.center)
                return
        raise OracleError(f"dropdown {dropdown_id!r} has no option {option!r}")

    def context(self, win: Window, list_id: str, key: str, label: str) -> Iterator[Action]:
        """Right-click a row and choose ``label`` from its context menu."""
        yield from self.show_row(win, list_id, key)
        yield self.click_row(win, list_id, key, kind="right_click")
        popup = self.desk.popup
        if popup is None:
            raise OracleError(f"no context menu on {key!r}")
        for item, r in popup.item_rects():
            if item.label == label:
                yield self.click_at(*r.center)
                return
        raise OracleError(f"context menu of {key!r} has no {label!r}")

    def has_focus(self, win: Window, widget_id: str) -> bool:
        """Whether keys and text go to ``widget_id`` of ``win`` now."""
        return (
            self.desk.popup is None
            and self.desk.launcher is None
            and self.desk.focused_window is win
            and win.focus_id == widget_id
        )

    def set_field(self, win: Window, field_id: str, text: str) -> Iterator[Action]:
        """Replace the text of a field: click it, select all, type.

        When an action in between took the focus away (a click elsewhere, a menu or a
        dialog opened), the field is clicked again first, so the keys never land in
        another field or window."""
        for _ in range(3):
            yield self.click(win, field_id)
            if not self.has_focus(win, field_id):
                continue
            yield self.keys("mod", "a")
            if not self.has_focus(win, field_id):
                continue
            yield self.type(text) if text else self.keys("backspace")
            return
        raise OracleError(f"{field_id!r} of {win.id} does not keep the focus")

    def show_row(self, win: Window, list_id: str, key: str) -> Iterator[Action]:
        """Scroll a list until ``key``'s row is in view."""
        lv = self.live(win).widget(list_id)
        if not isinstance(lv, ListView):
            raise OracleError(f"{list_id!r} is not a list")
        index = lv.row_index_of(key)
        if index is None:
            raise OracleError(f"no row {key!r} in {list_id!r}")
        for _ in range(50):
            lv = self.live(win).widget(list_id)
            if not isinstance(lv, ListView):
                raise OracleError(f"{list_id!r} is no longer shown")
            if lv.row_rect(key, win) is not None:
                return
            direction = "down" if index >= lv.scroll(win) else "up"
            x, y = self.visible_point(win, lv.rect, list_id)
            yield Action(kind="scroll", x=float(x), y=float(y), direction=direction, amount=3)
        raise OracleError(f"could not scroll {key!r} into view")

    def select_row(
        self, win: Window, list_id: str, key: str, *, kind: str = "click"
    ) -> Iterator[Action]:
        yield from self.show_row(win, list_id, key)
        yield self.click_row(win, list_id, key, kind=kind)

    def drag_row(
        self,
        win: Window,
        list_id: str,
        key: str,
        target_list: str,
        target: str,
        *,
        width: int = 200,
    ) -> Iterator[Action]:
        """Drag ``key``'s row of ``list_id`` onto ``target``'s row of ``target_list``.

        Both rows are scrolled into view first; the positions are taken only after the
        last scroll (an action in between may have scrolled either list again)."""
        yield from self.show_row(win, list_id, key)
        yield from self.show_row(win, target_list, target)
        x0, y0 = self.row_point(win, list_id, key, width)
        lv = self.live(win).widget(target_list)
        r = lv.row_rect(target, win) if isinstance(lv, ListView) else None
        if r is None:
            raise OracleError(f"drop target {target!r} of {target_list!r} is not in view")
        x1, y1 = self.visible_point(win, r, target_list)
        yield Action(kind="drag", x=float(x0), y=float(y0), end_x=float(x1), end_y=float(y1))

"""Widgets only the calculator uses: its keys, the keypad that takes typing, segmented
chips, Windows' base rows, and passive controls that leave keyboard focus on the keypad.

The keypad sees the app through :class:`KeypadInput` (typing and keys), so this module
imports nothing of ``app.py``.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any, Protocol

from PIL import Image, ImageDraw

from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.paint import rounded
from cua_bench.envs.sim.text import draw_text, fit_text, line_height, text_width
from cua_bench.envs.sim.widgets import (
    Button,
    Dropdown,
    ListView,
    MenuItem,
    Panel,
    Tabs,
    Widget,
)
from cua_bench.envs.sim.window import Window


class KeypadInput(Protocol):
    """What the keypad hands on (``CalculatorApp`` is the one implementation)."""

    def type_text(self, text: str) -> None: ...
    def key(self, key: str, mods: frozenset[str], win: Window) -> bool: ...


class Key(Widget):
    """A calculator key: coloured by kind, never takes keyboard focus from the keypad."""

    def __init__(
        self,
        id: str,
        rect: Rect,
        label: str,
        action: Callable[[], None],
        colors: tuple[Any, Any],
        *,
        round_: bool = False,
        size: int = 15,
        **kw: Any,
    ) -> None:
        super().__init__(id, rect, **kw)
        self.label, self.action, self.colors, self.round_, self.size = (
            label,
            action,
            colors,
            round_,
            size,
        )

    def draw_self(self, img: Image.Image, win: Window) -> None:
        d = ImageDraw.Draw(img)
        fill, fg = self.colors
        r = self.rect.inset(2)
        radius = min(r.w, r.h) // 2 if self.round_ else 6
        rounded(d, r.box(), radius=radius, fill=fill, outline=(200, 200, 204))
        label = fit_text(self.label, r.w - 4, self.size)
        x = r.x + (r.w - text_width(label, self.size)) // 2
        y = r.y + (r.h - line_height(self.size)) // 2
        draw_text(img, (x, y), label, fg if self.enabled else (150, 150, 150), self.size)

    def on_click(self, x: float, y: float, win: Window) -> bool:
        if self.enabled:
            self.action()
            return True
        return False


class Keypad(Panel):
    """The calculator's content: takes typing and keys whatever key was clicked last."""

    focusable = True

    def __init__(self, id: str, rect: Rect, children: list[Widget], app: KeypadInput, **kw):
        super().__init__(id, rect, children, **kw)
        self.app = app

    def on_type(self, text: str, win: Window) -> bool:
        self.app.type_text(text)
        return True

    def on_key(self, key: str, mods: frozenset[str], win: Window) -> bool:
        return self.app.key(key, mods, win)


class PassiveTabs(Tabs):
    focusable = False


class PassiveList(ListView):
    focusable = False


class PassiveDropdown(Dropdown):
    """A keypad flyout (Trigonometry, Function, Bitwise): shows its title, not a value."""

    focusable = False

    def on_click(self, x: float, y: float, win: Window) -> bool:
        items = [
            MenuItem(o, action=(lambda o=o: self.on_select(o)), id=f"{self.id}:{o}")
            for o in self.options
        ]
        win.desktop.open_popup(
            items,
            Rect(self.rect.x, self.rect.bottom, max(self.rect.w, 160), 0),
            owner=win,
            popup_id=f"dropdown:{self.id}",
        )
        return True


class Chip(Widget):
    """A segment of a segmented control (macOS base 8 / 10 / 16, a bit of the bit row)."""

    def __init__(self, id, rect, label, selected, action, *, size=13, **kw):
        super().__init__(id, rect, **kw)
        self.label, self.selected, self.action, self.size = label, selected, action, size

    def draw_self(self, img: Image.Image, win: Window) -> None:
        d = ImageDraw.Draw(img)
        fill = win.theme.color("accent") if self.selected else (230, 230, 233)
        fg = (255, 255, 255) if self.selected else (40, 40, 44)
        rounded(d, self.rect.inset(1).box(), radius=4, fill=fill)
        x = self.rect.x + (self.rect.w - text_width(self.label, self.size)) // 2
        draw_text(
            img,
            (x, self.rect.y + (self.rect.h - line_height(self.size)) // 2),
            self.label,
            fg,
            self.size,
        )

    def on_click(self, x: float, y: float, win: Window) -> bool:
        self.action()
        return True


class BaseRow(Panel):
    """Windows Programmer: one of the HEX / DEC / OCT / BIN rows; a click picks the base."""

    def __init__(self, id, rect, children, action, **kw):
        super().__init__(id, rect, children, **kw)
        self.action = action

    def on_click(self, x: float, y: float, win: Window) -> bool:
        self.action()
        return True


class PassiveButton(Button):
    """A push button that leaves keyboard focus on the keypad."""

    focusable = False


def passive_button(id: str, rect: Rect, text: str, action: Callable[[], None]) -> Widget:
    return PassiveButton(id, rect, text, action)

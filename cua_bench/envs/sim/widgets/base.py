"""The widget toolkit of the simulated desktop: written once, drawn in each OS look.

Apps describe their windows as a tree of widgets built from app state on every change
(the state is the truth; the screenshot is rendered from it). What a widget must keep
between rebuilds (caret, selection, scroll, undo history) lives in its window's ``ui``
store under the widget's id, so ids must be stable.

Every widget has an id, a rectangle in screen pixels and event hooks; ``hit`` finds the
deepest widget under a point. Hooks return True when they handled the event.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import Any, Protocol

from PIL import Image, ImageDraw

from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.paint import rounded
from cua_bench.envs.sim.theme import Theme

Callback = Callable[[], None]


class Host(Protocol):
    """What a widget may use of the window it is drawn in and handles events for.

    Widgets are written against this, not against the window class, so the toolkit
    sits below windows and apps (``Window`` satisfies it)."""

    theme: Theme
    rect: Rect  # the window's, on screen
    ui: dict[str, Any]
    draw_cache: dict[str, Any]
    focus_id: str | None

    @property
    def desktop(self) -> Any: ...


@dataclass
class MenuItem:
    """An entry of a menu, context menu or dropdown."""

    label: str
    action: Callback | None = None
    shortcut: tuple[str, ...] | None = None  # e.g. ("mod", "s"); shown and bound
    enabled: bool = True
    checked: bool | None = None
    separator_before: bool = False
    id: str | None = None
    submenu: list[MenuItem] | None = None  # a cascading menu (TextEdit's Format > Text)

    @property
    def key(self) -> str:
        return self.id or self.label


@dataclass
class Menu:
    """A top-level menu (File, Edit, ...)."""

    title: str
    items: list[MenuItem] = field(default_factory=list)


class Widget:
    """Base widget: a rectangle with children."""

    focusable = False

    def __init__(
        self,
        id: str,
        rect: Rect,
        children: Sequence[Widget] = (),
        *,
        visible: bool = True,
        enabled: bool = True,
    ):
        self.id = id
        self.rect = rect
        self.children = list(children)
        self.visible = visible
        self.enabled = enabled

    # -- tree
    def walk(self):
        yield self
        for child in self.children:
            if child.visible:
                yield from child.walk()

    def hit(self, x: float, y: float) -> Widget | None:
        if not self.visible or not self.rect.contains(x, y):
            return None
        for child in reversed(self.children):
            found = child.hit(x, y)
            if found is not None:
                return found
        return self

    def find(self, widget_id: str) -> Widget | None:
        for w in self.walk():
            if w.id == widget_id:
                return w
        return None

    # -- drawing
    cache_key: Any = None
    """Set by a builder to a hashable summary of everything this subtree draws: the
    drawn pixels are then reused while the key (and the rectangle) stay the same.
    Only for subtrees that draw from their own attributes, never from ``win.ui``."""

    def draw(self, img: Image.Image, win: Host) -> None:
        if self.cache_key is not None:
            key = (self.cache_key, self.rect, win.theme.name)
            hit = win.draw_cache.get(self.id)
            if hit is not None and hit[0] == key:
                img.paste(hit[1], (self.rect.x, self.rect.y))
                return
        self.draw_self(img, win)
        for child in self.children:
            if child.visible:
                child.draw(img, win)
        if self.cache_key is not None:
            win.draw_cache[self.id] = (key, img.crop(self.rect.box()))

    def draw_self(self, img: Image.Image, win: Host) -> None:
        pass

    # -- events (screen coordinates)
    def on_click(self, x: float, y: float, win: Host) -> bool:
        return False

    def on_double_click(self, x: float, y: float, win: Host) -> bool:
        return self.on_click(x, y, win)

    def on_triple_click(self, x: float, y: float, win: Host) -> bool:
        return self.on_double_click(x, y, win)

    def context_items(self, x: float, y: float, win: Host) -> list[MenuItem] | None:
        return None

    def on_type(self, text: str, win: Host) -> bool:
        return False

    def on_key(self, key: str, mods: frozenset[str], win: Host) -> bool:
        return False

    def on_scroll(self, direction: str, amount: int, win: Host) -> bool:
        return False

    def drag_payload(self, x: float, y: float, win: Host) -> Any:
        """What dragging from (x, y) carries, or None when this widget is not a source."""
        return None

    def on_drop(self, payload: Any, x: float, y: float, win: Host) -> bool:
        return False

    def on_drag_select(self, x0: float, y0: float, x1: float, y1: float, win: Host) -> bool:
        return False


def rounded_rect(
    draw: ImageDraw.ImageDraw,
    rect: Rect,
    fill: Any,
    outline: Any = None,
    radius: int = 4,
    width: int = 1,
) -> None:
    if rect.w <= 0 or rect.h <= 0:
        return
    rounded(
        draw,
        (rect.x, rect.y, rect.right - 1, rect.bottom - 1),
        radius=radius,
        fill=fill,
        outline=outline,
        width=width,
    )

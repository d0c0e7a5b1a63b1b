"""The Clock's own widgets: cards (an alarm, timer or city, with a click and a context
menu of their own), the scrolling column of cards, and the alarm editor's day buttons."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.paint import rounded
from cua_bench.envs.sim.text import draw_text, line_height, text_width
from cua_bench.envs.sim.widgets import Label, MenuItem, Panel, Widget
from cua_bench.envs.sim.window import Window

CARD_H = 64


class Card(Panel):
    """One alarm, timer or city: a click and a right-click menu of its own."""

    def __init__(
        self,
        id: str,
        rect: Rect,
        children: list[Widget],
        *,
        on_click: Callable[[], None] | None = None,
        context: Callable[[], list[MenuItem]] | None = None,
        **kw: Any,
    ) -> None:
        super().__init__(id, rect, children, **kw)
        self.action, self.context = on_click, context

    def on_click(self, x: float, y: float, win: Window) -> bool:
        if self.action:
            self.action()
            return True
        return False

    def context_items(self, x: float, y: float, win: Window) -> list[MenuItem] | None:
        return self.context() if self.context else None


class CardList(Panel):
    """A column of cards that scrolls with the wheel (only the cards in view exist)."""

    def __init__(
        self,
        id: str,
        rect: Rect,
        count: int,
        make: Callable[[int, Rect], Widget],
        win: Window,
        *,
        empty_text: str = "",
    ) -> None:
        self.count, self.per_page = count, max(1, rect.h // (CARD_H + 8))
        top = min(win.ui.get(id, {}).get("scroll", 0), max(0, count - self.per_page))
        cards = [
            make(i, Rect(rect.x, rect.y + (i - top) * (CARD_H + 8), rect.w, CARD_H))
            for i in range(top, min(count, top + self.per_page))
        ]
        if not count and empty_text:
            cards.append(
                Label(
                    f"{id}.empty",
                    Rect(rect.x, rect.y + 40, rect.w, 30),
                    empty_text,
                    color=(120, 120, 128),
                    align="center",
                )
            )
        super().__init__(id, rect, cards)

    def on_scroll(self, direction: str, amount: int, win: Window) -> bool:
        st = win.ui.setdefault(self.id, {})
        limit = max(0, self.count - self.per_page)
        step = 1 if direction == "down" else -1 if direction == "up" else 0
        st["scroll"] = min(limit, max(0, st.get("scroll", 0) + step * max(1, amount // 3)))
        return True


class DayChip(Widget):
    """A weekday button of the alarm editor; highlighted when the alarm repeats that day."""

    def __init__(self, id: str, rect: Rect, label: str, on: bool, action: Callable[[], None]):
        super().__init__(id, rect)
        self.label, self.on, self.action = label, on, action

    def draw_self(self, img: Any, win: Window) -> None:
        from PIL import ImageDraw

        t = win.theme
        fill = t.color("accent") if self.on else t.color("button")
        fg = t.color("accent_text") if self.on else t.color("text")
        rounded(
            ImageDraw.Draw(img),
            self.rect.inset(2).box(),
            radius=self.rect.h // 2,
            fill=fill,
            outline=t.color("button_border"),
        )
        size = 12
        x = self.rect.x + (self.rect.w - text_width(self.label, size)) // 2
        draw_text(
            img, (x, self.rect.y + (self.rect.h - line_height(size)) // 2), self.label, fg, size
        )

    def on_click(self, x: float, y: float, win: Window) -> bool:
        self.action()
        return True

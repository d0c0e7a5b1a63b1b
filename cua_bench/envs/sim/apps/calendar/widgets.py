"""The calendar's own widgets: the month grid with its event chips, colour dots.

The grid sees the app through :class:`GridCommands` (what a click, key, drag or the
drawing of a chip asks of it), so this module imports nothing of ``app.py``."""

from __future__ import annotations

import datetime as dt
from typing import Any, Protocol

from PIL import Image, ImageDraw

from cua_bench.envs.sim.apps.calendar.data import WEEKDAY_HEADERS, tint
from cua_bench.envs.sim.dates import TODAY, time_label
from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.paint import rounded
from cua_bench.envs.sim.text import draw_text, fit_text, text_width
from cua_bench.envs.sim.widgets import ListView, MenuItem, Widget
from cua_bench.envs.sim.widgets.context import control_click_menu
from cua_bench.envs.sim.window import Window


class GridCommands(Protocol):
    """What the month grid reads and does (``CalendarApp`` is the one implementation)."""

    state: dict[str, Any]

    def events_between(
        self, first: dt.date, last: dt.date
    ) -> dict[dt.date, list[dict[str, Any]]]: ...
    def calendar_rgb(self, name: str | None) -> tuple[int, ...]: ...
    def chip_clicked(self, win: Window, ev: dict[str, Any], day: dt.date) -> None: ...
    def chip_opened(self, win: Window, ev: dict[str, Any], day: dt.date) -> None: ...
    def day_clicked(self, win: Window, day: dt.date) -> None: ...
    def day_opened(self, win: Window, day: dt.date) -> None: ...
    def more_menu(
        self, win: Window, day: dt.date, hidden: list[dict[str, Any]], anchor: Rect
    ) -> None: ...
    def chip_menu(self, win: Window, ev: dict[str, Any], day: dt.date) -> list[MenuItem]: ...
    def day_menu(self, win: Window, day: dt.date) -> list[MenuItem]: ...
    def grid_key(self, win: Window, key: str, mods: frozenset[str]) -> bool: ...
    def shift_month(self, win: Window, delta: int) -> None: ...
    def move_to_day(self, win: Window, ev: dict[str, Any], day: dt.date) -> None: ...


class ColorDots(Widget):
    """Calendar colour dots drawn over a list's rows (never hit: it has no area)."""

    def __init__(self, lv: ListView, colors: dict[str, tuple[int, ...]]) -> None:
        super().__init__(lv.id + ".dots", Rect(0, 0, 0, 0))
        self.lv, self.colors = lv, colors

    def draw_self(self, img: Image.Image, win: Window) -> None:
        d = ImageDraw.Draw(img)
        for row in self.lv.rows:
            r = self.lv.row_rect(row.key, win)
            if r is not None:
                cx, cy = r.x + 14, r.y + r.h // 2
                d.ellipse(
                    (cx - 5, cy - 5, cx + 5, cy + 5), fill=self.colors.get(row.key, (0, 0, 0))
                )


class MonthGrid(Widget):
    """Six weeks of day cells, Sunday first, with the events of each day as chips."""

    focusable = True
    HEADER = 22
    NUMBER = 20
    CHIP = 17

    def __init__(
        self,
        id: str,
        rect: Rect,
        app: GridCommands,
        year: int,
        month: int,
        *,
        selected: dict[str, Any] | None,
        day: dt.date | None,
    ) -> None:
        super().__init__(id, rect)
        self.app, self.year, self.month = app, year, month
        self.selected, self.day = selected, day
        first = dt.date(year, month, 1)
        self.start = first - dt.timedelta(days=(first.weekday() + 1) % 7)
        self.days = [self.start + dt.timedelta(days=i) for i in range(42)]
        self.by_day = app.events_between(self.start, self.days[-1])
        # The grid draws only from these (and the look): reuse its pixels while they hold.
        self.cache_key = (
            year,
            month,
            day,
            repr(selected),
            repr(sorted(self.by_day.items())),
            repr(app.state.get("calendars")),
        )

    # -- layout
    def cell_rect(self, index: int) -> Rect:
        row, col = divmod(index, 7)
        cw, ch = self.rect.w / 7, (self.rect.h - self.HEADER) / 6
        top = self.rect.y + self.HEADER
        x0, x1 = self.rect.x + int(col * cw), self.rect.x + int((col + 1) * cw)
        y0, y1 = top + int(row * ch), top + int((row + 1) * ch)
        return Rect(x0, y0, x1 - x0, y1 - y0)

    def cell_of(self, day: dt.date) -> Rect | None:
        i = (day - self.start).days
        return self.cell_rect(i) if 0 <= i < 42 else None

    def chips(self, day: dt.date) -> tuple[list[tuple[dict[str, Any], Rect]], int]:
        """(event, chip rect) of the chips shown on ``day`` and how many did not fit."""
        cell = self.cell_of(day)
        if cell is None:
            return [], 0
        evs = self.by_day.get(day, [])
        cap = max(0, (cell.h - self.NUMBER - 2) // self.CHIP)
        shown = evs if len(evs) <= cap else evs[: max(0, cap - 1)]
        out = [
            (ev, Rect(cell.x + 3, cell.y + self.NUMBER + i * self.CHIP, cell.w - 6, self.CHIP - 1))
            for i, ev in enumerate(shown)
        ]
        return out, len(evs) - len(shown)

    def chip_rect(self, ev: dict[str, Any], day: dt.date) -> Rect | None:
        return next((r for e, r in self.chips(day)[0] if e is ev), None)

    def day_at(self, x: float, y: float) -> dt.date | None:
        for i, day in enumerate(self.days):
            if self.cell_rect(i).contains(x, y):
                return day
        return None

    def chip_at(self, x: float, y: float) -> tuple[dict[str, Any], dt.date] | None:
        day = self.day_at(x, y)
        if day is None:
            return None
        for ev, r in self.chips(day)[0]:
            if r.contains(x, y):
                return ev, day
        return None

    # -- drawing
    def draw_self(self, img: Image.Image, win: Window) -> None:
        t = win.theme
        d = ImageDraw.Draw(img)
        d.rectangle(self.rect.box(), fill=t.color("field"))
        line = t.color("menu_border")[:3]
        for col, name in enumerate(WEEKDAY_HEADERS):
            cell = self.cell_rect(col)
            draw_text(img, (cell.x + 8, self.rect.y + 4), name, t.color("muted"), 12)
        d.line(
            (
                self.rect.x,
                self.rect.y + self.HEADER - 1,
                self.rect.right,
                self.rect.y + self.HEADER - 1,
            ),
            fill=line,
        )
        for i, day in enumerate(self.days):
            self._draw_cell(img, d, win, i, day)
        for k in range(7):  # the grid: one line per row and column
            cell = self.cell_rect(k * 7 if k < 6 else 35)
            y = cell.y if k < 6 else cell.bottom - 1
            d.line((self.rect.x, y, self.rect.right, y), fill=line)
            x = self.cell_rect(k).x
            d.line((x, self.rect.y + self.HEADER, x, self.rect.bottom), fill=line)

    def _draw_cell(
        self, img: Image.Image, d: ImageDraw.ImageDraw, win: Window, i: int, day: dt.date
    ) -> None:
        t = win.theme
        cell = self.cell_rect(i)
        if day == self.day:
            d.rectangle(cell.box(), fill=tint(t.color("accent"), 0.9))
        label = f"{day.strftime('%b')} {day.day}" if day.day == 1 else str(day.day)
        muted = day.month != self.month
        size = 12
        tw = text_width(label, size, day == TODAY)
        nx = cell.right - tw - 8 if win.theme.name == "macos" else cell.x + 8
        if day == TODAY:
            red = (230, 60, 50) if t.name == "macos" else t.color("accent")[:3]
            rounded(d, (nx - 5, cell.y + 2, nx + tw + 5, cell.y + 18), radius=8, fill=red)
            draw_text(img, (nx, cell.y + 3), label, (255, 255, 255), size, True)
        else:
            draw_text(img, (nx, cell.y + 3), label, t.color("muted" if muted else "text"), size)
        chips, more = self.chips(day)
        for ev, r in chips:
            self._draw_chip(img, d, win, ev, r)
        if more:
            y = cell.y + self.NUMBER + len(chips) * self.CHIP
            draw_text(img, (cell.x + 8, y), f"+{more} more", t.color("muted"), 11)

    def _draw_chip(
        self, img: Image.Image, d: ImageDraw.ImageDraw, win: Window, ev: dict[str, Any], r: Rect
    ) -> None:
        t = win.theme
        color = self.app.calendar_rgb(ev.get("calendar"))
        selected = ev is self.selected
        text = str(ev.get("title", ""))
        if not ev.get("all_day"):
            text = f"{time_label(ev.get('start'))} {text}"
        if ev.get("all_day") or selected:  # selected: filled with its calendar's colour
            fill = color[:3] if selected else tint(color, 0.72)
            rounded(d, r.box(), radius=4, fill=fill)
            fg = (255, 255, 255) if selected else t.color("text")
            draw_text(img, (r.x + 5, r.y + 1), fit_text(text, r.w - 8, 11), fg, 11)
            return
        cy = r.y + r.h // 2
        d.ellipse((r.x + 2, cy - 3, r.x + 8, cy + 3), fill=color[:3])
        draw_text(img, (r.x + 12, r.y + 1), fit_text(text, r.w - 14, 11), t.color("text"), 11)

    # -- events (window-local coordinates)
    def on_click(self, x: float, y: float, win: Window) -> bool:
        if control_click_menu(self, x, y, win):  # macOS Control-click
            return True
        hit = self.chip_at(x, y)
        if hit is not None:
            self.app.chip_clicked(win, *hit)
            return True
        day = self.day_at(x, y)
        if day is None:
            return False
        more = self.more_rect(day)
        if more is not None and more.contains(x, y):  # "+2 more": the day's hidden events
            hidden = self.by_day[day][len(self.chips(day)[0]) :]
            self.app.more_menu(win, day, hidden, win.to_screen(more))
            return True
        self.app.day_clicked(win, day)
        return True

    def more_rect(self, day: dt.date) -> Rect | None:
        chips, more = self.chips(day)
        cell = self.cell_of(day)
        if not more or cell is None:
            return None
        return Rect(
            cell.x + 3, cell.y + self.NUMBER + len(chips) * self.CHIP, cell.w - 6, self.CHIP
        )

    def on_double_click(self, x: float, y: float, win: Window) -> bool:
        hit = self.chip_at(x, y)
        if hit is not None:
            self.app.chip_opened(win, *hit)
            return True
        day = self.day_at(x, y)
        if day is not None:
            self.app.day_opened(win, day)
            return True
        return False

    def on_triple_click(self, x: float, y: float, win: Window) -> bool:
        return self.on_click(x, y, win)

    def context_items(self, x: float, y: float, win: Window) -> list[MenuItem] | None:
        hit = self.chip_at(x, y)
        if hit is not None:
            return self.app.chip_menu(win, *hit)
        day = self.day_at(x, y)
        return self.app.day_menu(win, day) if day is not None else None

    def on_key(self, key: str, mods: frozenset[str], win: Window) -> bool:
        return self.app.grid_key(win, key, mods)

    def on_scroll(self, direction: str, amount: int, win: Window) -> bool:
        if direction in ("up", "down"):
            self.app.shift_month(win, 1 if direction == "down" else -1)
            return True
        return False

    def drag_payload(self, x: float, y: float, win: Window) -> Any:
        hit = self.chip_at(x, y)
        return ("cal-event", hit[0]) if hit is not None else None

    def on_drop(self, payload: Any, x: float, y: float, win: Window) -> bool:
        day = self.day_at(x, y)
        if payload[0] != "cal-event" or day is None:
            return False
        self.app.move_to_day(win, payload[1], day)
        return True

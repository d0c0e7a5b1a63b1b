"""System Settings widgets: nav rows, accent swatches, picture cards, radios, greyed
dropdowns and switches, password fields, and :class:`Form`, the row layout every page
and dialog is made of."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from PIL import Image, ImageDraw

from cua_bench.envs.sim.apps.system_settings.data import slug
from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.paint import rounded
from cua_bench.envs.sim.text import draw_text, fit_text, line_height, text_width
from cua_bench.envs.sim.widgets import (
    Button,
    Checkbox,
    Dropdown,
    Label,
    ListView,
    Panel,
    Row,
    Slider,
    TextField,
    Toggle,
    Widget,
)
from cua_bench.envs.sim.window import Window


def _card(img: Image.Image, rect: Rect, win: Window, *, selected: bool = False) -> None:
    t = win.theme
    rounded(
        ImageDraw.Draw(img),
        rect.box(),
        radius=8,
        fill=t.color("field"),
        outline=t.color("accent") if selected else t.color("button_border"),
        width=2 if selected else 1,
    )


class NavRow(Widget):
    """A row that opens a sub-page (label on the left, detail and a chevron on the right)."""

    focusable = True

    def __init__(
        self, id: str, rect: Rect, label: str, action: Callable[[], None], *, detail: str = "", **kw
    ):
        super().__init__(id, rect, **kw)
        self.label, self.action, self.detail = label, action, detail

    def draw_self(self, img: Image.Image, win: Window) -> None:
        t = win.theme
        _card(img, self.rect, win, selected=win.focus_id == self.id)
        size = t.font_size
        y = self.rect.y + (self.rect.h - line_height(size)) // 2
        color = t.color("text" if self.enabled else "muted")
        draw_text(
            img, (self.rect.x + 12, y), fit_text(self.label, self.rect.w - 200, size), color, size
        )
        right = self.rect.right - 14
        draw_text(img, (right - 6, y), "›", t.color("muted"), size)
        if self.detail:
            shown = fit_text(self.detail, 220, size)
            draw_text(img, (right - 18 - text_width(shown, size), y), shown, t.color("muted"), size)

    def on_click(self, x: float, y: float, win: Window) -> bool:
        if self.enabled:
            self.action()
            return True
        return False

    def on_key(self, key: str, mods: frozenset[str], win: Window) -> bool:
        return key in ("enter", "space") and not mods and self.on_click(0, 0, win)


class Swatch(Widget):
    """An accent-colour circle with its name underneath; a ring marks the chosen one."""

    focusable = True

    def __init__(
        self,
        id: str,
        rect: Rect,
        rgb: tuple[int, int, int],
        label: str,
        selected: bool,
        action: Callable[[], None],
        **kw,
    ):
        super().__init__(id, rect, **kw)
        self.rgb, self.label, self.selected, self.action = rgb, label, selected, action

    def draw_self(self, img: Image.Image, win: Window) -> None:
        t = win.theme
        d = ImageDraw.Draw(img)
        s = 22
        cx = self.rect.x + self.rect.w // 2
        top = self.rect.y + 2
        if self.selected:
            d.ellipse(
                (cx - s // 2 - 3, top - 3, cx + s // 2 + 3, top + s + 3),
                outline=t.color("text"),
                width=2,
            )
        fill = self.rgb if self.enabled else tuple((c + 2 * 220) // 3 for c in self.rgb)
        if self.label == "Multicolor":
            d.pieslice((cx - s // 2, top, cx + s // 2, top + s), 90, 270, fill=(240, 80, 80))
            d.pieslice((cx - s // 2, top, cx + s // 2, top + s), 270, 90, fill=(0, 122, 255))
        else:
            d.ellipse((cx - s // 2, top, cx + s // 2, top + s), fill=fill)
        label = fit_text(self.label, self.rect.w, 10)
        draw_text(
            img,
            (cx - text_width(label, 10) // 2, top + s + 4),
            label,
            t.color("text" if self.selected else "muted"),
            10,
        )

    def on_click(self, x: float, y: float, win: Window) -> bool:
        if self.enabled:
            self.action()
            return True
        return False


class Card(Widget):
    """A picture choice (appearance mode, wallpaper): a preview box and a caption."""

    focusable = True

    def __init__(
        self,
        id: str,
        rect: Rect,
        label: str,
        selected: bool,
        action: Callable[[], None],
        *,
        look: str = "light",
        **kw,
    ):
        super().__init__(id, rect, **kw)
        self.label, self.selected, self.action, self.look = label, selected, action, look

    def draw_self(self, img: Image.Image, win: Window) -> None:
        t = win.theme
        d = ImageDraw.Draw(img)
        box = Rect(self.rect.x, self.rect.y, self.rect.w, self.rect.h - 20)
        colors = {
            "light": ((245, 245, 247), (205, 208, 214)),
            "dark": ((40, 40, 46), (90, 92, 100)),
            "picture": ((120, 150, 190), (230, 200, 150)),
        }
        if self.look == "auto":
            half = Rect(box.x, box.y, box.w // 2, box.h)
            d.rectangle(half.box(), fill=colors["light"][0])
            d.rectangle((box.x + box.w // 2, box.y, box.right, box.bottom), fill=colors["dark"][0])
        else:
            bg, fg = colors.get(self.look, colors["picture"])
            d.rectangle(box.box(), fill=bg)
            d.rectangle((box.x + 8, box.y + 8, box.right - 8, box.y + 16), fill=fg)
        d.rectangle(
            box.box(),
            outline=t.color("accent") if self.selected else t.color("button_border"),
            width=3 if self.selected else 1,
        )
        label = fit_text(self.label, self.rect.w, 12)
        draw_text(
            img,
            (self.rect.x + (self.rect.w - text_width(label, 12)) // 2, box.bottom + 4),
            label,
            t.color("text"),
            12,
            bold=self.selected,
        )

    def on_click(self, x: float, y: float, win: Window) -> bool:
        self.action()
        return True


class Radio(Checkbox):
    """A radio button: a circle, filled when chosen."""

    def draw_self(self, img: Image.Image, win: Window) -> None:
        t = win.theme
        d = ImageDraw.Draw(img)
        cy = self.rect.y + self.rect.h // 2
        x = self.rect.x
        d.ellipse(
            (x, cy - 8, x + 16, cy + 8), fill=t.color("field"), outline=t.color("field_border")
        )
        if self.checked:
            d.ellipse((x + 4, cy - 4, x + 12, cy + 4), fill=t.color("accent"))
        size = t.font_size
        draw_text(img, (x + 24, cy - line_height(size) // 2), self.label, t.color("text"), size)

    def on_click(self, x: float, y: float, win: Window) -> bool:
        if self.enabled and not self.checked:
            self.on_toggle(True)
        return self.enabled


class Choice(Dropdown):
    """A dropdown that looks greyed out when disabled."""

    def draw_self(self, img: Image.Image, win: Window) -> None:
        super().draw_self(img, win)
        if not self.enabled:
            t = win.theme
            d = ImageDraw.Draw(img)
            rounded(
                d,
                self.rect.box(),
                radius=5,
                fill=t.color("sidebar"),
                outline=t.color("button_border"),
            )
            size = t.font_size
            y = self.rect.y + (self.rect.h - line_height(size)) // 2
            draw_text(
                img,
                (self.rect.x + 8, y),
                fit_text(self.value or "", self.rect.w - 28, size),
                t.color("muted"),
                size,
            )


class Switch(Toggle):
    """A toggle whose label greys out when disabled."""

    def draw_self(self, img: Image.Image, win: Window) -> None:
        if self.enabled:
            return super().draw_self(img, win)
        t = win.theme
        d = ImageDraw.Draw(img)
        track = Rect(self.rect.right - 40, self.rect.y + (self.rect.h - 22) // 2, 40, 22)
        rounded(
            d, track.box(), radius=11, fill=t.color("sidebar"), outline=t.color("button_border")
        )
        kx = track.right - 20 if self.checked else track.x + 2
        d.ellipse((kx, track.y + 2, kx + 17, track.y + 19), fill=(235, 235, 235))
        size = t.font_size
        y = self.rect.y + (self.rect.h - line_height(size)) // 2
        draw_text(img, (self.rect.x, y), self.label, t.color("muted"), size)


class PasswordField(TextField):
    """A text field that shows bullets instead of the characters typed."""

    def draw_self(self, img: Image.Image, win: Window) -> None:
        real = self.value
        self.value = "•" * len(real)
        try:
            super().draw_self(img, win)
        finally:
            self.value = real


class Form:
    """Lays a page or dialog out row by row, top to bottom, in a content rectangle."""

    ROW = 34

    def __init__(self, win: Window, area: Rect, *, inset: int = 24) -> None:
        self.win = win
        self.area = area
        self.x, self.w = area.x + inset, area.w - 2 * inset
        self.y = area.y
        self.out: list[Widget] = []

    def add(self, widget: Widget) -> Widget:
        self.out.append(widget)
        return widget

    def take(self, h: int, gap: int = 6) -> Rect:
        r = Rect(self.x, self.y, self.w, h)
        self.y += h + gap
        return r

    def row(self, id: str, *children: Widget, h: int = ROW) -> None:
        """A card behind a row's widgets (they are laid out by the caller in ``self.y``)."""
        t = self.win.theme
        self.add(
            Panel(
                f"{id}.row",
                Rect(self.x, self.y, self.w, h),
                list(children),
                color=t.color("field"),
                border=t.color("button_border"),
                radius=8,
            )
        )
        self.y += h + 6

    def heading(self, text: str) -> None:
        self.y += 4
        self.add(Label(f"h.{slug(text)}", self.take(20, 4), text, bold=True))

    def caption(self, text: str, id: str | None = None) -> None:
        self.add(
            Label(
                id or f"c.{slug(text)[:30]}",
                self.take(20, 6),
                text,
                color=self.win.theme.color("muted"),
                size=12,
            )
        )

    def _inner(self, h: int = ROW) -> Rect:
        return Rect(self.x + 12, self.y, self.w - 24, h)

    def toggle(
        self, id: str, label: str, value: bool, on: Callable[[bool], None], *, enabled: bool = True
    ) -> None:
        self.row(id, Switch(id, self._inner(), label, bool(value), on, enabled=enabled))

    def dropdown(
        self,
        id: str,
        label: str,
        options: list[str],
        value: str | None,
        on: Callable[[str], None],
        *,
        width: int = 260,
        enabled: bool = True,
    ) -> None:
        r = self._inner()
        self.row(
            id,
            Label(f"{id}.label", Rect(r.x, r.y, r.w - width - 10, r.h), label),
            Choice(
                id,
                Rect(r.right - width, r.y + 3, width, r.h - 6),
                options,
                value,
                on,
                enabled=enabled,
            ),
        )

    def slider(
        self,
        id: str,
        label: str,
        value: float,
        on: Callable[[int], None],
        *,
        show_value: bool = False,
        width: int = 320,
    ) -> None:
        r = self._inner()
        kids: list[Widget] = [Label(f"{id}.label", Rect(r.x, r.y, r.w - width - 10, r.h), label)]
        right = r.right - (44 if show_value else 0)
        kids.append(
            Slider(id, Rect(right - width, r.y, width, r.h), value, lambda v: on(int(round(v))))
        )
        if show_value:
            kids.append(Label(f"{id}.value", Rect(right + 8, r.y, 36, r.h), str(int(value))))
        self.row(id, *kids)

    def button(
        self, id: str, label: str, text: str, on: Callable[[], None], *, width: int = 150
    ) -> None:
        r = self._inner()
        self.row(
            id,
            Label(f"{id}.label", Rect(r.x, r.y, r.w - width - 10, r.h), label),
            Button(id, Rect(r.right - width, r.y + 3, width, r.h - 6), text, on),
        )

    def nav(
        self, id: str, label: str, on: Callable[[], None], detail: str = "", enabled: bool = True
    ) -> None:
        self.add(NavRow(id, self.take(self.ROW), label, on, detail=detail, enabled=enabled))

    def listview(self, id: str, rows: list[Row], n_rows: int, **kw: Any) -> ListView:
        h = n_rows * 26 + (26 if kw.get("columns") else 0)
        return self.add(ListView(id, self.take(h), rows, row_height=26, **kw))  # type: ignore[return-value]

    def buttons(self, specs: list[tuple[str, str, Callable[[], None], bool]]) -> None:
        """A row of push buttons, left-aligned: (id, text, callback, enabled)."""
        x = self.x
        for id, text, cb, enabled in specs:
            w = max(96, text_width(text, 13) + 28)
            self.add(Button(id, Rect(x, self.y, w, 28), text, cb, enabled=enabled))
            x += w + 8
        self.y += 34

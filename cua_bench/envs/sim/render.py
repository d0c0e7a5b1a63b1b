"""Rendering the desktop to a Pillow image, from state only.

Each window is drawn into its own image when it changed (``Window.dirty``) and pasted
at its position; the wallpaper is drawn once per size and look. The OS bars, popups,
launcher and notifications are drawn on top every frame (they are few and cheap).
"""

from __future__ import annotations

from functools import lru_cache
from typing import Any

from PIL import Image, ImageDraw

from cua_bench.envs.sim.desktop import Desktop
from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.paint import rounded
from cua_bench.envs.sim.text import draw_text, fit_text, line_height, text_width
from cua_bench.envs.sim.theme import Theme
from cua_bench.envs.sim.window import Window

# What the OS bars show as the date and time (clock_rects masks where they are).
MENUBAR_CLOCK = "Mon Jan 4  9:41 AM"
GNOME_CLOCK = "Mon Jan 4  09:41"
TASKBAR_CLOCK = "9:41 AM"


def wallpaper(theme: Theme, size: tuple[int, int]) -> Image.Image:
    """A vertical gradient in the look's colours (cached per look and size)."""
    return _gradient(tuple(theme.desktop), tuple(theme.desktop_gradient), size)


@lru_cache(maxsize=8)
def _gradient(top: tuple[int, ...], bottom: tuple[int, ...], size: tuple[int, int]) -> Image.Image:
    w, h = size
    column = Image.new("RGB", (1, h))
    px = column.load()
    for y in range(h):
        t = y / max(1, h - 1)
        px[0, y] = tuple(int(top[i] + (bottom[i] - top[i]) * t) for i in range(3))
    return column.resize((w, h))


def _icon(img: Image.Image, rect: Rect, color: tuple[int, ...], glyph: str, theme: Theme) -> None:
    d = ImageDraw.Draw(img)
    radius = rect.w // 4 if theme.name == "macos" else rect.w // 6
    rounded(d, rect.box(), radius=radius, fill=color[:3])
    size = max(10, rect.h // 2)
    draw_text(
        img,
        (
            rect.x + (rect.w - text_width(glyph, size, True)) // 2,
            rect.y + (rect.h - line_height(size)) // 2,
        ),
        glyph,
        (255, 255, 255),
        size,
        True,
    )


def _trash_icon(img: Image.Image, r: Rect) -> None:
    """The Dock's Trash: a grey bin with a lid."""
    d = ImageDraw.Draw(img)
    rounded(d, r.box(), radius=r.w // 4, fill=(228, 230, 236), outline=(180, 184, 192))
    x0, x1 = r.x + r.w * 0.28, r.right - r.w * 0.28
    d.rectangle(
        (r.x + r.w * 0.22, r.y + r.h * 0.22, r.right - r.w * 0.22, r.y + r.h * 0.28),
        fill=(120, 124, 132),
    )
    d.polygon(
        [
            (x0, r.y + r.h * 0.32),
            (x1, r.y + r.h * 0.32),
            (x1 - 3, r.bottom - r.h * 0.18),
            (x0 + 3, r.bottom - r.h * 0.18),
        ],
        fill=(140, 144, 152),
    )


def render_window(win: Window) -> Image.Image:
    """The window alone (chrome and content), in window-local pixels."""
    t = win.theme
    if win.root is None or win.dirty:
        win.rebuild()
    img = Image.new("RGB", (win.rect.w, win.rect.h), t.window["background"][:3])
    d = ImageDraw.Draw(img)
    active = win.desktop.focused_window is win or (
        win.desktop.focused_window is not None and win.desktop.focused_window.modal_for is win
    )
    tb = win.title_bar()
    d.rectangle(
        tb.box(), fill=t.window["title_background" if active else "title_background_inactive"][:3]
    )
    d.line((0, tb.bottom - 1, win.rect.w, tb.bottom - 1), fill=t.window["border"][:3])
    size = t.title_font_size
    title = fit_text(win.title, win.rect.w - 200, size, True)
    tw = text_width(title, size, True)
    tx = 12 if t.window["title_align"] == "left" else (win.rect.w - tw) // 2
    draw_text(img, (tx, (tb.h - line_height(size)) // 2), title, t.window["title_text"], size, True)
    for name, r in win.chrome_buttons():
        kind = t.window["buttons"]["kind"]
        if kind == "traffic_lights":
            d.ellipse(r.box(), fill=t.color(name)[:3] if active else (205, 205, 205))
        elif kind == "glyphs":
            cx, cy = r.center
            color = t.color("text")[:3]
            if name == "close":
                d.line((cx - 5, cy - 5, cx + 5, cy + 5), fill=color, width=1)
                d.line((cx - 5, cy + 5, cx + 5, cy - 5), fill=color, width=1)
            elif name == "minimize":
                d.line((cx - 5, cy, cx + 5, cy), fill=color, width=1)
            else:
                d.rectangle((cx - 5, cy - 5, cx + 5, cy + 5), outline=color, width=1)
        else:
            d.ellipse(r.box(), fill=t.color("close")[:3])
            cx, cy = r.center
            if name == "close":
                d.line((cx - 4, cy - 4, cx + 4, cy + 4), fill=(46, 52, 54), width=2)
                d.line((cx - 4, cy + 4, cx + 4, cy - 4), fill=(46, 52, 54), width=2)
            else:
                for dy in (-4, 0, 4):
                    d.line((cx - 5, cy + dy, cx + 5, cy + dy), fill=(46, 52, 54), width=2)
    row = win.menu_row()
    if row is not None:
        d.rectangle(row.box(), fill=t.window["background"][:3])
        for menu, r in win.menu_titles():
            draw_text(
                img,
                (r.x + 8, r.y + (r.h - line_height(t.font_size)) // 2),
                menu.title,
                t.color("text"),
                t.font_size,
            )
        d.line((0, row.bottom - 1, win.rect.w, row.bottom - 1), fill=t.window["border"][:3])
    if win.root is not None:
        win.root.draw(img, win)
    d.rectangle((0, 0, win.rect.w - 1, win.rect.h - 1), outline=t.window["border"][:3])
    win.dirty = False
    return img


def _draw_top_bar(img: Image.Image, desk: Desktop) -> None:
    t = desk.theme
    bar = t.top_bar
    if not bar:
        return
    d = ImageDraw.Draw(img)
    d.rectangle((0, 0, desk.width, t.top_height - 1), fill=tuple(bar["color"]))
    color = tuple(bar["text"])
    size = t.font_size
    y = (t.top_height - line_height(size)) // 2
    if bar["kind"] == "menubar":
        d.ellipse((16, 6, 28, 18), fill=color)  # the Apple menu
        for title, r in desk.top_menu_titles():
            label = (
                desk.focused_window.app.name
                if title == "__app__" and desk.focused_window
                else ("Finder" if title == "__app__" else title)
            )
            draw_text(img, (r.x + 10, y), label, color, size, bold=title == "__app__")
        draw_text(img, (desk.width - 140, y), MENUBAR_CLOCK, color, size)
    else:
        act = desk.activities_button()
        draw_text(img, (act.x + 8, y), "Activities", color, size, bold=True)
        draw_text(
            img,
            ((desk.width - text_width(GNOME_CLOCK, size, True)) // 2, y),
            GNOME_CLOCK,
            color,
            size,
            bold=True,
        )
        draw_text(img, (desk.width - 70, y), "♪  ⚙ ▾", color, size)


def clock_rects(desk: Desktop) -> list[Rect]:
    """Where the OS bars draw the date and time (what judgeability masks: the clock
    says nothing about a task)."""
    t = desk.theme
    out = []
    if t.top_bar and t.top_bar["kind"] == "menubar":
        out.append(Rect(desk.width - 144, 0, 144, t.top_height))
    elif t.top_bar:
        w = text_width(GNOME_CLOCK, t.font_size, True) + 8
        out.append(Rect((desk.width - w) // 2, 0, w, t.top_height))
    if t.bottom_bar and t.bottom_bar["kind"] != "dock":
        out.append(Rect(desk.width - 84, desk.height - t.bottom_height, 84, t.bottom_height))
    return out


def _draw_bottom_bar(img: Image.Image, desk: Desktop) -> None:
    t = desk.theme
    bar = t.bottom_bar
    if not bar:
        return
    d = ImageDraw.Draw(img)
    top = desk.height - t.bottom_height
    icons = desk.dock_icons()
    if bar["kind"] == "dock":
        if icons:
            left, right = icons[0][1].x - 10, icons[-1][1].right + 10
            rounded(
                d,
                (left, top + 2, right, desk.height - 3),
                radius=16,
                fill=tuple(bar["color"]),
                outline=tuple(bar["border"]),
            )
    else:
        d.rectangle((0, top, desk.width, desk.height), fill=tuple(bar["color"]))
        d.line((0, top, desk.width, top), fill=tuple(bar["border"]))
        start = desk.start_button()
        if start is not None:
            cx, cy = start.center
            for dx, dy in ((-7, -7), (1, -7), (-7, 1), (1, 1)):
                d.rectangle((cx + dx, cy + dy, cx + dx + 6, cy + dy + 6), fill=(0, 103, 192))
        draw_text(
            img,
            (desk.width - 80, top + (t.bottom_height - line_height(12)) // 2),
            TASKBAR_CLOCK,
            t.color("text"),
            12,
        )
    for app_id, r in icons:
        if app_id == "__trash__":
            _trash_icon(img, r)
            continue
        app = desk.apps[app_id]
        _icon(img, r, app.icon_color, app.icon_glyph, t)
        if desk.windows_of(app_id):
            cx = r.center[0]
            d.ellipse((cx - 2, r.bottom + 2, cx + 2, r.bottom + 6), fill=t.color("text")[:3])


def _draw_launcher(img: Image.Image, desk: Desktop) -> None:
    launcher = desk.launcher
    if launcher is None:
        return
    t = desk.theme
    d = ImageDraw.Draw(img)
    dark = t.name == "linux"
    rounded(
        d,
        launcher.rect.box(),
        radius=12,
        fill=(40, 40, 44) if dark else t.color("menu")[:3],
        outline=t.color("menu_border")[:3],
    )
    title = "Activities" if dark else "Start"
    draw_text(
        img,
        (launcher.rect.x + 20, launcher.rect.y + 18),
        title,
        (240, 240, 240) if dark else t.color("text"),
        15,
        True,
    )
    for app_id, r in launcher.entries:
        app = desk.apps[app_id]
        icon = Rect(r.x + (r.w - 48) // 2, r.y + 6, 48, 48)
        _icon(img, icon, app.icon_color, app.icon_glyph, t)
        label = fit_text(app.name, r.w, 12)
        draw_text(
            img,
            (r.x + (r.w - text_width(label, 12)) // 2, icon.bottom + 6),
            label,
            (240, 240, 240) if dark else t.color("text"),
            12,
        )


def _draw_popup(img: Image.Image, desk: Desktop) -> None:
    popup = desk.popup
    if popup is None:
        return
    t = desk.theme
    d = ImageDraw.Draw(img)
    rounded(
        d, popup.rect.box(), radius=6, fill=t.color("menu")[:3], outline=t.color("menu_border")[:3]
    )
    size = t.font_size
    for item, r in popup.item_rects():
        if item.separator_before:
            d.line((r.x + 8, r.y - 4, r.right - 8, r.y - 4), fill=t.color("menu_border")[:3])
        color = t.color("text") if item.enabled else t.color("muted")
        y = r.y + (r.h - line_height(size)) // 2
        if item.checked:
            draw_text(img, (r.x + 6, y), "✓", color, size)
        draw_text(img, (r.x + 24, y), item.label, color, size)
        if item.submenu is not None:
            draw_text(img, (r.right - 20, y), "▸", color, size)
        elif item.shortcut:
            shown = _shortcut_text(item.shortcut, t)
            draw_text(
                img, (r.right - 12 - text_width(shown, size), y), shown, t.color("muted"), size
            )


def _shortcut_text(shortcut: tuple[str, ...], theme: Theme) -> str:
    names = {
        "mod": "⌘" if theme.name == "macos" else "Ctrl",
        "shift": "⇧" if theme.name == "macos" else "Shift",
        "alt": "⌥" if theme.name == "macos" else "Alt",
    }
    parts = [names.get(k, k.upper() if len(k) == 1 else k.title()) for k in shortcut]
    return "".join(parts) if theme.name == "macos" else "+".join(parts)


def _draw_notifications(img: Image.Image, desk: Desktop) -> None:
    t = desk.theme
    d = ImageDraw.Draw(img)
    dark = t.name == "linux"
    for n in desk.notifications:
        rounded(
            d,
            n.rect.box(),
            radius=10,
            fill=t.color("notification")[:3],
            outline=t.color("menu_border")[:3],
        )
        fg = (240, 240, 240) if dark else t.color("text")
        draw_text(
            img,
            (n.rect.x + 14, n.rect.y + 10),
            fit_text(n.title, n.rect.w - 50, 13, True),
            fg,
            13,
            True,
        )
        draw_text(img, (n.rect.x + 14, n.rect.y + 34), fit_text(n.body, n.rect.w - 28, 12), fg, 12)
        c = n.close_rect
        draw_text(img, (c.x + 5, c.y + 2), "×", fg, 14)


_BARS: dict[tuple[Any, ...], tuple[Image.Image | None, Image.Image | None]] = {}


def _bars_key(desk: Desktop) -> tuple[Any, ...]:
    """Everything the OS bars show: the look, the size, the menu bar's titles, the
    Dock / taskbar icons and which apps are running."""
    focused = desk.focused_window
    return (
        desk.theme.name,
        desk.width,
        desk.height,
        focused.app.name if focused else None,
        tuple((t, r) for t, r in desk.top_menu_titles()),
        tuple(
            (a, r, bool(desk.windows_of(a)) if a in desk.apps else False)
            for a, r in desk.dock_icons()
        ),
    )


def _paste_bars(img: Image.Image, desk: Desktop) -> None:
    """The top and bottom bars, drawn once per distinct content and pasted after."""
    # The bars change only with the desktop's chrome (windows opened, closed, raised).
    memo = getattr(desk, "_bars_memo", None)
    if memo is not None and memo[0] == desk.chrome_version:
        key = memo[1]
    else:
        key = _bars_key(desk)
        desk._bars_memo = (desk.chrome_version, key)  # type: ignore[attr-defined]
    if key not in _BARS:
        if len(_BARS) > 256:
            _BARS.clear()
        base = wallpaper(desk.theme, (desk.width, desk.height)).copy()
        _draw_top_bar(base, desk)
        _draw_bottom_bar(base, desk)
        top_h, bottom_h = desk.theme.top_height, desk.theme.bottom_height
        top = base.crop((0, 0, desk.width, top_h)) if top_h else None
        bottom = (
            base.crop((0, desk.height - bottom_h, desk.width, desk.height)) if bottom_h else None
        )
        _BARS[key] = (top, bottom)
    top, bottom = _BARS[key]
    if top is not None:
        img.paste(top, (0, 0))
    if bottom is not None:
        img.paste(bottom, (0, desk.height - bottom.height))


def render(desk: Desktop) -> Image.Image:
    """The full screenshot of the desktop."""
    img = wallpaper(desk.theme, (desk.width, desk.height)).copy()
    d = ImageDraw.Draw(img)
    for win in desk.windows:
        if win.minimized:
            continue
        if win.image is None or win.dirty or win.image.size != (win.rect.w, win.rect.h):
            win.image = render_window(win)
        # A cheap drop shadow: two dark strips along the right and bottom edges.
        d.rectangle(
            (win.rect.right, win.rect.y + 4, win.rect.right + 2, win.rect.bottom + 2),
            fill=(40, 40, 48),
        )
        d.rectangle(
            (win.rect.x + 4, win.rect.bottom, win.rect.right + 2, win.rect.bottom + 2),
            fill=(40, 40, 48),
        )
        img.paste(win.image, (win.rect.x, win.rect.y))
    _paste_bars(img, desk)
    _draw_notifications(img, desk)
    _draw_launcher(img, desk)
    _draw_popup(img, desk)
    return img

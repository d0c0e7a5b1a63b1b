"""The OS shell's furniture and where it sits: popup menus, toasts, the launcher, and the
layout of the Dock / taskbar, the Start button and GNOME's Activities button.

Layout is a pure function of the theme, the screen size and the launchable apps, so the
renderer, the desktop's hit testing and the oracles agree on every rectangle.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any, Protocol

from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.theme import Theme
from cua_bench.envs.sim.widgets import MenuItem

ITEM_H = 24


class Launchable(Protocol):
    app_id: str


@dataclass
class Popup:
    """An open menu: its items, screen rectangle and the window it acts for."""

    items: list[MenuItem]
    rect: Rect
    owner: Any  # the Window it acts for, or None for the OS bars' menus
    id: str

    def item_rects(self) -> list[tuple[MenuItem, Rect]]:
        out, y = [], self.rect.y + 4
        for item in self.items:
            if item.separator_before:
                y += 8
            out.append((item, Rect(self.rect.x, y, self.rect.w, ITEM_H)))
            y += ITEM_H
        return out


@dataclass
class Notification:
    """A toast (a distractor the agent may dismiss)."""

    title: str
    body: str
    rect: Rect

    @property
    def close_rect(self) -> Rect:
        return Rect(self.rect.right - 26, self.rect.y + 6, 20, 20)


@dataclass
class Launcher:
    """Start menu (Windows) or Activities overview (GNOME): a grid of app buttons."""

    rect: Rect
    entries: list[tuple[str, Rect]] = field(default_factory=list)


def dock_icons(
    theme: Theme, size: tuple[int, int], apps: Sequence[Launchable]
) -> list[tuple[str, Rect]]:
    """(app id, screen rect) of the Dock / taskbar icons; the Dock ends with the Trash."""
    width, height = size
    bar = theme.bottom_bar
    if not bar:
        return []
    icon, margin = int(bar["icon"]), int(bar["margin"])
    y = height - theme.bottom_height + (theme.bottom_height - icon) // 2
    if bar["kind"] == "taskbar":
        total = (len(apps) + 1) * (icon + margin)
        x = (width - total) // 2 + icon + margin  # the Start button comes first
    else:
        total = (len(apps) + 1) * (icon + margin)  # plus the Trash
        x = (width - total) // 2
    out = []
    for app in apps:
        out.append((app.app_id, Rect(x, y, icon, icon)))
        x += icon + margin
    if bar["kind"] == "dock":
        out.append(("__trash__", Rect(x + margin, y, icon, icon)))
    return out


def start_button(theme: Theme, size: tuple[int, int], n_apps: int) -> Rect | None:
    width, height = size
    bar = theme.bottom_bar
    if not bar or not bar.get("start_button"):
        return None
    icon, margin = int(bar["icon"]), int(bar["margin"])
    total = (n_apps + 1) * (icon + margin)
    x = (width - total) // 2
    y = height - theme.bottom_height + (theme.bottom_height - icon) // 2
    return Rect(x, y, icon, icon)


def activities_button(theme: Theme) -> Rect | None:
    return (
        Rect(8, 0, 96, theme.top_height)
        if theme.top_bar and theme.top_bar["kind"] == "gnome"
        else None
    )


def launcher(theme: Theme, size: tuple[int, int], apps: Sequence[Launchable]) -> Launcher:
    """The Start menu above the taskbar, or the Activities grid below the top bar."""
    width, height = size
    cols = 6
    cell = 110
    rows = (len(apps) + cols - 1) // cols
    w, h = cols * cell + 40, rows * cell + 80
    if theme.name == "windows":
        rect = Rect((width - w) // 2, height - theme.bottom_height - h - 12, w, h)
    else:
        rect = Rect((width - w) // 2, theme.top_height + 60, w, h)
    entries = []
    for i, app in enumerate(apps):
        r, c = divmod(i, cols)
        entries.append(
            (
                app.app_id,
                Rect(rect.x + 20 + c * cell, rect.y + 60 + r * cell, cell - 10, cell - 10),
            )
        )
    return Launcher(rect, entries)


def notification_rect(theme: Theme, size: tuple[int, int], shown: int) -> Rect:
    """Where the next toast goes, ``shown`` toasts being on screen already."""
    width, height = size
    w, h = 340, 64
    if theme.name == "linux":
        return Rect((width - w) // 2, theme.top_height + 8, w, h)
    if theme.name == "windows":
        return Rect(width - w - 12, height - theme.bottom_height - h - 12 - 72 * shown, w, h)
    return Rect(width - w - 12, theme.top_height + 8 + 72 * shown, w, h)

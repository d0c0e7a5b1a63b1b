"""macOS Control-click: a click while Control is held opens the context menu.

Calendar and Reminders phrasings say "Control-click"; an agent may hold Control
(key_down) and click instead of right-clicking, which on a Mac is the same gesture.
"""

from __future__ import annotations

from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.widgets.base import Host, Widget
from cua_bench.envs.sim.widgets.lists import ListView


def control_click_menu(widget: Widget, x: float, y: float, win: Host) -> bool:
    """Open ``widget``'s context menu at (x, y) (window-local) if this is a Control-click."""
    desk = win.desktop
    if desk.theme.name != "macos" or "ctrl" not in desk.held:
        return False
    items = widget.context_items(x, y, win)
    if not items:
        return False
    at = Rect(int(win.rect.x + x), int(win.rect.y + y), 0, 0)
    desk.open_popup(items, at, owner=win, popup_id=f"ctx:{widget.id}")
    return True


class ContextListView(ListView):
    """A list whose rows also answer Control-click with their context menu."""

    def on_click(self, x: float, y: float, win: Host) -> bool:
        return control_click_menu(self, x, y, win) or super().on_click(x, y, win)

"""The widget toolkit of the simulated desktop: written once, drawn in each OS look.

Apps describe their windows as a tree of widgets built from app state on every change
(the state is the truth; the screenshot is rendered from it). What a widget must keep
between rebuilds (caret, selection, scroll, undo history) lives in its window's ``ui``
store under the widget's id, so ids must be stable.

Every widget has an id, a rectangle in screen pixels and event hooks; ``hit`` finds the
deepest widget under a point. Hooks return True when they handled the event. Widgets
see their window through :class:`Host`, so this package imports nothing above it.
Widgets only one app uses live in that app's package.
"""

from cua_bench.envs.sim.widgets.base import Callback, Host, Menu, MenuItem, Widget, rounded_rect
from cua_bench.envs.sim.widgets.context import ContextListView, control_click_menu
from cua_bench.envs.sim.widgets.controls import (
    Button,
    Checkbox,
    Dropdown,
    Label,
    Panel,
    Slider,
    Tabs,
    Toggle,
)
from cua_bench.envs.sim.widgets.lists import ListView, Row
from cua_bench.envs.sim.widgets.text_field import TextField

__all__ = [
    "Button",
    "Callback",
    "Checkbox",
    "ContextListView",
    "Dropdown",
    "Host",
    "Label",
    "ListView",
    "Menu",
    "MenuItem",
    "Panel",
    "Row",
    "Slider",
    "Tabs",
    "TextField",
    "Toggle",
    "Widget",
    "control_click_menu",
    "rounded_rect",
]

"""System Settings pages of the input devices: keyboard (input sources and the dialogs
that add or remove one), mouse, trackpad and touchpad."""

from __future__ import annotations

from typing import Any

from cua_bench.envs.sim.apps.system_settings.data import NATURAL_WIN, slug
from cua_bench.envs.sim.apps.system_settings.views.kit import PageKit
from cua_bench.envs.sim.apps.system_settings.widgets import Form
from cua_bench.envs.sim.widgets import Row, Tabs
from cua_bench.envs.sim.window import Window


class InputDevicePages(PageKit):
    """The keyboard and pointing-device pages and their dialogs."""

    # ------------------------------------------------------------ pages: keyboard, pointing

    def _p_macos_keyboard(self, f: Form, win: Window) -> None:
        self.misc_slider(f, "key_repeat", "Key repeat rate", 70)
        self.misc_slider(f, "repeat_delay", "Delay until repeat", 40)
        self.misc_toggle(f, "kbd_brightness", "Adjust keyboard brightness in low light", True)
        self.misc_toggle(f, "kbd_navigation", "Keyboard navigation")
        f.heading("Text Input")
        f.button(
            "keyboard.edit_sources",
            "Input Sources: " + ", ".join(self.app.sources()),
            "Edit…",
            lambda: self.sources_sheet(win),
        )
        f.heading("Dictation")
        self.misc_toggle(f, "dictation", "Dictation")

    def sources_sheet(self, win: Window) -> None:
        def build(f: Form, dlg: Window, v: dict[str, Any]) -> None:
            sel = v.get("sel")
            f.listview(
                "sources.list",
                [Row(s, [s]) for s in self.app.sources()],
                5,
                selected=sel,
                on_select=lambda k: v.__setitem__("sel", k),
            )

            def remove() -> None:
                self.app.remove_source(sel or "")
                v.pop("sel", None)

            f.buttons(
                [
                    ("sources.add", "+", lambda: self.add_source_dialog(dlg), True),
                    ("sources.remove", "−", remove, bool(sel) and len(self.app.sources()) > 1),
                ]
            )
            self.misc_toggle(f, "input_menu", "Show Input menu in menu bar", True)

        self.dialog(
            win, "Input Sources", (520, 340), build, None, {}, ok_label="Done", cancel=False
        )

    def add_source_dialog(self, parent: Window) -> None:
        def build(f: Form, dlg: Window, v: dict[str, Any]) -> None:
            def activate(key: str) -> None:
                v["sel"] = key
                dlg.data["submit"]()

            f.listview(
                "add.list",
                [Row(x, [x]) for x in self.app.layouts_to_add()],
                7,
                selected=v.get("sel"),
                on_select=lambda k: v.__setitem__("sel", k),
                on_activate=activate,
            )

        def ok(v: dict[str, Any]) -> str | None:
            if not v.get("sel"):
                return "Choose an input source."
            self.app.add_source(v["sel"])
            return None

        title = "Add an Input Source" if self.app.theme_name == "linux" else "Add Input Source"
        self.dialog(parent, title, (460, 330), build, ok, {}, ok_label="Add")

    def _p_linux_keyboard(self, f: Form, win: Window) -> None:
        f.heading("Input Sources")
        f.caption("Includes keyboard layouts and input methods")
        sel = win.data.get("sel")
        f.listview(
            "sources.list",
            [Row(s, [s]) for s in self.app.sources()],
            4,
            selected=sel,
            on_select=lambda k: self.app.select(win, k),
        )
        f.buttons(
            [
                ("sources.add", "Add Input Source…", lambda: self.add_source_dialog(win), True),
                (
                    "sources.remove",
                    "Remove",
                    lambda: self.app.remove_source(sel or ""),
                    bool(sel) and len(self.app.sources()) > 1,
                ),
            ]
        )
        f.heading("Input Source Switching")
        self.misc_dropdown(
            f,
            "source_switching",
            "Switch input sources",
            [
                "Use the same source for all windows",
                "Switch input sources individually for each window",
            ],
            width=360,
        )
        f.heading("Special Character Entry")
        self.misc_dropdown(
            f, "compose_key", "Compose Key", ["Off", "Right Alt", "Left Alt", "Menu"], width=160
        )

    def _p_macos_mouse(self, f: Form, win: Window) -> None:
        self.misc_slider(f, "mouse_speed", "Tracking speed", 50)
        f.toggle(
            "mouse.natural",
            "Natural scrolling",
            bool(self.app.sys("mouse.natural_scrolling")),
            lambda v: self.app.put("mouse.natural_scrolling", v),
        )
        self.misc_dropdown(
            f,
            "secondary_click",
            "Secondary click",
            ["Click Right Side", "Click Left Side"],
            width=200,
        )
        self.misc_slider(f, "double_click", "Double-Click speed", 60)
        self.misc_slider(f, "scroll_speed", "Scrolling speed", 50)

    def _p_macos_trackpad(self, f: Form, win: Window) -> None:
        tabs = ["Point & Click", "Scroll & Zoom", "More Gestures"]
        tab = win.data.get("tab", tabs[0])
        f.add(Tabs("trackpad.tabs", f.take(28, 12), tabs, tab, lambda t: self.app.set_tab(win, t)))
        if tab == "Scroll & Zoom":
            f.toggle(
                "trackpad.natural",
                "Natural scrolling",
                bool(self.app.sys("touchpad.natural_scrolling")),
                lambda v: self.app.put("touchpad.natural_scrolling", v),
            )
            self.misc_toggle(f, "tp_zoom", "Zoom in or out", True)
            self.misc_toggle(f, "tp_smart_zoom", "Smart zoom")
            self.misc_toggle(f, "tp_rotate", "Rotate", True)
        elif tab == "Point & Click":
            self.misc_slider(f, "tp_speed", "Tracking speed", 50)
            self.misc_dropdown(f, "tp_click", "Click", ["Light", "Medium", "Firm"], width=160)
            self.misc_toggle(f, "tp_force", "Force Click and haptic feedback", True)
            self.misc_toggle(f, "tp_lookup", "Look up & data detectors", True)
            self.misc_toggle(f, "tp_tap", "Tap to click")
        else:
            for label in (
                "Swipe between pages",
                "Swipe between full-screen apps",
                "Mission Control",
                "App Exposé",
            ):
                self.misc_toggle(f, f"tp_{slug(label)}", label, True)

    def _p_windows_touchpad(self, f: Form, win: Window) -> None:
        self.misc_toggle(f, "tp_on", "Touchpad", True)
        f.slider(
            "misc.tp_speed",
            "Cursor speed",
            self.app.misc("tp_speed", 50),
            lambda v: self.app.set_misc("tp_speed", v),
            show_value=True,
        )
        f.heading("Scroll & zoom")
        self.misc_toggle(f, "tp_two_finger", "Drag two fingers to scroll", True)
        natural = bool(self.app.sys("touchpad.natural_scrolling"))
        f.dropdown(
            "touchpad.direction",
            "Scrolling direction",
            list(NATURAL_WIN.values()),
            NATURAL_WIN[natural],
            lambda lab: self.app.put("touchpad.natural_scrolling", lab == NATURAL_WIN[True]),
            width=240,
        )
        self.misc_toggle(f, "tp_pinch", "Pinch to zoom", True)
        f.heading("Taps")
        self.misc_toggle(f, "tp_tap", "Tap with a single finger to single-click", True)

    def _p_windows_mouse(self, f: Form, win: Window) -> None:
        self.misc_dropdown(
            f, "primary_button", "Primary mouse button", ["Left", "Right"], width=120
        )
        f.slider(
            "misc.mouse_speed",
            "Mouse pointer speed",
            self.app.misc("mouse_speed", 50),
            lambda v: self.app.set_misc("mouse_speed", v),
            show_value=True,
        )
        f.heading("Scrolling")
        self.misc_dropdown(
            f,
            "wheel_scroll",
            "Roll the mouse wheel to scroll",
            ["Multiple lines at a time", "One screen at a time"],
            width=240,
        )
        natural = bool(self.app.sys("mouse.natural_scrolling"))
        f.dropdown(
            "mouse.direction",
            "Scrolling direction",
            list(NATURAL_WIN.values()),
            NATURAL_WIN[natural],
            lambda lab: self.app.put("mouse.natural_scrolling", lab == NATURAL_WIN[True]),
            width=240,
        )
        self.misc_toggle(
            f, "scroll_inactive", "Scroll inactive windows when hovering over them", True
        )

    def _p_linux_mouse_touchpad(self, f: Form, win: Window) -> None:
        tab = win.data.get("tab", "Mouse")
        f.add(
            Tabs(
                "mt.tabs",
                f.take(28, 12),
                ["Mouse", "Touchpad"],
                tab,
                lambda t: self.app.set_tab(win, t),
            )
        )
        if tab == "Mouse":
            self.misc_dropdown(f, "primary_button", "Primary Button", ["Left", "Right"], width=120)
            self.misc_slider(f, "mouse_speed", "Pointer Speed", 50)
            self.misc_toggle(f, "mouse_accel", "Mouse Acceleration", True)
            f.toggle(
                "mouse.natural",
                "Natural Scrolling",
                bool(self.app.sys("mouse.natural_scrolling")),
                lambda v: self.app.put("mouse.natural_scrolling", v),
            )
        else:
            self.misc_toggle(f, "tp_on", "Touchpad", True)
            self.misc_toggle(f, "tp_typing", "Disable Touchpad While Typing", True)
            self.misc_slider(f, "tp_speed", "Pointer Speed", 50)
            self.misc_toggle(f, "tp_tap", "Tap to Click", True)
            f.toggle(
                "touchpad.natural",
                "Natural Scrolling",
                bool(self.app.sys("touchpad.natural_scrolling")),
                lambda v: self.app.put("touchpad.natural_scrolling", v),
            )

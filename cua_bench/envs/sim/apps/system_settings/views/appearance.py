"""System Settings pages: appearance (mode, accent colour), wallpaper and background,
macOS Control Center with its clock options, and About."""

from __future__ import annotations

from typing import Any

from cua_bench.envs.sim.apps.system_settings.data import ACCENTS, APP_MODES, slug
from cua_bench.envs.sim.apps.system_settings.views.kit import PageKit
from cua_bench.envs.sim.apps.system_settings.widgets import Form
from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.widgets import Label
from cua_bench.envs.sim.window import Window


class AppearancePages(PageKit):
    """The appearance, wallpaper, Control Center and About pages."""

    # ------------------------------------------------------------ pages: appearance, wallpaper

    def _p_macos_appearance(self, f: Form, win: Window) -> None:
        theme = self.app.sys("appearance.theme")
        f.heading("Appearance")
        self.cards(
            f,
            [
                (
                    f"appearance.{k}",
                    k.title(),
                    theme == k,
                    lambda k=k: self.app.put("appearance.theme", k),
                    k,
                )
                for k in ("auto", "light", "dark")
            ],
        )
        f.heading("Accent color")
        self.swatches(f)
        highlight = ["Accent Color"] + [v[0] for k, v in ACCENTS.items() if k != "multicolor"]
        self.misc_dropdown(f, "highlight", "Highlight color", highlight, width=200)
        self.misc_dropdown(
            f, "sidebar_icons", "Sidebar icon size", ["Medium", "Small", "Large"], width=200
        )
        self.misc_toggle(f, "wallpaper_tint", "Allow wallpaper tinting in windows", True)
        self.misc_dropdown(
            f,
            "scroll_bars",
            "Show scroll bars",
            ["Automatically based on mouse or trackpad", "When scrolling", "Always"],
            width=330,
        )

    def _p_linux_appearance(self, f: Form, win: Window) -> None:
        theme = self.app.sys("appearance.theme")
        f.heading("Style")
        self.cards(
            f,
            [
                (
                    "appearance.light",
                    "Default",
                    theme != "dark",
                    lambda: self.app.put("appearance.theme", "light"),
                    "light",
                ),
                (
                    "appearance.dark",
                    "Dark",
                    theme == "dark",
                    lambda: self.app.put("appearance.theme", "dark"),
                    "dark",
                ),
            ],
        )
        f.heading("Accent Color")
        self.swatches(f)
        f.heading("Background")
        self.wallpaper_cards(f, "Adwaita")
        f.buttons(
            [("wallpaper.add_picture", "Add Picture…", lambda: self.app.pick_wallpaper(win), True)]
        )

    def _p_windows_colors(self, f: Form, win: Window) -> None:
        theme = self.app.sys("appearance.theme")
        custom = bool(self.app.misc("custom_mode"))
        mode = "Custom" if custom else ("Dark" if theme == "dark" else "Light")

        def set_mode(m: str) -> None:
            self.app.set_misc("custom_mode", m == "Custom")
            if m != "Custom":
                self.app.put("appearance.theme", m.lower())
                self.app.set_misc("app_mode", m)

        f.dropdown(
            "colors.mode",
            "Choose your mode",
            ["Light", "Dark", "Custom"],
            mode,
            set_mode,
            width=160,
        )
        if custom:
            f.dropdown(
                "colors.windows_mode",
                "Choose your default Windows mode",
                APP_MODES,
                "Dark" if theme == "dark" else "Light",
                lambda m: self.app.put("appearance.theme", m.lower()),
                width=160,
            )
            f.dropdown(
                "colors.app_mode",
                "Choose your default app mode",
                APP_MODES,
                self.app.misc("app_mode", mode if mode != "Custom" else "Light"),
                lambda m: self.app.set_misc("app_mode", m),
                width=160,
            )
        self.misc_toggle(f, "transparency", "Transparency effects", True)
        manual = self.app.misc("accent_mode", "Automatic") == "Manual"
        f.dropdown(
            "colors.accent_mode",
            "Accent color",
            ["Manual", "Automatic"],
            "Manual" if manual else "Automatic",
            lambda m: self.app.set_misc("accent_mode", m),
            width=160,
        )
        self.swatches(f, enabled=manual)
        self.misc_toggle(f, "accent_start", "Show accent color on Start and taskbar")
        self.misc_toggle(f, "accent_title", "Show accent color on title bars and window borders")

    def _p_windows_background(self, f: Form, win: Window) -> None:
        kinds = ["Picture", "Solid color", "Slideshow", "Windows spotlight"]
        kind = self.app.misc("bg_kind", "Picture")
        self.misc_dropdown(f, "bg_kind", "Personalize your background", kinds, width=200)
        if kind == "Picture":
            f.heading("Recent images")
            self.wallpaper_cards(f, "Windows (light)")
            f.button(
                "wallpaper.browse",
                "Choose a photo",
                "Browse photos",
                lambda: self.app.pick_wallpaper(win),
                width=140,
            )
            self.misc_dropdown(
                f,
                "bg_fit",
                "Choose a fit for your desktop image",
                ["Fill", "Fit", "Stretch", "Tile", "Center", "Span"],
                width=160,
            )

    def _p_macos_wallpaper(self, f: Form, win: Window) -> None:
        current = self.app.sys("desktop.wallpaper")
        shown = "macOS Sequoia" if current == "default" else str(current).rsplit("/", 1)[-1]
        f.add(Label("wallpaper.current", f.take(24), f"Wallpaper: {shown}", bold=True))
        f.buttons(
            [
                ("wallpaper.add_photo", "Add Photo…", lambda: self.app.pick_wallpaper(win), True),
                (
                    "wallpaper.add_folder",
                    "Add Folder or Album…",
                    lambda: self.app.set_misc("folder_prompt", True),
                    True,
                ),
            ]
        )
        self.misc_toggle(f, "wallpaper_screensaver", "Show as screen saver", True)
        f.heading("Dynamic Wallpapers and Your Photos")
        self.wallpaper_cards(f, "macOS Sequoia")

    def _p_macos_control_center(self, f: Form, win: Window) -> None:
        f.heading("Control Center Modules")
        for mod in ("Wi-Fi", "Bluetooth", "AirDrop", "Focus", "Sound"):
            self.misc_dropdown(
                f, f"cc.{slug(mod)}", mod, ["Show in Menu Bar", "Don't Show in Menu Bar"], width=220
            )
        f.heading("Menu Bar Only")
        f.button(
            "cc.clock_options",
            "Clock",
            "Clock Options…",
            lambda: self.clock_options(win),
            width=140,
        )
        self.misc_dropdown(
            f,
            "cc.spotlight",
            "Spotlight",
            ["Show in Menu Bar", "Don't Show in Menu Bar"],
            width=220,
        )

    def clock_options(self, win: Window) -> None:
        def build(f: Form, dlg: Window, v: dict[str, Any]) -> None:
            self.misc_dropdown(
                f, "clock_date", "Show date", ["When Space Allows", "Always", "Never"], width=200
            )
            self.misc_toggle(f, "clock_weekday", "Show the day of the week", True)
            self.misc_toggle(f, "clock_seconds", "Display the time with seconds")
            # the same preference as Date & Time > 24-hour time
            f.toggle(
                "clock.24h",
                "Use a 24-hour clock",
                bool(self.app.sys("datetime.format_24h")),
                lambda on: self.app.put("datetime.format_24h", on),
            )
            self.misc_toggle(f, "clock_ampm", "Show AM/PM", True)

        self.dialog(
            win, "Clock Options", (540, 330), build, None, {}, ok_label="Done", cancel=False
        )

    def _p_about(self, f: Form, win: Window) -> None:
        info = {
            "macos": [
                ("Name", "Alex's MacBook Pro"),
                ("Chip", "Apple M3 Pro"),
                ("Memory", "18 GB"),
                ("macOS", "Sequoia 15.2"),
            ],
            "windows": [
                ("Device name", "ALEX-PC"),
                ("Processor", "Intel Core i7-1360P"),
                ("Installed RAM", "16.0 GB"),
                ("Edition", "Windows 11 Pro"),
            ],
            "linux": [
                ("Device Name", "alex-laptop"),
                ("Processor", "AMD Ryzen 7 7840U"),
                ("Memory", "32.0 GiB"),
                ("OS Name", "Fedora Linux 40"),
            ],
        }[self.app.theme_name]
        for label, value in info:
            f.row(
                f"about.{slug(label)}",
                Label(f"about.{slug(label)}.k", Rect(f.x + 12, f.y, 200, Form.ROW), label),
                Label(
                    f"about.{slug(label)}.v",
                    Rect(f.x + 220, f.y, f.w - 240, Form.ROW),
                    value,
                    color=win.theme.color("muted"),
                ),
            )

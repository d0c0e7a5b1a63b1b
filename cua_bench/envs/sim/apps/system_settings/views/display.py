"""System Settings pages: displays and night light (macOS's Night Shift sheet, the
schedules and their time pickers)."""

from __future__ import annotations

from typing import Any

from cua_bench.envs.sim.apps.system_settings.views.kit import PageKit
from cua_bench.envs.sim.apps.system_settings.widgets import Form, NavRow, Radio, Switch
from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.window import Window


class DisplayPages(PageKit):
    """The display and night light pages."""

    # ------------------------------------------------------------ pages: displays, night light

    def _p_macos_displays(self, f: Form, win: Window) -> None:
        f.caption("Built-in Liquid Retina XDR Display")
        self.misc_dropdown(
            f, "resolution", "Resolution", ["Default", "Larger Text", "More Space"], width=180
        )
        self.misc_slider(f, "brightness", "Brightness", 70)
        self.misc_toggle(f, "auto_brightness", "Automatically adjust brightness", True)
        self.misc_toggle(f, "true_tone", "True Tone", True)
        self.misc_dropdown(f, "refresh", "Refresh rate", ["ProMotion", "60 Hertz"], width=180)
        f.buttons(
            [
                (
                    "displays.advanced",
                    "Advanced…",
                    lambda: self.app.set_misc("advanced_seen", True),
                    True,
                ),
                ("displays.night_shift", "Night Shift…", lambda: self.night_shift_sheet(win), True),
            ]
        )

    def night_shift_sheet(self, win: Window) -> None:
        names = {"off": "Off", "custom": "Custom", "sunset_to_sunrise": "Sunset to Sunrise"}
        by_name = {v: k for k, v in names.items()}

        def build(f: Form, dlg: Window, v: dict[str, Any]) -> None:
            f.dropdown(
                "night.schedule",
                "Schedule",
                list(names.values()),
                names.get(v["schedule"], "Off"),
                lambda lab: v.__setitem__("schedule", by_name[lab]),
                width=200,
            )
            if v["schedule"] == "custom":
                self.time_row(
                    f, "night.from", "From", v["from"], lambda t: v.__setitem__("from", t)
                )
                self.time_row(f, "night.to", "To", v["to"], lambda t: v.__setitem__("to", t))
            f.toggle(
                "night.manual",
                "Turn on until tomorrow",
                v["on"],
                lambda on: v.__setitem__("on", on),
            )
            f.slider(
                "night.temperature",
                "Color temperature",
                v["temp"],
                lambda x: v.__setitem__("temp", x),
                width=240,
            )

        def ok(v: dict[str, Any]) -> None:
            self.app.put("display.night_light_schedule", v["schedule"])
            self.app.put("display.night_light_from", v["from"])
            self.app.put("display.night_light_to", v["to"])
            self.app.put("display.night_light", v["on"])
            self.app.set_misc("night_temp", v["temp"])

        values = {
            "schedule": self.app.sys("display.night_light_schedule", "off"),
            "from": self.app.sys("display.night_light_from", "22:00"),
            "to": self.app.sys("display.night_light_to", "07:00"),
            "on": bool(self.app.sys("display.night_light")),
            "temp": self.app.misc("night_temp", 50),
        }
        self.dialog(win, "Night Shift", (560, 330), build, ok, values, ok_label="Done")

    def _p_windows_display(self, f: Form, win: Window) -> None:
        f.heading("Brightness & color")
        f.slider(
            "misc.brightness",
            "Brightness",
            self.app.misc("brightness", 70),
            lambda v: self.app.set_misc("brightness", v),
            show_value=True,
        )
        r = f.take(Form.ROW)
        f.add(
            NavRow(
                "nav.night_light",
                Rect(r.x, r.y, r.w - 70, r.h),
                "Night light",
                lambda: self.app.push(win, "night_light"),
                detail="Use warmer colors",
            )
        )
        f.add(
            Switch(
                "display.night_light",
                Rect(r.right - 60, r.y, 56, r.h),
                "",
                bool(self.app.sys("display.night_light")),
                lambda v: self.app.put("display.night_light", v),
            )
        )
        self.misc_toggle(f, "hdr", "Use HDR")
        f.heading("Scale & layout")
        self.misc_dropdown(
            f, "scale", "Scale", ["100%", "125% (Recommended)", "150%", "175%"], width=220
        )
        self.misc_dropdown(
            f,
            "resolution",
            "Display resolution",
            ["1920 × 1200 (Recommended)", "1680 × 1050", "1280 × 800"],
            width=220,
        )
        self.misc_dropdown(
            f,
            "orientation",
            "Display orientation",
            ["Landscape", "Portrait", "Landscape (flipped)"],
            width=220,
        )

    def time_rows(self, f: Form, labels: tuple[str, str]) -> None:
        self.time_row(
            f,
            "night.from",
            labels[0],
            self.app.sys("display.night_light_from", "22:00"),
            lambda t: self.app.put("display.night_light_from", t),
        )
        self.time_row(
            f,
            "night.to",
            labels[1],
            self.app.sys("display.night_light_to", "07:00"),
            lambda t: self.app.put("display.night_light_to", t),
        )

    def _p_windows_night_light(self, f: Form, win: Window) -> None:
        on = bool(self.app.sys("display.night_light"))
        f.button(
            "night.now",
            "Night light",
            "Turn off now" if on else "Turn on now",
            lambda: self.app.put("display.night_light", not on),
            width=140,
        )
        f.slider(
            "misc.night_strength",
            "Strength",
            self.app.misc("night_strength", 48),
            lambda v: self.app.set_misc("night_strength", v),
            show_value=True,
        )
        sched = self.app.sys("display.night_light_schedule", "off")

        def scheduled(v: bool) -> None:
            self.app.put(
                "display.night_light_schedule",
                self.app.misc("schedule", "sunset_to_sunrise") if v else "off",
            )

        f.toggle("night.schedule_on", "Schedule night light", sched != "off", scheduled)
        if sched != "off":
            f.add(
                Radio(
                    "night.sunset",
                    Rect(f.x + 12, f.y, f.w - 24, 26),
                    "Sunset to sunrise (7:52 PM; 6:41 AM)",
                    sched == "sunset_to_sunrise",
                    lambda _: self.app.set_schedule("sunset_to_sunrise"),
                )
            )
            f.y += 30
            f.add(
                Radio(
                    "night.set_hours",
                    Rect(f.x + 12, f.y, f.w - 24, 26),
                    "Set hours",
                    sched == "custom",
                    lambda _: self.app.set_schedule("custom"),
                )
            )
            f.y += 32
            if sched == "custom":
                self.time_rows(f, ("Turn on", "Turn off"))

    def _p_linux_displays(self, f: Form, win: Window) -> None:
        f.caption("Built-in display")
        self.misc_dropdown(
            f,
            "orientation",
            "Orientation",
            ["Landscape", "Portrait Right", "Portrait Left"],
            width=200,
        )
        self.misc_dropdown(
            f,
            "resolution",
            "Resolution",
            ["1920 × 1200 (16:10)", "1680 × 1050 (16:10)", "1280 × 800 (16:10)"],
            width=200,
        )
        self.misc_dropdown(f, "refresh", "Refresh Rate", ["60.00 Hz", "48.00 Hz"], width=200)
        self.misc_dropdown(f, "scale", "Scale", ["100 %", "125 %", "150 %", "200 %"], width=200)
        f.nav(
            "nav.night_light",
            "Night Light",
            lambda: self.app.push(win, "night_light"),
            self._detail("night_light"),
        )

    def _p_linux_night_light(self, f: Form, win: Window) -> None:
        on = bool(self.app.sys("display.night_light"))

        def switch(v: bool) -> None:
            self.app.put("display.night_light", v)
            self.app.put(
                "display.night_light_schedule",
                self.app.misc("schedule", "sunset_to_sunrise") if v else "off",
            )

        f.toggle("night.enabled", "Night Light", on, switch)
        names = {"sunset_to_sunrise": "Sunset to Sunrise", "custom": "Manual Schedule"}
        by_name = {v: k for k, v in names.items()}
        current = (
            self.app.sys("display.night_light_schedule")
            if on
            else self.app.misc("schedule", "sunset_to_sunrise")
        )
        f.dropdown(
            "night.schedule",
            "Schedule",
            list(names.values()),
            names.get(current, "Sunset to Sunrise"),
            lambda lab: self.app.set_schedule(by_name[lab]),
            width=200,
            enabled=on,
        )
        if on and current == "custom":
            self.time_rows(f, ("From", "To"))
        self.misc_slider(f, "night_temp", "Color Temperature", 50)

"""System Settings pages: date and time (time zone, 24-hour clock), language and region
(formats, display language, Windows' keyboards and time formats)."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from cua_bench.envs.sim import dialogs
from cua_bench.envs.sim.apps.system_settings.data import (
    LANGUAGES,
    LONG_TIMES,
    REGIONS,
    SHORT_TIMES,
    ZONES,
)
from cua_bench.envs.sim.apps.system_settings.views.kit import PageKit
from cua_bench.envs.sim.apps.system_settings.widgets import Form
from cua_bench.envs.sim.widgets import Label, Row
from cua_bench.envs.sim.window import Window


class RegionPages(PageKit):
    """The date, time, language and region pages and their dialogs."""

    # ------------------------------------------------------------ pages: date, time, region

    def _p_macos_datetime(self, f: Form, win: Window) -> None:
        self.misc_toggle(f, "auto_time", "Set time and date automatically", True)
        f.caption("Source: time.apple.com")
        f.toggle(
            "datetime.24h",
            "24-hour time",
            bool(self.app.sys("datetime.format_24h")),
            lambda v: self.app.put("datetime.format_24h", v),
        )
        self.misc_toggle(f, "lock_24h", "Show 24-hour time on Lock Screen")
        auto = bool(self.app.sys("datetime.auto_timezone"))
        f.toggle(
            "datetime.auto_tz",
            "Set time zone automatically using your current location",
            auto,
            lambda v: self.app.put("datetime.auto_timezone", v),
        )
        by_label = {f"{c} - {co}": z for z, (c, co, _) in ZONES.items()}
        zone = self.app.sys("datetime.timezone", "")
        city = ZONES.get(zone, (zone, "", ""))
        f.dropdown(
            "datetime.city",
            "Closest city",
            sorted(by_label),
            f"{city[0]} - {city[1]}",
            lambda lab: self.app.put("datetime.timezone", by_label[lab]),
            width=240,
            enabled=not auto,
        )
        f.caption(f"Time zone: {zone}", id="datetime.zone_label")

    def _p_windows_datetime(self, f: Form, win: Window) -> None:
        f.add(
            Label(
                "datetime.now", f.take(30), "9:41 AM    Monday, January 4, 2027", bold=True, size=16
            )
        )
        self.misc_toggle(f, "auto_time", "Set time automatically", True)
        auto = bool(self.app.sys("datetime.auto_timezone"))
        f.toggle(
            "datetime.auto_tz",
            "Set time zone automatically",
            auto,
            lambda v: self.app.put("datetime.auto_timezone", v),
        )
        by_label = {w: z for z, (_, _, w) in ZONES.items()}
        zone = self.app.sys("datetime.timezone", "")
        f.dropdown(
            "datetime.timezone",
            "Time zone",
            list(by_label),
            ZONES.get(zone, ("", "", zone))[2],
            lambda lab: self.app.put("datetime.timezone", by_label[lab]),
            width=400,
            enabled=not auto,
        )
        self.misc_toggle(f, "dst", "Adjust for daylight saving time automatically", True)
        f.heading("Additional settings")
        f.button(
            "datetime.sync",
            "Synchronize your clock",
            "Sync now",
            lambda: self.app.set_misc("synced", True),
            width=110,
        )
        self.misc_toggle(f, "tray_time", "Show time and date in the System tray", True)

    def _p_linux_datetime(self, f: Form, win: Window) -> None:
        self.misc_toggle(f, "auto_time", "Automatic Date & Time", True)
        auto = bool(self.app.sys("datetime.auto_timezone"))
        f.toggle(
            "datetime.auto_tz",
            "Automatic Time Zone",
            auto,
            lambda v: self.app.put("datetime.auto_timezone", v),
        )
        zone = self.app.sys("datetime.timezone", "")
        city, country, _ = ZONES.get(zone, (zone, "", ""))
        f.nav(
            "datetime.timezone",
            "Time Zone",
            lambda: self.timezone_dialog(win),
            f"{city}, {country}",
            enabled=not auto,
        )
        f.dropdown(
            "datetime.format",
            "Time Format",
            ["24-hour", "AM/PM"],
            "24-hour" if self.app.sys("datetime.format_24h") else "AM/PM",
            lambda v: self.app.put("datetime.format_24h", v == "24-hour"),
            width=160,
        )

    def timezone_dialog(self, win: Window) -> None:
        def build(f: Form, dlg: Window, v: dict[str, Any]) -> None:
            def chosen(zone: str) -> None:
                self.app.put("datetime.timezone", zone)
                dialogs.close_dialog(dlg)

            rows = [
                Row(z, [f"{c}, {co}", z])
                for z, (c, co, _) in sorted(ZONES.items(), key=lambda kv: kv[1][0])
            ]
            f.listview(
                "tz.list",
                rows,
                7,
                columns=[("City", 240), ("Time zone", 200)],
                selected=self.app.sys("datetime.timezone"),
                on_select=chosen,
            )

        self.dialog(
            win, "Select Time Zone", (520, 330), build, None, {}, ok_label="Close", cancel=False
        )

    def _p_macos_language_region(self, f: Form, win: Window) -> None:
        f.heading("Preferred Languages")
        by_label = {labels[0]: key for key, labels in LANGUAGES.items()}
        pref = self.app.sys("language.preferred", "English")
        f.dropdown(
            "language.preferred",
            "Primary language",
            list(by_label),
            LANGUAGES.get(pref, (pref,))[0],
            lambda lab: self.app.put("language.preferred", by_label[lab]),
            width=220,
        )
        f.caption("Apps and websites use the first language in this list that they support.")
        f.dropdown(
            "language.region",
            "Region",
            sorted(REGIONS),
            self.app.sys("language.region"),
            lambda v: self.app.put("language.region", v),
            width=220,
        )
        self.misc_dropdown(
            f, "calendar", "Calendar", ["Gregorian", "Buddhist", "Japanese"], width=220
        )
        self.misc_dropdown(
            f, "temperature", "Temperature", ["Fahrenheit (°F)", "Celsius (°C)"], width=220
        )
        self.misc_dropdown(
            f, "measurement", "Measurement system", ["US", "Metric", "UK"], width=220
        )
        self.misc_dropdown(
            f, "first_day", "First day of week", ["Sunday", "Monday", "Saturday"], width=220
        )
        self.misc_dropdown(
            f,
            "date_format",
            "Date format",
            ["1/4/27", "01/04/2027", "2027-01-04", "04.01.27"],
            width=220,
        )

    def _p_linux_region_language(self, f: Form, win: Window) -> None:
        f.caption(
            "The language is used for interface text; formats are used for numbers, dates and currencies."
        )
        f.heading("Your Account")
        pref = self.app.sys("language.preferred", "English")
        region = self.app.sys("language.region", "")
        f.nav(
            "language.language",
            "Language",
            lambda: self.language_dialog(win),
            LANGUAGES.get(pref, (pref, pref))[1],
        )
        f.nav("language.formats", "Formats", lambda: self.formats_dialog(win), region)
        f.heading("Login Screen")
        f.caption("English (United States), United States")

    def choose_dialog(
        self,
        win: Window,
        title: str,
        list_id: str,
        rows: list[Row],
        current: str,
        on_choose: Callable[[str], None],
    ) -> None:
        def build(f: Form, dlg: Window, v: dict[str, Any]) -> None:
            f.listview(
                list_id,
                rows,
                7,
                selected=v.get("sel", current),
                on_select=lambda k: v.__setitem__("sel", k),
            )

        def ok(v: dict[str, Any]) -> None:
            on_choose(v.get("sel", current))

        self.dialog(win, title, (460, 320), build, ok, {}, ok_label="Select")

    def language_dialog(self, win: Window) -> None:
        rows = [Row(k, [labels[1]]) for k, labels in LANGUAGES.items()]
        self.choose_dialog(
            win,
            "Language",
            "lang.list",
            rows,
            self.app.sys("language.preferred"),
            lambda k: self.app.put("language.preferred", k),
        )

    def formats_dialog(self, win: Window) -> None:
        rows = [Row(k, [k]) for k in sorted(REGIONS)]
        self.choose_dialog(
            win,
            "Formats",
            "formats.list",
            rows,
            self.app.sys("language.region"),
            lambda k: self.app.put("language.region", k),
        )

    def _p_windows_language_region(self, f: Form, win: Window) -> None:
        by_label = {labels[1]: key for key, labels in LANGUAGES.items()}
        pref = self.app.sys("language.preferred", "English")
        f.dropdown(
            "language.display",
            "Windows display language",
            list(by_label),
            LANGUAGES.get(pref, (pref, pref))[1],
            lambda lab: self.app.put("language.preferred", by_label[lab]),
            width=240,
        )
        f.heading("Preferred languages")
        f.nav(
            "nav.lang_options",
            "English (United States)",
            lambda: self.app.push(win, "lang_options"),
            "Language options",
        )
        f.heading("Region")
        self.misc_dropdown(f, "country", "Country or region", list(REGIONS), width=240)
        by_format = {lab: country for country, lab in REGIONS.items()}
        region = self.app.sys("language.region", "United States")
        f.dropdown(
            "language.regional_format",
            "Regional format",
            list(by_format),
            REGIONS.get(region, region),
            lambda lab: self.app.put("language.region", by_format[lab]),
            width=240,
        )
        f.nav(
            "nav.formats",
            "Change formats",
            lambda: self.app.push(win, "formats"),
            "Calendar, date and time formats",
        )

    def _p_windows_lang_options(self, f: Form, win: Window) -> None:
        f.heading("Keyboards")
        sel = win.data.get("sel")
        f.listview(
            "kbd.list",
            [Row(s, [s]) for s in self.app.sources()],
            4,
            selected=sel,
            on_select=lambda k: self.app.select(win, k),
        )
        f.buttons(
            [
                (
                    "kbd.remove",
                    "Remove",
                    lambda: self.app.remove_source(sel or ""),
                    bool(sel) and len(self.app.sources()) > 1,
                )
            ]
        )
        f.dropdown(
            "kbd.add",
            "Installed keyboards",
            self.app.layouts_to_add(),
            "Add a keyboard",
            self.app.add_source,
            width=200,
        )
        f.heading("Handwriting")
        self.misc_toggle(f, "handwriting", "Handwriting recognition", True)

    def _p_windows_formats(self, f: Form, win: Window) -> None:
        self.misc_dropdown(
            f, "calendar", "Calendar", ["Gregorian Calendar", "Hijri Calendar"], width=220
        )
        self.misc_dropdown(
            f, "first_day", "First day of week", ["Sunday", "Monday", "Saturday"], width=220
        )
        self.misc_dropdown(
            f,
            "short_date",
            "Short date",
            ["1/4/2027", "01/04/2027", "2027-01-04", "4-Jan-27"],
            width=220,
        )
        self.misc_dropdown(
            f, "long_date", "Long date", ["Monday, January 4, 2027", "January 4, 2027"], width=220
        )
        f.dropdown(
            "formats.short_time",
            "Short time",
            list(SHORT_TIMES),
            self.app.short_time(),
            self.app.set_short_time,
            width=220,
        )
        self.misc_dropdown(f, "long_time", "Long time", LONG_TIMES, width=220)

"""How a person solves each template of ``tasks/templates/system_settings.yaml``: through
the sidebar, the nav rows and the page's own controls, the GUI only.

Near misses: 'skip_commit' stops before the last change or cancels the dialog that
would make it; 'wrong_place' sets the right value on a neighbouring control (the mouse
instead of the touchpad, the alert volume instead of the output volume, another field).
"""

from __future__ import annotations

import contextlib
from collections.abc import Iterator
from typing import Any, ClassVar

from cua_bench.envs.sim.apps.base import AppOracle
from cua_bench.envs.sim.apps.system_settings.app import SystemSettingsApp
from cua_bench.envs.sim.apps.system_settings.data import (
    ACCENTS,
    LANGUAGES,
    NATURAL_WIN,
    REGION_LANGUAGE,
    SCREEN_OFF,
    ZONES,
)
from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.oracle import OracleError
from cua_bench.envs.sim.widgets import (
    Checkbox,
    Dropdown,
    Slider,
    Tabs,
)
from cua_bench.envs.sim.window import Window
from cua_bench.schema import Action


class SystemSettingsOracle(AppOracle[SystemSettingsApp]):
    near_misses: ClassVar[tuple[str, ...]] = ("skip_commit", "wrong_place")

    # -- moving around

    def _window(self) -> Iterator[Action]:
        d = self.d
        # If the Dock click raises the window with a dialog in front, open_app complains:
        # the loop below deals with the dialog.
        with contextlib.suppress(OracleError):
            yield from d.open_app(self.app.app_id)
        win = next(iter(reversed(self.app.main_windows())), None)
        if win is None:
            raise OracleError("System Settings did not open")
        for _ in range(3):  # a sheet left open (by an earlier plan): cancel it
            top = self.app.desktop.focused_window
            if top is not win and (top is None or top.modal_for is not win):
                yield from d.focus(win)
            if self.app.desktop.dialog_of(win) is None:
                return win
            yield d.keys("escape")
        raise OracleError("a dialog of System Settings does not close")

    def _accept(self, dlg: Window) -> Iterator[Action]:
        """Click OK and check the dialog took it (a stray click may have moved the typing)."""
        d = self.d
        yield d.click(dlg, "form.ok")
        if not dlg.closed:
            raise OracleError(f"the {dlg.title or 'dialog'} was not accepted")

    def _goto(self, *path: str) -> Iterator[Action]:
        """Open the page at ``path`` the way a person would: sidebar, then nav rows."""
        d = self.d
        win = yield from self._window()
        if win.data.get("search"):
            yield from d.set_field(win, "search", "")
        cur = self.app.page(win)
        k = 0
        while k < min(len(cur), len(path)) and cur[k] == path[k]:
            k += 1
        if k == 0:
            yield from d.select_row(win, "sidebar", path[0])
            k = 1
        while len(self.app.page(win)) > k:
            yield d.click(win, "page.back")
        for key in path[k:]:
            kind, _, arg = key.partition(":")
            if arg:
                yield from d.select_row(
                    win, {"app": "notif.apps", "focus": "focus.list"}[kind], arg
                )
            else:
                yield d.click(win, f"nav.{key}")
        if self.app.page(win) != tuple(path):
            raise OracleError(f"could not reach {path}; at {self.app.page(win)}")
        return win

    def _toggle(self, win: Window, id: str, want: bool) -> Iterator[Action]:
        d = self.d
        w = win.widget(id)
        if not isinstance(w, Checkbox):
            raise OracleError(f"no switch {id!r}")
        if bool(w.checked) != bool(want):
            yield d.click(win, id)

    def _choose(self, win: Window, id: str, option: str) -> Iterator[Action]:
        d = self.d
        w = win.widget(id)
        if not isinstance(w, Dropdown):
            raise OracleError(f"no dropdown {id!r}")
        if w.value != option:
            yield from d.choose(win, id, option)

    def _slide(self, win: Window, id: str, value: float) -> Iterator[Action]:
        """Click the slider's track where ``value`` lies."""
        d = self.d
        s = win.widget(id)
        if not isinstance(s, Slider):
            raise OracleError(f"no slider {id!r}")
        track_x, track_w = s.rect.x + 8, s.rect.w - 16
        x = track_x + round((value - s.minimum) / (s.maximum - s.minimum) * track_w)
        yield d.click_at(*d.visible_point(win, Rect(x, s.rect.y, 1, s.rect.h), id))

    def _tab(self, win: Window, id: str, label: str) -> Iterator[Action]:
        d = self.d
        tabs = win.widget(id)
        if not isinstance(tabs, Tabs):
            raise OracleError(f"no tabs {id!r}")
        if tabs.selected != label:
            yield d.click_at(*d.visible_point(win, dict(tabs.tab_rects())[label], id))

    def _set_time(self, win: Window, prefix: str, value: str) -> Iterator[Action]:
        hour, minute = (int(x) for x in value.split(":"))
        if self.app.sys("datetime.format_24h"):
            yield from self._choose(win, f"{prefix}.hour", f"{hour:02d}")
        else:
            yield from self._choose(win, f"{prefix}.ampm", "AM" if hour < 12 else "PM")
            yield from self._choose(win, f"{prefix}.hour", str(hour % 12 or 12))
        yield from self._choose(win, f"{prefix}.minute", f"{minute:02d}")

    def _pick_file(self, win: Window, folder: str, name: str, cancel: bool) -> Iterator[Action]:
        d = self.d
        dlg = d.dialog(win)
        if dlg.data.get("folder") != folder:
            yield from d.choose(dlg, "open.folder", folder)
        if cancel:
            yield from d.select_row(dlg, "open.files", name)
            yield d.click(dlg, "open.cancel")
        else:
            yield from d.select_row(dlg, "open.files", name, kind="double_click")

    # -- one solver per template of tasks/templates/system_settings.yaml

    def solve_appearance_mode(self, p: dict[str, Any]) -> Iterator[Action]:
        d = self.d
        skip, wrong = self.skip_commit, self.wrong_place
        want = p["mode"]["value"]
        if self.app.theme_name == "windows":
            win = yield from self._goto("personalization", "colors")
            if skip:
                return
            if wrong:  # Custom mode with only the app mode changed
                yield from self._choose(win, "colors.mode", "Custom")
                yield from self._choose(win, "colors.app_mode", want.title())
                return
            yield from self._choose(win, "colors.mode", want.title())
            return
        win = yield from self._goto("appearance")
        if skip or (wrong and self.app.theme_name == "linux"):
            return
        yield d.click(win, "appearance.auto" if wrong else f"appearance.{want}")

    def solve_accent_color(self, p: dict[str, Any]) -> Iterator[Action]:
        d = self.d
        skip, wrong = self.skip_commit, self.wrong_place
        color = p["color"]
        if self.app.theme_name == "windows":
            win = yield from self._goto("personalization", "colors")
            yield from self._choose(win, "colors.accent_mode", "Manual")
            if skip or wrong:
                return
        else:
            win = yield from self._goto("appearance")
            if skip:
                return
            if wrong:  # macOS: the highlight colour, a neighbouring setting
                if self.app.theme_name == "macos":
                    yield from self._choose(win, "misc.highlight", ACCENTS[color][0])
                return
        yield d.click(win, f"accent.{color}")

    def solve_night_light_schedule(self, p: dict[str, Any]) -> Iterator[Action]:
        d = self.d
        skip, wrong = self.skip_commit, self.wrong_place
        start, end = p["start"]["h24"], p["end"]["h24"]
        if wrong:  # the two times in each other's fields
            start, end = end, start
        look = self.app.theme_name
        if look == "macos":
            win = yield from self._goto("displays")
            yield d.click(win, "displays.night_shift")
            dlg = d.dialog(win)
            yield from self._choose(dlg, "night.schedule", "Custom")
            yield from self._set_time(dlg, "night.from", start)
            yield from self._set_time(dlg, "night.to", end)
            yield d.click(dlg, "form.cancel" if skip else "form.ok")
            return
        if look == "windows":
            win = yield from self._goto("system", "display", "night_light")
            yield from self._toggle(win, "night.schedule_on", True)
            if skip:
                return
            yield d.click(win, "night.set_hours")
        else:
            win = yield from self._goto("displays", "night_light")
            yield from self._toggle(win, "night.enabled", True)
            if skip:
                return
            yield from self._choose(win, "night.schedule", "Manual Schedule")
        yield from self._set_time(win, "night.from", start)
        yield from self._set_time(win, "night.to", end)

    def solve_wallpaper_from_pictures(self, p: dict[str, Any]) -> Iterator[Action]:
        d = self.d
        skip, wrong = self.skip_commit, self.wrong_place
        look = self.app.theme_name
        if look == "macos":
            win = yield from self._goto("wallpaper")
            button = "wallpaper.add_photo"
        elif look == "windows":
            win = yield from self._goto("personalization", "background")
            yield from self._choose(win, "misc.bg_kind", "Picture")
            button = "wallpaper.browse"
        else:
            win = yield from self._goto("appearance")
            button = "wallpaper.add_picture"
        yield d.click(win, button)
        yield from self._pick_file(win, "Pictures", p["img"], cancel=skip or wrong)

    def solve_wifi_join_network(self, p: dict[str, Any]) -> Iterator[Action]:
        d = self.d
        skip, wrong = self.skip_commit, self.wrong_place
        look = self.app.theme_name
        win = yield from (
            self._goto("network", "wifi") if look == "windows" else self._goto("wifi")
        )
        yield from self._toggle(win, "wifi.enabled", True)
        if look == "windows":
            yield d.click(win, "nav.available")
        yield from d.select_row(win, "wifi.networks", p["net"])
        if look != "linux":
            yield d.click(win, "wifi.connect")
        dlg = d.dialog(win)
        yield from d.set_field(dlg, "wifi.password", p["pw"])
        if skip or wrong:
            yield d.click(dlg, "form.cancel")
        else:
            yield from self._accept(dlg)

    def solve_bluetooth_connect_device(self, p: dict[str, Any]) -> Iterator[Action]:
        d = self.d
        skip, wrong = self.skip_commit, self.wrong_place
        look = self.app.theme_name
        win = yield from self._goto("bluetooth_devices" if look == "windows" else "bluetooth")
        yield from self._toggle(win, "bt.enabled", True)
        name = p["dev"]
        if wrong:  # another paired device, if there is one
            others = [
                x["name"]
                for x in self.app.sys("bluetooth.devices", [])
                if x.get("paired") and not x.get("connected") and x["name"] != name
            ]
            if not others:
                return
            name = others[0]
        if skip:
            return
        yield from d.select_row(win, "bt.devices", name)
        if look == "linux":
            dlg = d.dialog(win)
            yield from self._toggle(dlg, "bt.connection", True)
            yield d.keys("escape")
        elif not (self.app.device(name) or {}).get("connected"):
            yield d.click(win, "bt.connect")

    def solve_output_volume(self, p: dict[str, Any]) -> Iterator[Action]:
        d = self.d
        skip, wrong = self.skip_commit, self.wrong_place
        level = p["level"]
        look = self.app.theme_name
        if look == "windows" and wrong:  # System sounds in the mixer instead
            win = yield from self._goto("system", "sound", "volume_mixer")
            yield from self._slide(win, "mixer.system_sounds", level)
            return
        win = yield from self._goto("system", "sound") if look == "windows" else self._goto("sound")
        if skip:
            return
        if not wrong:
            yield from self._slide(win, "sound.output", level)
        elif look == "macos":
            yield from self._slide(win, "sound.alert", level)
        else:
            yield d.click(win, "nav.volume_levels")
            dlg = d.dialog(win)
            yield from self._slide(dlg, "levels.system", level)
            yield d.keys("escape")

    def solve_alert_volume(self, p: dict[str, Any]) -> Iterator[Action]:
        d = self.d
        skip, wrong = self.skip_commit, self.wrong_place
        level = p["level"]
        look = self.app.theme_name
        if look == "macos":
            win = yield from self._goto("sound")
            if not skip:
                yield from self._slide(win, "sound.output" if wrong else "sound.alert", level)
        elif look == "windows":
            win = yield from self._goto("system", "sound", "volume_mixer")
            if not skip:
                yield from self._slide(
                    win, "mixer.master" if wrong else "mixer.system_sounds", level
                )
        else:
            win = yield from self._goto("sound")
            if wrong:  # the output volume on the page itself
                yield from self._slide(win, "sound.output", level)
                return
            yield d.click(win, "nav.volume_levels")
            dlg = d.dialog(win)
            if not skip:
                yield from self._slide(dlg, "levels.system", level)
            yield d.keys("escape")

    def solve_do_not_disturb(self, p: dict[str, Any]) -> Iterator[Action]:
        d = self.d
        skip, wrong = self.skip_commit, self.wrong_place
        want = p["want"]["value"]
        look = self.app.theme_name
        if look == "macos":
            win = yield from self._goto("focus", "focus:Sleep" if wrong else "focus:Do Not Disturb")
            if not skip:
                yield from self._toggle(win, "focus.toggle", want)
            return
        win = (
            yield from self._goto("system", "notifications")
            if look == "windows"
            else self._goto("notifications")
        )
        if skip:
            return
        if wrong:  # the neighbouring switch: all notifications / lock-screen notifications
            yield d.click(
                win,
                "misc.notifications_on" if look == "windows" else "misc.lock_screen_notifications",
            )
            return
        yield from self._toggle(win, "notif.dnd", want)

    def solve_app_notifications_off(self, p: dict[str, Any]) -> Iterator[Action]:
        d = self.d
        skip, wrong = self.skip_commit, self.wrong_place
        name = p["napp"]
        look = self.app.theme_name
        if look == "macos":
            if wrong:  # silence everything with Do Not Disturb instead
                win = yield from self._goto("focus", "focus:Do Not Disturb")
                yield from self._toggle(win, "focus.toggle", True)
                return
            win = yield from self._goto("notifications", f"app:{name}")
            if not skip:
                yield from self._toggle(win, "notifapp.allow", False)
            return
        win = (
            yield from self._goto("system", "notifications")
            if look == "windows"
            else self._goto("notifications")
        )
        if wrong:
            yield from self._toggle(win, "notif.dnd", True)
            return
        if look == "windows":
            if not skip:
                yield from self._toggle(win, f"notif.app.{name}", False)
            return
        yield from d.select_row(win, "notif.apps", name)
        dlg = d.dialog(win)
        if not skip:
            yield from self._toggle(dlg, "notifapp.allow", False)
        yield d.keys("escape")

    def solve_screen_off_after(self, p: dict[str, Any]) -> Iterator[Action]:
        skip, wrong = self.skip_commit, self.wrong_place
        look = self.app.theme_name
        label = dict(SCREEN_OFF[look])[p["minutes"]["n"]]
        if look == "macos":
            win = yield from self._goto("lock_screen")
            target = "lock.display_battery" if wrong else "lock.display_power"
        elif look == "windows":
            win = yield from self._goto("system", "power")
            target = "power.screen_battery" if wrong else "power.screen_plugged"
        else:
            win = yield from self._goto("power")
            target = "power.screen_blank"
            skip = skip or wrong
        if not skip:
            yield from self._choose(win, target, label)

    def solve_add_input_source(self, p: dict[str, Any]) -> Iterator[Action]:
        d = self.d
        skip, wrong = self.skip_commit, self.wrong_place
        layout, base = p["layout"], p["base"]
        look = self.app.theme_name
        if look == "windows":
            win = yield from self._goto("time_language", "language_region", "lang_options")
            if skip:
                yield d.click(win, "kbd.add")
                yield d.keys("escape")
                return
            yield from d.choose(win, "kbd.add", layout)
            if wrong:  # the new layout in place of the old one
                yield from d.select_row(win, "kbd.list", base)
                yield d.click(win, "kbd.remove")
            return
        if look == "macos":
            win = yield from self._goto("keyboard")
            yield d.click(win, "keyboard.edit_sources")
            host = d.dialog(win)
        else:
            host = yield from self._goto("keyboard")
        yield d.click(host, "sources.add")
        add = d.dialog(host)
        yield from d.select_row(add, "add.list", layout)
        yield d.click(add, "form.cancel" if skip else "form.ok")
        if wrong and not skip:
            yield from d.select_row(host, "sources.list", base)
            yield d.click(host, "sources.remove")
        if look == "macos":
            yield d.click(host, "form.ok")

    def solve_touchpad_natural_scrolling(self, p: dict[str, Any]) -> Iterator[Action]:
        skip, wrong = self.skip_commit, self.wrong_place
        want = p["want"]["value"]
        look = self.app.theme_name
        if look == "macos":
            if wrong:  # the mouse's switch of the same name
                win = yield from self._goto("mouse")
                yield from self._toggle(win, "mouse.natural", want)
                return
            win = yield from self._goto("trackpad")
            yield from self._tab(win, "trackpad.tabs", "Scroll & Zoom")
            if not skip:
                yield from self._toggle(win, "trackpad.natural", want)
        elif look == "windows":
            win = yield from self._goto("bluetooth_devices", "mouse" if wrong else "touchpad")
            if not skip:
                yield from self._choose(
                    win, "mouse.direction" if wrong else "touchpad.direction", NATURAL_WIN[want]
                )
        else:
            win = yield from self._goto("mouse_touchpad")
            yield from self._tab(win, "mt.tabs", "Mouse" if wrong else "Touchpad")
            if not skip:
                yield from self._toggle(win, "mouse.natural" if wrong else "touchpad.natural", want)

    def solve_timezone_manual(self, p: dict[str, Any]) -> Iterator[Action]:
        d = self.d
        skip, wrong = self.skip_commit, self.wrong_place
        zone = p["tz"]["zone"]
        city, country, win_label = ZONES[zone]
        look = self.app.theme_name
        path = {
            "macos": ("general", "datetime"),
            "windows": ("time_language", "datetime"),
            "linux": ("system", "datetime"),
        }[look]
        win = yield from self._goto(*path)
        yield from self._toggle(win, "datetime.auto_tz", False)
        if skip or wrong:
            return
        if look == "macos":
            yield from self._choose(win, "datetime.city", f"{city} - {country}")
        elif look == "windows":
            yield from self._choose(win, "datetime.timezone", win_label)
        else:
            yield d.click(win, "datetime.timezone")
            yield from d.select_row(d.dialog(win), "tz.list", zone)

    def solve_clock_format(self, p: dict[str, Any]) -> Iterator[Action]:
        skip, wrong = self.skip_commit, self.wrong_place
        want = p["want"]["value"]
        look = self.app.theme_name
        if look == "macos":
            win = yield from self._goto("general", "datetime")
            if not skip:  # wrong: the Lock Screen's own 24-hour switch
                yield from self._toggle(win, "misc.lock_24h" if wrong else "datetime.24h", want)
        elif look == "windows":
            win = yield from self._goto("time_language", "language_region", "formats")
            if skip:
                return
            if wrong:  # the long time format instead of the short one
                yield from self._choose(win, "misc.long_time", "09:41:07" if want else "9:41:07 AM")
            else:
                yield from self._choose(win, "formats.short_time", "09:41" if want else "9:41 AM")
        else:
            win = yield from self._goto("system", "datetime")
            if not (skip or wrong):
                yield from self._choose(win, "datetime.format", "24-hour" if want else "AM/PM")

    def solve_region_formats(self, p: dict[str, Any]) -> Iterator[Action]:
        d = self.d
        skip, wrong = self.skip_commit, self.wrong_place
        region, win_label = p["region"]["name"], p["region"]["win"]
        language = REGION_LANGUAGE[region]  # wrong: the language of that region instead
        look = self.app.theme_name
        if look == "macos":
            win = yield from self._goto("general", "language_region")
            if not skip:
                if wrong:
                    yield from self._choose(win, "language.preferred", LANGUAGES[language][0])
                else:
                    yield from self._choose(win, "language.region", region)
        elif look == "windows":
            win = yield from self._goto("time_language", "language_region")
            if not skip:  # wrong: "Country or region" instead of "Regional format"
                if wrong:
                    yield from self._choose(win, "misc.country", region)
                else:
                    yield from self._choose(win, "language.regional_format", win_label)
        else:
            win = yield from self._goto("system", "region_language")
            yield d.click(win, "language.language" if wrong else "language.formats")
            dlg = d.dialog(win)
            yield from d.select_row(
                dlg, "lang.list" if wrong else "formats.list", language if wrong else region
            )
            yield d.click(dlg, "form.cancel" if skip else "form.ok")

    def solve_add_user(self, p: dict[str, Any]) -> Iterator[Action]:
        d = self.d
        skip, wrong = self.skip_commit, self.wrong_place
        full, username, pw = p["person"]["name"], p["username"], p["pw"]
        admin = p["acct"]["value"] == "administrator"
        look = self.app.theme_name
        if look == "windows":
            win = yield from self._goto("accounts", "other_users")
            if any(u.get("username") == username for u in self.app.users()) and not (skip or wrong):
                yield from self._make_admin(win, username, admin)  # made by an earlier plan
                return
            yield d.click(win, "users.add")
            dlg = d.dialog(win)
            yield d.click(dlg, "msa.no_info")
            yield d.click(dlg, "msa.local")
            yield from d.set_field(dlg, "user.username", username)
        else:
            win = (
                yield from self._goto("users") if look == "macos" else self._goto("system", "users")
            )
            yield d.click(win, "users.add")
            dlg = d.dialog(win)
            if look == "macos":
                yield from self._choose(dlg, "user.type", "Administrator" if admin else "Standard")
            yield from d.set_field(dlg, "user.full_name", full)
            yield from d.set_field(dlg, "user.username", username)
            if look == "linux":
                yield from self._toggle(dlg, "user.admin", admin)
        yield from d.set_field(dlg, "user.password", pw)
        yield from d.set_field(dlg, "user.verify", pw)
        if skip or wrong:
            yield d.click(dlg, "form.cancel")
            return
        yield from self._accept(dlg)
        if look == "windows":
            yield from self._make_admin(win, username, admin)

    def _make_admin(self, win: Window, username: str, admin: bool) -> Iterator[Action]:
        """Windows creates local accounts as standard users: change the type after."""
        d = self.d
        user = next((u for u in self.app.users() if u.get("username") == username), {})
        if not admin or user.get("account_type") == "administrator":
            return
        yield from d.select_row(win, "users.list", username)
        yield d.click(win, "users.change_type")
        dlg = d.dialog(win)
        yield from self._choose(dlg, "acct.type", "Administrator")
        yield from self._accept(dlg)

    def solve_location_services(self, p: dict[str, Any]) -> Iterator[Action]:
        d = self.d
        skip, wrong = self.skip_commit, self.wrong_place
        want = p["want"]["value"]
        look = self.app.theme_name
        win = yield from self._goto("privacy", "location")
        if skip or (wrong and look == "linux"):
            return
        if wrong:  # an app's switch / the apps' switch under the main one
            yield d.click(win, "location.app.maps" if look == "macos" else "location.apps_access")
            return
        yield from self._toggle(win, "location.enabled", want)

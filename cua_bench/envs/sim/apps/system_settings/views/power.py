"""System Settings pages: power and the lock screen (screen-off and sleep delays)."""

from __future__ import annotations

from cua_bench.envs.sim.apps.system_settings.views.kit import PageKit
from cua_bench.envs.sim.apps.system_settings.widgets import Form
from cua_bench.envs.sim.window import Window


class PowerPages(PageKit):
    """The power and lock screen pages."""

    # ------------------------------------------------------------ pages: power, lock screen

    def misc_minutes(self, f: Form, key: str, id: str, label: str, default: int) -> None:
        self.minutes_dropdown(
            f, id, label, self.app.misc(key, default), lambda n: self.app.set_misc(key, n)
        )

    def screen_off(self, f: Form, id: str, label: str) -> None:
        self.minutes_dropdown(
            f,
            id,
            label,
            int(self.app.sys("power.screen_off_minutes", 10)),
            lambda n: self.app.put("power.screen_off_minutes", n),
        )

    def _p_macos_lock_screen(self, f: Form, win: Window) -> None:
        self.misc_minutes(
            f,
            "screen_saver_after",
            "misc.screen_saver_after",
            "Start Screen Saver when inactive",
            20,
        )
        self.misc_minutes(
            f,
            "display_battery",
            "lock.display_battery",
            "Turn display off on battery when inactive",
            2,
        )
        self.screen_off(f, "lock.display_power", "Turn display off on power adapter when inactive")
        f.dropdown(
            "misc.require_password",
            "Require password after screen saver begins or display is turned off",
            ["Immediately", "After 5 seconds", "After 1 minute", "After 5 minutes", "After 1 hour"],
            self.app.misc("require_password", "Immediately"),
            lambda v: self.app.set_misc("require_password", v),
            width=170,
        )
        self.misc_dropdown(
            f,
            "large_clock",
            "Show large clock",
            ["On Screen Saver and Lock Screen", "On Lock Screen", "Never"],
            width=280,
        )
        self.misc_toggle(f, "show_user", "Show user name and photo", True)

    def _p_windows_power(self, f: Form, win: Window) -> None:
        self.misc_dropdown(
            f,
            "power_mode",
            "Power mode",
            ["Balanced", "Best power efficiency", "Best performance"],
            width=220,
        )
        f.heading("Screen and sleep")
        self.misc_minutes(
            f,
            "screen_battery",
            "power.screen_battery",
            "On battery power, turn off my screen after",
            5,
        )
        self.screen_off(f, "power.screen_plugged", "When plugged in, turn off my screen after")
        self.misc_minutes(
            f,
            "sleep_battery",
            "power.sleep_battery",
            "On battery power, put my device to sleep after",
            15,
        )
        self.misc_minutes(
            f,
            "sleep_plugged",
            "power.sleep_plugged",
            "When plugged in, put my device to sleep after",
            30,
        )
        f.heading("Battery")
        self.misc_toggle(f, "battery_saver", "Battery saver")

    def _p_linux_power(self, f: Form, win: Window) -> None:
        self.misc_dropdown(
            f, "power_mode", "Power Mode", ["Balanced", "Performance", "Power Saver"], width=200
        )
        f.heading("Power Saving Options")
        self.misc_toggle(f, "dim_screen", "Dim Screen", True)
        self.screen_off(f, "power.screen_blank", "Screen Blank")
        self.misc_toggle(f, "auto_power_saver", "Automatic Power Saver", True)
        self.misc_dropdown(
            f,
            "auto_suspend",
            "Automatic Suspend",
            ["Off", "15 minutes", "20 minutes", "30 minutes", "1 hour"],
            width=190,
        )
        f.heading("General")
        self.misc_toggle(f, "battery_percentage", "Show Battery Percentage")

"""System Settings pages: sound (output devices, volumes, the Windows volume mixer and
GNOME's Volume Levels), notifications (per app) and macOS Focus."""

from __future__ import annotations

from typing import Any

from cua_bench.envs.sim.apps.system_settings.data import FOCUSES, slug
from cua_bench.envs.sim.apps.system_settings.views.kit import PageKit
from cua_bench.envs.sim.apps.system_settings.widgets import Form
from cua_bench.envs.sim.widgets import Row, Tabs
from cua_bench.envs.sim.window import Window


class SoundPages(PageKit):
    """The sound, notification and focus pages and their dialogs."""

    # ------------------------------------------------------------ pages: sound

    def output_rows(self) -> list[Row]:
        outs = self.app.outputs()
        if outs:
            return [Row(d["name"], [d["name"]]) for d in outs]
        builtin = {
            "macos": "MacBook Pro Speakers",
            "windows": "Speakers (Realtek(R) Audio)",
            "linux": "Speakers – Built-in Audio",
        }[self.app.theme_name]
        return [Row(builtin, [builtin])]

    def output_list(self, f: Form, n: int) -> None:
        rows = self.output_rows()
        f.listview(
            "sound.outputs",
            rows,
            n,
            selected=self.app.sys("sound.output_device") or rows[0].key,
            on_select=self.app.set_output_device,
        )

    def _p_macos_sound(self, f: Form, win: Window) -> None:
        f.heading("Sound Effects")
        self.misc_dropdown(
            f,
            "alert_sound",
            "Alert sound",
            ["Boop", "Breeze", "Bubble", "Crystal", "Funky", "Jump", "Pebble", "Sonar", "Tink"],
        )
        f.slider(
            "sound.alert",
            "Alert volume",
            self.app.sys("sound.alert_volume", 75),
            lambda v: self.app.put("sound.alert_volume", v),
        )
        self.misc_toggle(f, "startup_sound", "Play sound on startup", True)
        self.misc_toggle(f, "ui_sounds", "Play user interface sound effects", True)
        f.heading("Output & Input")
        tab = win.data.get("tab", "Output")
        f.add(
            Tabs(
                "sound.tabs",
                f.take(28),
                ["Output", "Input"],
                tab,
                lambda t: self.app.set_tab(win, t),
            )
        )
        if tab == "Output":
            self.output_list(f, 2)
        else:
            f.listview("sound.inputs", [Row("mic", ["MacBook Pro Microphone"])], 1)
            self.misc_slider(f, "input_volume", "Input volume", 70)
        f.slider(
            "sound.output",
            "Output volume",
            self.app.sys("sound.output_volume", 50),
            self.app.set_output_volume,
        )
        f.toggle(
            "sound.mute",
            "Mute",
            bool(self.app.sys("sound.output_muted")),
            self.app.set_output_muted,
        )

    def _p_windows_sound(self, f: Form, win: Window) -> None:
        f.heading("Output")
        f.caption("Choose where to play sound")
        self.output_list(f, 2)
        f.slider(
            "sound.output",
            "Volume",
            self.app.sys("sound.output_volume", 50),
            self.app.set_output_volume,
            show_value=True,
        )
        f.toggle(
            "sound.mute",
            "Mute",
            bool(self.app.sys("sound.output_muted")),
            self.app.set_output_muted,
        )
        f.heading("Input")
        f.slider(
            "misc.input_volume",
            "Volume",
            self.app.misc("input_volume", 70),
            lambda v: self.app.set_misc("input_volume", v),
            show_value=True,
        )
        f.heading("Advanced")
        f.nav(
            "nav.volume_mixer",
            "Volume mixer",
            lambda: self.app.push(win, "volume_mixer"),
            "App volume mix",
        )

    def _p_windows_volume_mixer(self, f: Form, win: Window) -> None:
        f.heading("System")
        f.slider(
            "mixer.master",
            "Volume",
            self.app.sys("sound.output_volume", 50),
            self.app.set_output_volume,
            show_value=True,
        )
        f.heading("Apps")
        f.slider(
            "mixer.system_sounds",
            "System sounds",
            self.app.sys("sound.alert_volume", 75),
            lambda v: self.app.put("sound.alert_volume", v),
            show_value=True,
        )
        for app in ("Spotify", "Microsoft Teams", "Google Chrome"):
            key = f"mixer.{slug(app)}"
            f.slider(
                f"misc.{key}",
                app,
                self.app.misc(key, 100),
                lambda v, k=key: self.app.set_misc(k, v),
                show_value=True,
            )

    def _p_linux_sound(self, f: Form, win: Window) -> None:
        f.heading("Output")
        rows = self.output_rows()
        f.dropdown(
            "sound.output_device",
            "Output Device",
            [r.key for r in rows],
            self.app.sys("sound.output_device") or rows[0].key,
            self.app.set_output_device,
            width=300,
        )
        f.slider(
            "sound.output",
            "Output Volume",
            self.app.sys("sound.output_volume", 50),
            self.app.set_output_volume,
        )
        self.misc_slider(f, "balance", "Balance", 50)
        f.heading("Input")
        self.misc_dropdown(
            f, "input_device", "Input Device", ["Internal Microphone – Built-in Audio"], width=300
        )
        self.misc_slider(f, "input_volume", "Input Volume", 70)
        f.heading("Sounds")
        f.nav("nav.volume_levels", "Volume Levels", lambda: self.volume_levels(win))
        self.misc_dropdown(
            f,
            "alert_sound",
            "Alert Sound",
            ["Default", "Click", "Hum", "String", "Swing"],
            width=200,
        )

    def volume_levels(self, win: Window) -> None:
        def build(f: Form, dlg: Window, v: dict[str, Any]) -> None:
            f.slider(
                "levels.system",
                "System Sounds",
                self.app.sys("sound.alert_volume", 75),
                lambda x: self.app.put("sound.alert_volume", x),
            )
            for app in ("Firefox", "Rhythmbox"):
                self.misc_slider(f, f"levels.{slug(app)}", app, 100)

        self.dialog(
            win, "Volume Levels", (540, 250), build, None, {}, ok_label="Close", cancel=False
        )

    # ------------------------------------------------------------ pages: notifications, focus

    def _p_macos_notifications(self, f: Form, win: Window) -> None:
        f.heading("Notification Center")
        self.misc_dropdown(
            f, "show_previews", "Show previews", ["When Unlocked", "Always", "Never"], width=200
        )
        self.misc_toggle(f, "notify_sleeping", "Allow notifications when the display is sleeping")
        self.misc_toggle(f, "notify_locked", "Allow notifications when the screen is locked", True)
        f.heading("Application Notifications")
        rows = [
            Row(a["app"], [a["app"], "Badges, Sounds, Banners" if a.get("allowed") else "Off"])
            for a in self.app.notify_apps()
        ]
        f.listview(
            "notif.apps",
            rows,
            8,
            columns=[("", 300), ("", 220)],
            on_select=lambda k: self.app.push(win, f"app:{k}"),
        )

    def _d_macos_app(self, f: Form, win: Window, name: str) -> None:
        entry = next((a for a in self.app.notify_apps() if a.get("app") == name), {})
        on = bool(entry.get("allowed"))
        f.toggle(
            "notifapp.allow", "Allow notifications", on, lambda v: self.app.set_app_allowed(name, v)
        )
        base = f"app.{slug(name)}"
        f.dropdown(
            "misc.alert_style",
            f"{name} alert style",
            ["None", "Banners", "Alerts"],
            self.app.misc(f"{base}.style", "Banners"),
            lambda v: self.app.set_misc(f"{base}.style", v),
            width=160,
            enabled=on,
        )
        for label in (
            "Show notifications on Lock Screen",
            "Show in Notification Center",
            "Badge application icon",
            "Play sound for notification",
        ):
            key = f"{base}.{slug(label)}"
            f.toggle(
                f"misc.{key}",
                label,
                self.app.misc(key, True),
                lambda v, k=key: self.app.set_misc(k, v),
                enabled=on,
            )

    def _p_windows_notifications(self, f: Form, win: Window) -> None:
        self.misc_toggle(f, "notifications_on", "Notifications", True)
        f.toggle(
            "notif.dnd",
            "Do not disturb",
            bool(self.app.sys("notifications.do_not_disturb")),
            lambda v: self.app.put("notifications.do_not_disturb", v),
        )
        f.heading("Notifications from apps and other senders")
        for a in self.app.notify_apps():
            name = a["app"]
            f.toggle(
                f"notif.app.{name}",
                name,
                bool(a.get("allowed")),
                lambda v, n=name: self.app.set_app_allowed(n, v),
            )

    def _p_linux_notifications(self, f: Form, win: Window) -> None:
        f.toggle(
            "notif.dnd",
            "Do Not Disturb",
            bool(self.app.sys("notifications.do_not_disturb")),
            lambda v: self.app.put("notifications.do_not_disturb", v),
        )
        self.misc_toggle(f, "lock_screen_notifications", "Lock Screen Notifications", True)
        f.heading("App Notifications")
        rows = [
            Row(a["app"], [a["app"], "On" if a.get("allowed") else "Off"])
            for a in self.app.notify_apps()
        ]
        f.listview(
            "notif.apps",
            rows,
            8,
            columns=[("", 380), ("", 120)],
            on_select=lambda k: self.app_dialog(win, k),
        )

    def app_dialog(self, win: Window, name: str) -> None:
        if self.app.desktop.dialog_of(win) is not None:
            return

        def build(f: Form, dlg: Window, v: dict[str, Any]) -> None:
            entry = next((a for a in self.app.notify_apps() if a.get("app") == name), {})
            on = bool(entry.get("allowed"))
            f.toggle(
                "notifapp.allow", "Notifications", on, lambda x: self.app.set_app_allowed(name, x)
            )
            for label in ("Sound Alerts", "Notification Popups", "Show Message Content in Popups"):
                key = f"app.{slug(name)}.{slug(label)}"
                f.toggle(
                    f"misc.{key}",
                    label,
                    self.app.misc(key, True),
                    lambda x, k=key: self.app.set_misc(k, x),
                    enabled=on,
                )

        self.dialog(win, name, (500, 280), build, None, {}, ok_label="Close", cancel=False)

    def _p_macos_focus(self, f: Form, win: Window) -> None:
        f.caption("Focus lets you silence notifications and filter what you see.")
        rows = [Row(n, [n, "On" if self.app.focus_on(n) else ""]) for n in FOCUSES]
        f.listview(
            "focus.list",
            rows,
            5,
            columns=[("", 380), ("", 120)],
            on_select=lambda k: self.app.push(win, f"focus:{k}"),
        )
        self.misc_toggle(f, "focus_share", "Share across devices", True)
        self.misc_dropdown(f, "focus_status", "Focus status", ["On", "Off"], width=120)

    def _d_macos_focus(self, f: Form, win: Window, name: str) -> None:
        f.toggle(
            "focus.toggle", name, self.app.focus_on(name), lambda v: self.app.set_focus(name, v)
        )
        f.heading("Allowed People")
        f.caption("Notifications silenced from everyone but the people you allow.")
        f.heading("Allowed Apps")
        f.caption("Notifications silenced from all apps but the ones you allow.")

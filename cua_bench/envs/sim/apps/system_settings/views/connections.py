"""System Settings pages of the connections: Wi-Fi (the networks in range and the
password dialog that joins one) and Bluetooth (devices, connect, forget)."""

from __future__ import annotations

from typing import Any

from cua_bench.envs.sim import dialogs
from cua_bench.envs.sim.apps.system_settings.views.kit import PageKit
from cua_bench.envs.sim.apps.system_settings.widgets import Form
from cua_bench.envs.sim.widgets import Label, MenuItem, Row
from cua_bench.envs.sim.window import Window


class ConnectionPages(PageKit):
    """The Wi-Fi and Bluetooth pages and their dialogs."""

    # ------------------------------------------------------------ pages: Wi-Fi

    def network_rows(self) -> list[Row]:
        current = self.app.sys("wifi.network")
        rows = []
        for n in self.app.networks():
            secured = str(n.get("security") or "None") not in ("None", "Open")
            status = "Connected" if n["name"] == current else ("Secured" if secured else "Open")
            rows.append(Row(n["name"], [n["name"], status], bold=n["name"] == current))
        return rows

    def _p_wifi(self, f: Form, win: Window) -> None:  # macOS and GNOME
        look = self.app.theme_name
        on = bool(self.app.sys("wifi.enabled"))
        f.toggle("wifi.enabled", "Wi-Fi", on, self.app.set_wifi)
        if not on:
            f.caption("Wi-Fi is turned off. Turn it on to see the networks in range.")
            return
        current = self.app.sys("wifi.network")
        f.caption(f"Connected to “{current}”" if current else "Not connected", id="wifi.current")
        f.heading("Other Networks" if look == "macos" else "Visible Networks")
        sel = win.data.get("sel")

        def chosen(key: str) -> None:
            self.app.select(win, key)
            if look == "linux":  # GNOME connects on a single click
                self.join_dialog(win, key)

        f.listview(
            "wifi.networks",
            self.network_rows(),
            6,
            columns=[("Network", 380), ("", 150)],
            selected=sel,
            on_select=chosen,
            on_activate=lambda k: self.join_dialog(win, k),
        )
        if look == "macos":
            f.buttons(
                [
                    (
                        "wifi.connect",
                        "Connect…",
                        lambda: self.join_dialog(win, sel or ""),
                        bool(sel) and sel != current,
                    )
                ]
            )
        else:
            self.misc_toggle(f, "airplane", "Airplane Mode")

    def _p_windows_network(self, f: Form, win: Window) -> None:
        on = bool(self.app.sys("wifi.enabled"))
        current = self.app.sys("wifi.network")
        f.caption(
            f"Wi-Fi: connected to {current}" if current else "Wi-Fi: not connected",
            id="wifi.current",
        )
        f.toggle("wifi.enabled", "Wi-Fi", on, self.app.set_wifi)
        self.nav_rows(f, win)
        self.misc_toggle(f, "airplane", "Airplane mode")

    def _p_windows_wifi(self, f: Form, win: Window) -> None:
        on = bool(self.app.sys("wifi.enabled"))
        f.toggle("wifi.enabled", "Wi-Fi", on, self.app.set_wifi)
        if on:
            current = self.app.sys("wifi.network")
            f.caption(
                f"{current}: Connected, secured" if current else "Not connected", id="wifi.current"
            )
            f.nav(
                "nav.available", "Show available networks", lambda: self.app.push(win, "available")
            )
        self.misc_toggle(f, "random_mac", "Random hardware addresses")
        self.misc_toggle(f, "metered", "Metered connection")

    def _p_windows_available(self, f: Form, win: Window) -> None:
        if not self.app.sys("wifi.enabled"):
            f.caption("Turn on Wi-Fi to see the available networks.")
            return
        sel = win.data.get("sel")
        current = self.app.sys("wifi.network")
        f.listview(
            "wifi.networks",
            self.network_rows(),
            7,
            columns=[("Network", 380), ("", 150)],
            selected=sel,
            on_select=lambda k: self.app.select(win, k),
            on_activate=lambda k: self.join_dialog(win, k),
        )
        f.buttons(
            [
                (
                    "wifi.connect",
                    "Connect",
                    lambda: self.join_dialog(win, sel or ""),
                    bool(sel) and sel != current,
                ),
                (
                    "wifi.disconnect",
                    "Disconnect",
                    lambda: self.app.put("wifi.network", None),
                    bool(sel) and sel == current,
                ),
            ]
        )

    def join_dialog(self, win: Window, name: str) -> None:
        if self.app.desktop.dialog_of(win) is not None or name == self.app.sys("wifi.network"):
            return
        net = next((n for n in self.app.networks() if n.get("name") == name), None)
        if net is None:
            return
        if str(net.get("security") or "None") in ("None", "Open"):
            self.app.join(name, None)
            return
        title, prompt, ok = {
            "macos": ("", f"The Wi-Fi network “{name}” requires a WPA2 password.", "Join"),
            "windows": (f"Connect to {name}", "Enter the network security key", "Next"),
            "linux": (
                "Authentication required",
                f"A password is required to connect to “{name}”.",
                "Connect",
            ),
        }[self.app.theme_name]

        def build(f: Form, dlg: Window, v: dict[str, Any]) -> None:
            f.add(Label("wifi.prompt", f.take(24, 12), prompt, bold=True))
            self.field(
                f,
                "wifi.password",
                "Password:",
                v["password"],
                lambda t: v.__setitem__("password", t),
                password=True,
                submit=lambda: dlg.data["submit"](),
            )

        dlg = self.dialog(
            win,
            title,
            (500, 200),
            build,
            lambda v: self.app.join(name, v["password"]),
            {"password": ""},
            ok_label=ok,
        )
        dlg.focus_id = "wifi.password"

    # ------------------------------------------------------------ pages: Bluetooth

    def device_rows(self, paired: bool | None) -> list[Row]:
        rows = []
        for dev in self.app.sys("bluetooth.devices", []) or []:
            if paired is not None and bool(dev.get("paired")) != paired:
                continue
            status = (
                "Connected"
                if dev.get("connected")
                else ("Not Connected" if dev.get("paired") else "Not Set Up")
            )
            rows.append(Row(dev["name"], [dev["name"], status]))
        return rows

    def bt_context(self, name: str) -> list[MenuItem]:
        dev = self.app.device(name) or {}
        return [
            MenuItem(
                "Connect",
                action=lambda: self.app.connect_device(name, True),
                enabled=not dev.get("connected"),
            ),
            MenuItem(
                "Disconnect",
                action=lambda: self.app.connect_device(name, False),
                enabled=bool(dev.get("connected")),
            ),
            MenuItem("Forget…", action=lambda: self.app.forget_device(name), separator_before=True),
        ]

    def bt_toggle(self, f: Form) -> bool:
        on = bool(self.app.sys("bluetooth.enabled"))
        f.toggle("bt.enabled", "Bluetooth", on, self.app.set_bluetooth)
        if not on:
            f.caption("Bluetooth is off. Turn it on to connect your devices.")
        return on

    def bt_buttons(self, f: Form, win: Window, sel: str | None) -> None:
        dev = self.app.device(sel) if sel else None
        connected = bool(dev and dev.get("connected"))
        f.buttons(
            [
                (
                    "bt.connect",
                    "Disconnect" if connected else "Connect",
                    lambda: self.app.connect_device(sel or "", not connected),
                    dev is not None,
                ),
                (
                    "bt.remove",
                    "Remove device" if self.app.theme_name == "windows" else "Forget…",
                    lambda: self.app.forget_device(sel or ""),
                    dev is not None,
                ),
            ]
        )

    def _p_macos_bluetooth(self, f: Form, win: Window) -> None:
        if not self.bt_toggle(f):
            return
        f.caption(
            "This Mac is discoverable as “Alex's MacBook Pro” while Bluetooth Settings is open."
        )
        f.heading("My Devices")
        sel = win.data.get("sel")
        f.listview(
            "bt.devices",
            self.device_rows(True),
            4,
            columns=[("Device", 380), ("", 150)],
            selected=sel,
            on_select=lambda k: self.app.select(win, k),
            context=self.bt_context,
        )
        self.bt_buttons(f, win, sel)
        f.heading("Nearby Devices")
        f.listview(
            "bt.nearby",
            self.device_rows(False),
            3,
            on_activate=lambda k: self.app.connect_device(k, True),
        )

    def _p_windows_bluetooth_devices(self, f: Form, win: Window) -> None:
        if self.bt_toggle(f):
            sel = win.data.get("sel")
            f.listview(
                "bt.devices",
                self.device_rows(True),
                4,
                columns=[("Device", 380), ("", 150)],
                selected=sel,
                on_select=lambda k: self.app.select(win, k),
                context=self.bt_context,
            )
            self.bt_buttons(f, win, sel)
        self.nav_rows(f, win)

    def _p_linux_bluetooth(self, f: Form, win: Window) -> None:
        if not self.bt_toggle(f):
            return
        f.caption("Visible as “alex-laptop” and available for Bluetooth file transfers.")
        f.heading("Devices")
        f.listview(
            "bt.devices",
            self.device_rows(None),
            6,
            columns=[("Device", 380), ("", 150)],
            on_select=lambda k: self.device_dialog(win, k),
        )

    def device_dialog(self, win: Window, name: str) -> None:
        if self.app.desktop.dialog_of(win) is not None:
            return

        def build(f: Form, dlg: Window, v: dict[str, Any]) -> None:
            dev = self.app.device(name) or {}
            f.toggle(
                "bt.connection",
                "Connection",
                bool(dev.get("connected")),
                lambda on: self.app.connect_device(name, on),
            )
            f.caption(
                f"Paired: {'Yes' if dev.get('paired') else 'No'}    Address: 4C:87:5D:1A:2B:{len(name):02X}"
            )

            def remove() -> None:
                self.app.forget_device(name)
                dialogs.close_dialog(dlg)

            f.buttons([("bt.remove", "Remove Device", remove, bool(dev))])

        self.dialog(win, name, (480, 240), build, None, {}, ok_label="Close", cancel=False)

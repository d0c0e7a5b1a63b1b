"""System Settings / Settings / GNOME Settings (row 17): the system state and what the
controls do to it.

State (``tasks/templates/system_settings.yaml``): the settings live in the desktop's
system state (``desktop.system``, read by checkers as ``system.*``): ``appearance``
(theme, accent_color), ``display`` (night_light and its schedule, from, to),
``desktop.wallpaper``, ``wifi`` (enabled, network, available_networks), ``bluetooth``
(enabled, devices), ``sound`` (output_volume, output_muted, alert_volume),
``notifications`` (do_not_disturb, apps), ``power.screen_off_minutes``,
``keyboard.input_sources``, ``touchpad`` / ``mouse`` (natural_scrolling), ``datetime``
(auto_timezone, timezone, format_24h), ``language`` (region, preferred), ``users`` and
``privacy.location_services``. The app keeps only what no checker reads: the value of
every other control (``misc``: brightness, the battery screen-off delay, the app
mode...), so a similar control in another pane can be changed without touching the
checked path, and ``recent_wallpapers``.

One window: a sidebar of panes named as each OS does and a page. A page is a path of
keys (``("system", "display", "night_light")``); nav rows push a key, the back button
pops one. The pages are drawn by ``views`` from state on every rebuild.
"""

from __future__ import annotations

import random
from typing import Any

from cua_bench.envs.sim import dialogs
from cua_bench.envs.sim.apps.base import App
from cua_bench.envs.sim.apps.system_settings.data import (
    DEFAULT_PAGE,
    LAYOUTS,
    PICTURE_EXTENSIONS,
    SEED_DEVICES,
    SEED_NETWORKS,
    SEED_NOTIFY_APPS,
    SEED_PICTURES,
    SEED_USERS,
    SHORT_TIMES,
    SIDEBAR,
    UK_LAYOUT,
    defaults,
    merge_defaults,
    slug,
)
from cua_bench.envs.sim.apps.system_settings.views import SettingsView
from cua_bench.envs.sim.desktop import Desktop
from cua_bench.envs.sim.widgets import Menu, Widget
from cua_bench.envs.sim.window import Window

SYSTEM_KEYS = tuple(defaults("linux"))  # the system subtrees this app shows


class SystemSettingsApp(App):
    app_id = "system_settings"
    icon_color = (128, 128, 136)
    icon_glyph = "⚙"
    default_size = (940, 660)

    def __init__(self, desktop: Desktop, name: str) -> None:
        super().__init__(desktop, name)
        self.view = SettingsView(self)

    # ------------------------------------------------------------ state

    def initial_state(self) -> dict[str, Any]:
        merge_defaults(self.desktop.system, defaults(self.desktop.theme.name))
        self._seen = ""
        return {"misc": {}, "recent_wallpapers": []}

    def seed(self, rng: random.Random) -> None:
        s = self.desktop.system
        nets = rng.sample(SEED_NETWORKS, k=rng.randint(2, 4))
        s["wifi"]["available_networks"] = [
            {
                "name": n,
                "security": rng.choice(["WPA2 Personal", "WPA3 Personal"]),
                "password": "x" * 12,
            }
            for n in nets
        ]
        s["wifi"]["network"] = nets[0]
        s["bluetooth"]["devices"] = [dict(d) for d in rng.sample(SEED_DEVICES, k=rng.randint(2, 4))]
        s["notifications"]["apps"] = [
            {"app": a, "allowed": rng.random() < 0.8}
            for a in rng.sample(SEED_NOTIFY_APPS, k=rng.randint(3, 5))
        ]
        s["users"] = s["users"][:1] + [dict(u) for u in rng.sample(SEED_USERS, k=rng.randint(0, 2))]
        s["sound"]["output_volume"] = rng.choice([35, 45, 55, 65])
        s["appearance"]["theme"] = rng.choice(["light", "light", "dark"])
        self.state["misc"]["brightness"] = rng.randint(40, 90)
        for name in rng.sample(SEED_PICTURES, k=rng.randint(1, 3)):
            path = f"~/Pictures/{name}"
            if not self.desktop.fs.exists(path):
                self.desktop.fs.write(path, "(JPEG image data)")

    def sys(self, path: str, default: Any = None) -> Any:
        node: Any = self.desktop.system
        for part in path.split("."):
            if not isinstance(node, dict) or part not in node:
                return default
            node = node[part]
        return node

    def put(self, path: str, value: Any) -> None:
        *parents, leaf = path.split(".")
        node = self.desktop.system
        for part in parents:
            node = node.setdefault(part, {})
        node[leaf] = value
        self.touch()

    def misc(self, key: str, default: Any = None) -> Any:
        return self.state.setdefault("misc", {}).get(key, default)

    def set_misc(self, key: str, value: Any) -> None:
        self.state.setdefault("misc", {})[key] = value
        self.touch()

    def sync(self) -> None:
        # Another app (audio_settings) may change the shared system state: redraw then.
        seen = repr([self.desktop.system.get(k) for k in SYSTEM_KEYS])
        if seen != self._seen:
            self._seen = seen
            self.touch()

    # -- settings with side effects, as the real OS has them

    def set_wifi(self, on: bool) -> None:
        self.put("wifi.enabled", on)
        if not on:
            self.put("wifi.network", None)

    def networks(self) -> list[dict[str, Any]]:
        by_name = {n.get("name"): n for n in self.sys("wifi.available_networks", []) or []}
        return list(by_name.values())

    def join(self, name: str, password: str | None) -> str | None:
        """Join a network; returns an error message when the password is wrong."""
        net = next((n for n in self.networks() if n.get("name") == name), None)
        if net is None or not self.sys("wifi.enabled"):
            return "The network is not available."
        secured = str(net.get("security") or "None") not in ("None", "Open")
        if secured and password != net.get("password"):
            return "The password is incorrect." if password else "Enter the password."
        self.put("wifi.network", name)
        return None

    def set_bluetooth(self, on: bool) -> None:
        self.put("bluetooth.enabled", on)
        if not on:
            for dev in self.sys("bluetooth.devices", []):
                dev["connected"] = False

    def device(self, name: str) -> dict[str, Any] | None:
        return next((d for d in self.sys("bluetooth.devices", []) if d.get("name") == name), None)

    def connect_device(self, name: str, on: bool) -> None:
        dev = self.device(name)
        if dev is None or not self.sys("bluetooth.enabled"):
            return
        if on:
            dev["paired"] = True
        dev["connected"] = on
        self.touch()

    def forget_device(self, name: str) -> None:
        devices = self.sys("bluetooth.devices", [])
        devices[:] = [d for d in devices if d.get("name") != name]
        self.touch()

    def outputs(self) -> list[dict[str, Any]]:
        return [d for d in self.sys("sound.devices", []) or [] if d.get("kind") == "output"]

    def set_output_volume(self, value: int) -> None:
        self.put("sound.output_volume", value)
        # audio_settings shows the same number as the current output device's volume
        dev = next(
            (d for d in self.outputs() if d.get("name") == self.sys("sound.output_device")), None
        )
        if dev is not None:
            old = max(1, int(dev.get("volume") or 0))
            for ch in ("left_volume", "right_volume"):
                if ch in dev:
                    dev[ch] = min(100, round(int(dev[ch]) * value / old))
            dev["volume"] = value

    def set_output_muted(self, on: bool) -> None:
        self.put("sound.output_muted", on)
        dev = next(
            (d for d in self.outputs() if d.get("name") == self.sys("sound.output_device")), None
        )
        if dev is not None:
            dev["muted"] = on

    def set_output_device(self, name: str) -> None:
        dev = next((d for d in self.outputs() if d.get("name") == name), None)
        if dev is None:
            return
        self.put("sound.output_device", name)
        self.put("sound.output_volume", int(dev.get("volume", 50)))
        self.put("sound.output_muted", bool(dev.get("muted", False)))

    def notify_apps(self) -> list[dict[str, Any]]:
        by_name = {a.get("app"): a for a in self.sys("notifications.apps", []) or []}
        return sorted(by_name.values(), key=lambda a: str(a.get("app")).lower())

    def set_app_allowed(self, name: str, on: bool) -> None:
        for entry in self.sys("notifications.apps", []):
            if entry.get("app") == name:
                entry["allowed"] = on
        self.touch()

    def focus_on(self, name: str) -> bool:
        if name == "Do Not Disturb":
            return bool(self.sys("notifications.do_not_disturb"))
        return bool(self.misc(f"focus.{slug(name)}", False))

    def set_focus(self, name: str, on: bool) -> None:
        if name == "Do Not Disturb":
            self.put("notifications.do_not_disturb", on)
        else:
            self.set_misc(f"focus.{slug(name)}", on)

    def sources(self) -> list[str]:
        return list(self.sys("keyboard.input_sources", []) or [])

    def add_source(self, layout: str) -> None:
        if layout not in self.sources():
            self.put("keyboard.input_sources", self.sources() + [layout])

    def remove_source(self, layout: str) -> None:
        self.put("keyboard.input_sources", [s for s in self.sources() if s != layout])

    def layouts_to_add(self) -> list[str]:
        have = set(self.sources())
        return [x for x in [UK_LAYOUT[self.theme_name], *LAYOUTS] if x not in have]

    def short_time(self) -> str:
        stored = self.misc("short_time")
        h24 = bool(self.sys("datetime.format_24h"))
        if stored in SHORT_TIMES and SHORT_TIMES[stored] == h24:
            return stored
        return "09:41" if h24 else "9:41 AM"

    def set_short_time(self, label: str) -> None:
        self.set_misc("short_time", label)
        self.put("datetime.format_24h", SHORT_TIMES[label])

    def users(self) -> list[dict[str, Any]]:
        return list(self.sys("users", []) or [])

    def add_user(
        self, full_name: str, username: str, password: str, verify: str, admin: bool
    ) -> str | None:
        username = username.strip()
        if not username:
            return "Enter an account name."
        if any(u.get("username") == username for u in self.users()):
            return f"The name “{username}” is already used."
        if not password:
            return "Enter a password."
        if password != verify:
            return "The passwords don't match."
        self.desktop.system.setdefault("users", []).append(
            {
                "full_name": full_name.strip() or username,
                "username": username,
                "account_type": "administrator" if admin else "standard",
                "password": password,  # what the checker compares (see the template header)
            }
        )
        self.touch()
        return None

    def set_account_type(self, username: str, kind: str) -> None:
        for u in self.sys("users", []):
            if u.get("username") == username:
                u["account_type"] = kind
        self.touch()

    def remove_user(self, username: str | None) -> None:
        users = self.desktop.system.get("users", [])
        users[:] = [u for u in users if u.get("username") != username]
        self.touch()

    def set_schedule(self, schedule: str) -> None:
        self.set_misc("schedule", schedule)
        self.put("display.night_light_schedule", schedule)

    def set_wallpaper(self, path: str) -> None:
        self.put("desktop.wallpaper", path)
        recent = self.state.setdefault("recent_wallpapers", [])
        if path != "default" and path not in recent:
            recent.insert(0, path)
            del recent[4:]

    def pick_wallpaper(self, win: Window) -> None:
        def chosen(path: str) -> None:
            if path.lower().endswith(PICTURE_EXTENSIONS):
                self.set_wallpaper(path)

        dialogs.open_file_dialog(
            win, folder="Pictures", on_open=chosen, extensions=PICTURE_EXTENSIONS
        )

    # ------------------------------------------------------------ window and navigation

    def open_main(self, rng: random.Random | None = None) -> Window:
        look = self.theme_name
        page = DEFAULT_PAGE[look]
        if rng is not None:
            page = rng.choice([k for k, _ in SIDEBAR[look][:12]])
        return self.open_window(self.name, rng=rng, data={"page": [page], "search": ""})

    def page(self, win: Window) -> tuple[str, ...]:
        return tuple(win.data.setdefault("page", [DEFAULT_PAGE[self.theme_name]]))

    def go(self, win: Window, page: list[str]) -> None:
        win.data["page"] = list(page)
        win.data.pop("sel", None)
        for key in [k for k in win.ui if k.startswith(("page.", "wifi.", "bt.", "notif."))]:
            win.ui.pop(key)
        self.touch()

    def push(self, win: Window, key: str) -> None:
        self.go(win, [*self.page(win), key])

    def back(self, win: Window) -> None:
        page = self.page(win)
        if len(page) > 1:
            self.go(win, list(page[:-1]))

    def select(self, win: Window, key: str) -> None:
        win.data["sel"] = key
        self.touch()

    def set_tab(self, win: Window, tab: str) -> None:
        win.data["tab"] = tab
        self.touch()

    # ------------------------------------------------------------ view

    def menus(self, win: Window) -> list[Menu]:
        return self.view.menus(win)

    def build(self, win: Window) -> Widget:
        return self.view.build(win)

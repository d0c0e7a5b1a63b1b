"""The pieces every System Settings page is built from: :class:`PageKit`, over the app
(a :class:`~.host.SettingsHost`): nav rows to sub-pages, filler pages, controls of the
app's ``misc`` values, the modal form frame, time pickers, swatches and picture cards.

Each group of pages (``connections``, ``sound``...) is a :class:`PageKit` with one
``_p_<look>_<key>`` method per page (``_p_<key>`` when the looks share one)."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

from cua_bench.envs.sim import dialogs
from cua_bench.envs.sim.apps.system_settings.data import (
    ACCENTS,
    CHILDREN,
    FILLER,
    SCREEN_OFF,
    ZONES,
    hhmm,
    slug,
)
from cua_bench.envs.sim.apps.system_settings.views.host import SettingsHost
from cua_bench.envs.sim.apps.system_settings.widgets import (
    Card,
    Choice,
    Form,
    PasswordField,
    Swatch,
)
from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.widgets import Button, Label, Panel, TextField, Widget
from cua_bench.envs.sim.window import Window


class PageKit:
    """Shared page pieces; page groups subclass it and are given the app."""

    def __init__(self, app: SettingsHost) -> None:
        self.app = app

    def nav_rows(self, f: Form, win: Window, keys: list[str] | None = None) -> None:
        look = self.app.theme_name
        for key, label in CHILDREN.get((look, self.app.page(win)[-1]), []):
            if keys is None or key in keys:
                f.nav(f"nav.{key}", label, lambda k=key: self.app.push(win, k), self._detail(key))

    def _detail(self, key: str) -> str:
        on_off = {True: "On", False: "Off"}
        if key == "location":
            return on_off[bool(self.app.sys("privacy.location_services"))]
        if key == "night_light":
            return on_off[bool(self.app.sys("display.night_light"))]
        if key == "datetime":
            return ZONES.get(self.app.sys("datetime.timezone"), ("",))[0]
        if key == "region_language":
            return self.app.sys("language.region", "")
        return ""

    def _filler(self, f: Form, key: str) -> None:
        labels = FILLER.get(key, [])
        for i, label in enumerate(labels):
            mk = f"{key}.{slug(label)}"
            f.toggle(
                f"misc.{mk}",
                label,
                self.app.misc(mk, i == 0),
                lambda v, mk=mk: self.app.set_misc(mk, v),
            )
        if not labels:
            f.caption("There is nothing to change on this page.")

    def misc_toggle(self, f: Form, key: str, label: str, default: bool = False) -> None:
        f.toggle(
            f"misc.{key}", label, self.app.misc(key, default), lambda v: self.app.set_misc(key, v)
        )

    def misc_dropdown(
        self, f: Form, key: str, label: str, options: list[str], width: int = 260
    ) -> None:
        f.dropdown(
            f"misc.{key}",
            label,
            options,
            self.app.misc(key, options[0]),
            lambda v: self.app.set_misc(key, v),
            width=width,
        )

    def misc_slider(self, f: Form, key: str, label: str, default: int = 50) -> None:
        f.slider(
            f"misc.{key}", label, self.app.misc(key, default), lambda v: self.app.set_misc(key, v)
        )

    # ------------------------------------------------------------ dialogs

    def dialog(
        self,
        parent: Window,
        title: str,
        size: tuple[int, int],
        build: Callable[[Form, Window, dict[str, Any]], None],
        on_ok: Callable[[dict[str, Any]], str | None] | None,
        values: dict[str, Any],
        *,
        ok_label: str = "OK",
        cancel: bool = True,
    ) -> Window:
        """A modal form: ``on_ok`` returns an error message to keep it open, or None."""
        labels = parent.theme.labels

        def view(dlg: Window) -> Widget:
            c = dlg.content()
            v = dlg.data["values"]

            def ok() -> None:
                err = on_ok(v) if on_ok else None
                if err:
                    v["error"] = err
                    dlg.invalidate()
                    return
                dialogs.close_dialog(dlg)
                self.app.touch()

            def close() -> None:
                dialogs.close_dialog(dlg)
                self.app.touch()

            dlg.data["submit"], dlg.data["cancel"] = ok, close
            f = Form(dlg, Rect(c.x, c.y + 14, c.w, c.h - 60), inset=20)
            build(f, dlg, v)
            kids = list(f.out)
            if v.get("error"):
                kids.append(
                    Label(
                        "form.error",
                        Rect(20, c.bottom - 42, c.w - 260, 26),
                        v["error"],
                        color=(200, 40, 40),
                    )
                )
            if cancel:
                kids.append(
                    Button(
                        "form.cancel",
                        Rect(c.w - 220, c.bottom - 44, 96, 30),
                        labels["cancel"],
                        close,
                    )
                )
            kids.append(
                Button(
                    "form.ok", Rect(c.w - 116, c.bottom - 44, 96, 30), ok_label, ok, primary=True
                )
            )
            return Panel("form", c, kids)

        return dialogs.open_dialog(parent, title, size, view, {"values": dict(values)})

    # ------------------------------------------------------------ shared page pieces

    def minutes_dropdown(
        self,
        f: Form,
        id: str,
        label: str,
        minutes: int,
        on: Callable[[int], None],
        width: int = 190,
    ) -> None:
        options = SCREEN_OFF[self.app.theme_name]
        value = next((lab for n, lab in options if n == minutes), f"{minutes} minutes")
        by_label = {lab: n for n, lab in options}
        f.dropdown(
            id,
            label,
            [lab for _, lab in options],
            value,
            lambda lab: on(by_label[lab]),
            width=width,
        )

    def time_row(
        self, f: Form, prefix: str, label: str, value: str, on: Callable[[str], None]
    ) -> None:
        """A time picker: hour, minute (and AM/PM unless the clock is 24-hour)."""
        hour, minute = (int(x) for x in value.split(":"))
        h24 = bool(self.app.sys("datetime.format_24h"))
        r = f._inner()
        minutes = [f"{m:02d}" for m in range(0, 60, 5)]
        if f"{minute:02d}" not in minutes:
            minutes.append(f"{minute:02d}")

        def set_hour(text: str) -> None:
            h = int(text) if h24 else int(text) % 12 + (12 if hour >= 12 else 0)
            on(hhmm(h, minute))

        kids: list[Widget] = [Label(f"{prefix}.label", Rect(r.x, r.y, 140, r.h), label)]
        x = r.right - (250 if not h24 else 170)
        if h24:
            hours, shown = [f"{h:02d}" for h in range(24)], f"{hour:02d}"
        else:
            hours, shown = [str(h) for h in range(1, 13)], str(hour % 12 or 12)
        kids.append(Choice(f"{prefix}.hour", Rect(x, r.y + 3, 74, r.h - 6), hours, shown, set_hour))
        kids.append(Label(f"{prefix}.colon", Rect(x + 78, r.y, 8, r.h), ":"))
        kids.append(
            Choice(
                f"{prefix}.minute",
                Rect(x + 90, r.y + 3, 74, r.h - 6),
                minutes,
                f"{minute:02d}",
                lambda m: on(hhmm(hour, int(m))),
            )
        )
        if not h24:
            kids.append(
                Choice(
                    f"{prefix}.ampm",
                    Rect(x + 172, r.y + 3, 74, r.h - 6),
                    ["AM", "PM"],
                    "AM" if hour < 12 else "PM",
                    lambda ap: on(hhmm(hour % 12 + (12 if ap == "PM" else 0), minute)),
                )
            )
        f.row(prefix, *kids)

    def swatches(self, f: Form, *, enabled: bool = True) -> None:
        i = {"macos": 0, "windows": 1, "linux": 2}[self.app.theme_name]
        current = self.app.sys("appearance.accent_color")
        x = f.x
        for key, names in ACCENTS.items():
            if names[i] is None:
                continue
            f.add(
                Swatch(
                    f"accent.{key}",
                    Rect(x, f.y, 66, 44),
                    names[3],
                    names[i],
                    current == key,
                    lambda k=key: self.app.put("appearance.accent_color", k),
                    enabled=enabled,
                )
            )
            x += 68
        f.y += 52

    def cards(self, f: Form, choices: list[tuple[str, str, bool, Callable[[], None], str]]) -> None:
        """A row of Cards: (id, caption, selected, callback, preview look)."""
        x = f.x
        for id, label, selected, cb, look in choices:
            f.add(Card(id, Rect(x, f.y, 120, 92), label, selected, cb, look=look))
            x += 132
        f.y += 100

    def wallpaper_cards(self, f: Form, default_label: str) -> None:
        current = self.app.sys("desktop.wallpaper")
        choices = [
            (
                "wallpaper.default",
                default_label,
                current == "default",
                lambda: self.app.set_wallpaper("default"),
                "picture",
            )
        ]
        for i, path in enumerate(self.app.state.get("recent_wallpapers", [])[:3]):
            choices.append(
                (
                    f"wallpaper.recent.{i}",
                    path.rsplit("/", 1)[-1],
                    current == path,
                    lambda p=path: self.app.set_wallpaper(p),
                    "picture",
                )
            )
        self.cards(f, choices)

    def field(
        self,
        f: Form,
        id: str,
        label: str,
        value: str,
        on: Callable[[str], None],
        *,
        password: bool = False,
        submit: Callable[[], None] | None = None,
    ) -> None:
        cls = PasswordField if password else TextField
        f.add(Label(f"{id}.label", Rect(f.x, f.y, 150, 28), label))
        f.add(cls(id, Rect(f.x + 160, f.y, f.w - 160, 28), value, on, on_submit=submit))
        f.y += 38

"""System Settings pages: users (the add-user dialogs, Windows' Microsoft account
wizard and account type) and privacy (location services)."""

from __future__ import annotations

from typing import Any

from cua_bench.envs.sim.apps.system_settings.data import slug
from cua_bench.envs.sim.apps.system_settings.views.kit import PageKit
from cua_bench.envs.sim.apps.system_settings.widgets import Form
from cua_bench.envs.sim.widgets import Label, Row
from cua_bench.envs.sim.window import Window


class AccountPages(PageKit):
    """The users and privacy pages and their dialogs."""

    # ------------------------------------------------------------ pages: users

    def user_rows(self, *, others_only: bool = False) -> list[Row]:
        rows = []
        for u in self.app.users():
            if others_only and u.get("username") == "alex":
                continue
            kind = "Admin" if u.get("account_type") == "administrator" else "Standard"
            if self.app.theme_name == "windows":
                kind = "Administrator - Local account" if kind == "Admin" else "Local account"
            rows.append(Row(u["username"], [u.get("full_name") or u["username"], kind]))
        return rows

    def _p_macos_users(self, f: Form, win: Window) -> None:
        rows = self.user_rows() + [Row("__guest__", ["Guest User", "Off"], muted=True)]
        f.listview(
            "users.list",
            rows,
            6,
            columns=[("Name", 340), ("", 150)],
            selected=win.data.get("sel"),
            on_select=lambda k: self.app.select(win, k),
        )
        f.buttons([("users.add", "Add User…", lambda: self.user_dialog(win), True)])
        self.misc_dropdown(
            f, "auto_login", "Automatically log in as", ["Off", "Alex Morgan"], width=180
        )

    def _p_linux_users(self, f: Form, win: Window) -> None:
        f.heading("Your Account")
        f.caption("Alex Morgan (alex), Administrator")
        f.heading("Other Users")
        rows = self.user_rows(others_only=True)
        f.listview(
            "users.list",
            rows,
            5,
            columns=[("Name", 340), ("", 150)],
            selected=win.data.get("sel"),
            on_select=lambda k: self.app.select(win, k),
            empty_text="No other users",
        )
        f.buttons([("users.add", "Add User…", lambda: self.user_dialog(win), True)])

    def user_dialog(self, win: Window) -> None:
        mac = self.app.theme_name == "macos"

        def build(f: Form, dlg: Window, v: dict[str, Any]) -> None:
            def full_name(text: str) -> None:
                v["full_name"] = text
                if v["auto"]:  # both suggest an account name from the full name
                    v["username"] = "".join(c for c in text.lower() if c.isalnum())

            def username(text: str) -> None:
                v.update(username=text, auto=False)

            if mac:
                f.dropdown(
                    "user.type",
                    "New Account",
                    ["Standard", "Administrator"],
                    "Administrator" if v["admin"] else "Standard",
                    lambda lab: v.__setitem__("admin", lab == "Administrator"),
                    width=200,
                )
            self.field(f, "user.full_name", "Full Name", v["full_name"], full_name)
            self.field(
                f, "user.username", "Account Name" if mac else "Username", v["username"], username
            )
            if not mac:
                f.toggle(
                    "user.admin", "Administrator", v["admin"], lambda on: v.__setitem__("admin", on)
                )
            self.field(
                f,
                "user.password",
                "Password",
                v["password"],
                lambda t: v.__setitem__("password", t),
                password=True,
            )
            self.field(
                f,
                "user.verify",
                "Verify" if mac else "Confirm",
                v["verify"],
                lambda t: v.__setitem__("verify", t),
                password=True,
            )

        def ok(v: dict[str, Any]) -> str | None:
            return self.app.add_user(
                v["full_name"], v["username"], v["password"], v["verify"], v["admin"]
            )

        values = {
            "full_name": "",
            "username": "",
            "auto": True,
            "password": "",
            "verify": "",
            "admin": False,
        }
        self.dialog(
            win,
            "New Account" if mac else "Add User",
            (560, 360),
            build,
            ok,
            values,
            ok_label="Create User" if mac else "Add",
        )

    def _p_windows_other_users(self, f: Form, win: Window) -> None:
        f.button(
            "users.add",
            "Add other user",
            "Add account",
            lambda: self.windows_user_wizard(win),
            width=130,
        )
        f.heading("Other users")
        sel = win.data.get("sel")
        f.listview(
            "users.list",
            self.user_rows(others_only=True),
            4,
            columns=[("Name", 340), ("", 220)],
            selected=sel,
            on_select=lambda k: self.app.select(win, k),
            empty_text="No other users",
        )

        def remove() -> None:
            self.app.remove_user(sel)

        f.buttons(
            [
                (
                    "users.change_type",
                    "Change account type",
                    lambda: self.account_type_dialog(win, sel or ""),
                    bool(sel),
                ),
                ("users.remove", "Remove", remove, bool(sel)),
            ]
        )
        f.heading("Set up a kiosk")
        f.button(
            "users.kiosk",
            "Kiosk",
            "Get started",
            lambda: self.app.set_misc("kiosk", True),
            width=130,
        )

    def windows_user_wizard(self, win: Window) -> None:
        """The Microsoft account sign-in flow, with its way out to a local account."""

        def build(f: Form, dlg: Window, v: dict[str, Any]) -> None:
            def step(name: str) -> None:
                v.update(step=name, error="")
                dlg.title = "Create a user for this PC" if name == "local" else "Microsoft account"
                dlg.invalidate()

            if v["step"] == "signin":
                f.add(
                    Label(
                        "msa.heading",
                        f.take(26, 10),
                        "How will this person sign in?",
                        bold=True,
                        size=15,
                    )
                )
                self.field(
                    f,
                    "msa.email",
                    "Email or phone",
                    v["email"],
                    lambda t: v.__setitem__("email", t),
                )
                f.buttons(
                    [
                        (
                            "msa.no_info",
                            "I don't have this person's sign-in information",
                            lambda: step("create"),
                            True,
                        )
                    ]
                )
            elif v["step"] == "create":
                f.add(Label("msa.heading", f.take(26, 10), "Create account", bold=True, size=15))
                f.caption("Use an email address or get a new one to create a Microsoft account.")
                f.buttons(
                    [
                        (
                            "msa.local",
                            "Add a user without a Microsoft account",
                            lambda: step("local"),
                            True,
                        )
                    ]
                )
            else:
                f.add(
                    Label(
                        "msa.heading",
                        f.take(26, 10),
                        "Who's going to use this PC?",
                        bold=True,
                        size=15,
                    )
                )
                self.field(
                    f,
                    "user.username",
                    "User name",
                    v["username"],
                    lambda t: v.__setitem__("username", t),
                )
                self.field(
                    f,
                    "user.password",
                    "Password",
                    v["password"],
                    lambda t: v.__setitem__("password", t),
                    password=True,
                )
                self.field(
                    f,
                    "user.verify",
                    "Re-enter password",
                    v["verify"],
                    lambda t: v.__setitem__("verify", t),
                    password=True,
                )

        def ok(v: dict[str, Any]) -> str | None:
            if v["step"] == "signin":
                return (
                    "Can't reach the Microsoft account service."
                    if v["email"]
                    else "Enter an email address or phone number."
                )
            if v["step"] == "create":
                return "Enter an email address to create a Microsoft account."
            return self.app.add_user(
                v["username"], v["username"], v["password"], v["verify"], False
            )

        values = {"step": "signin", "email": "", "username": "", "password": "", "verify": ""}
        self.dialog(win, "Microsoft account", (580, 320), build, ok, values, ok_label="Next")

    def account_type_dialog(self, win: Window, username: str) -> None:
        user = next((u for u in self.app.users() if u.get("username") == username), None)
        if user is None:
            return
        labels = {"standard": "Standard User", "administrator": "Administrator"}

        def build(f: Form, dlg: Window, v: dict[str, Any]) -> None:
            f.caption(user.get("full_name") or username)
            f.dropdown(
                "acct.type",
                "Account type",
                list(labels.values()),
                labels[v["type"]],
                lambda lab: v.__setitem__(
                    "type", "administrator" if lab == "Administrator" else "standard"
                ),
                width=200,
            )

        def ok(v: dict[str, Any]) -> None:
            self.app.set_account_type(username, v["type"])

        self.dialog(
            win,
            "Change account type",
            (480, 220),
            build,
            ok,
            {"type": user.get("account_type", "standard")},
        )

    # ------------------------------------------------------------ pages: privacy

    def _p_macos_privacy(self, f: Form, win: Window) -> None:
        self.nav_rows(f, win)
        f.heading("Security")
        self.misc_dropdown(
            f,
            "allow_apps",
            "Allow applications from",
            ["App Store", "App Store & Known Developers"],
            width=280,
        )

    def location_body(self, f: Form, label: str, apps: list[str], extra: bool = False) -> None:
        on = bool(self.app.sys("privacy.location_services"))
        f.toggle(
            "location.enabled", label, on, lambda v: self.app.put("privacy.location_services", v)
        )
        allowed = on
        if extra:  # Windows: a second switch under the first, for apps as a whole
            access = bool(self.app.misc("apps_location", True))
            f.toggle(
                "location.apps_access",
                "Let apps access your location",
                access,
                lambda v: self.app.set_misc("apps_location", v),
                enabled=on,
            )
            allowed = on and access
        f.heading("Apps")
        for app in apps:
            key = f"location.{slug(app)}"
            f.toggle(
                f"location.app.{slug(app)}",
                app,
                self.app.misc(key, True),
                lambda v, k=key: self.app.set_misc(k, v),
                enabled=allowed,
            )

    def _p_macos_location(self, f: Form, win: Window) -> None:
        self.location_body(f, "Location Services", ["Maps", "Weather", "Find My", "Safari"])

    def _p_windows_location(self, f: Form, win: Window) -> None:
        self.location_body(f, "Location services", ["Camera", "Maps", "Weather"], extra=True)

    def _p_linux_location(self, f: Form, win: Window) -> None:
        f.caption("Location services allow applications to know your location.")
        self.location_body(f, "Automatic Device Location", ["Weather", "Maps", "Clocks"])

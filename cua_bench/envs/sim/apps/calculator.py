"""Calculator / Calculator / GNOME Calculator (row 16).

State (``tasks/templates/calculator.yaml``): ``display`` (what the main display shows),
``mode`` (basic | scientific | programmer), ``base`` (2, 8, 10, 16; 10 outside
programmer mode), ``angle_unit``, ``memory`` and ``history`` ({expression, result}).

The three apps compute differently, and so does the simulation: macOS Calculator and
Windows Calculator are key-press calculators (Windows Standard mode finishes each
operation when the next operator is pressed, so 2 + 3 × 4 is 20 there; its Scientific
mode and macOS keep precedence), GNOME Calculator evaluates the typed equation. Each
keypad is the real app's, with the functions each mode has: macOS keeps √, x^y and the
memory keys in Scientific, Windows has MS / M+ in every mode and its angle unit on a
DEG / RAD / GRAD button, GNOME keeps the angle unit in Preferences and stores memory as
the variable m through the memory button.
"""

from __future__ import annotations

import random
from collections.abc import Callable, Iterator
from decimal import Decimal, localcontext
from typing import Any

from PIL import Image, ImageDraw

from cua_bench.envs.sim import dialogs
from cua_bench.envs.sim.apps._calc_engine import (
    BINARY,
    CTX,
    SYMBOLS,
    CalcError,
    EquationEngine,
    KeyEngine,
    evaluate,
    format_decimal_places,
    format_number,
    group_int,
    to_base,
)
from cua_bench.envs.sim.apps._calc_keys import (
    ANGLES,
    BASE_NAMES,
    DISPLAY_BG,
    DISPLAY_FG,
    FUNCTIONS,
    GNOME_INSERT,
    INVERSE,
    KEY_COLORS,
    LABELS,
    LAYOUTS,
    LOOK_LABELS,
    MODE_KEYS,
    MODE_NAMES,
    MODES,
    SIZES,
    TYPED,
    WINDOWS_ANGLE,
    WINDOWS_BASES,
    WINDOWS_MEMORY_KEYS,
    WINDOWS_PROGRAMMER_LABELS,
    WINDOWS_TYPED,
)
from cua_bench.envs.sim.apps.base import App
from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.oracle import Driver, OracleError
from cua_bench.envs.sim.paint import rounded
from cua_bench.envs.sim.text import draw_text, fit_text, line_height, text_width
from cua_bench.envs.sim.widgets import (
    Button,
    Dropdown,
    Label,
    ListView,
    Menu,
    MenuItem,
    Panel,
    Row,
    Tabs,
    TextField,
    Toggle,
    Widget,
)
from cua_bench.envs.sim.window import Window
from cua_bench.schema import Action, Task

SEED_HISTORY = [
    ("12 × 7", 84.0),
    ("250 ÷ 4", 62.5),
    ("19.99 + 5.01", 25.0),
    ("365 − 52", 313.0),
    ("64 ÷ 8", 8.0),
    ("1.5 × 1.5", 2.25),
    ("1,024 − 768", 256.0),
]


# ---------------------------------------------------------------- widgets


class Key(Widget):
    """A calculator key: coloured by kind, never takes keyboard focus from the keypad."""

    def __init__(
        self,
        id: str,
        rect: Rect,
        label: str,
        action: Callable[[], None],
        colors: tuple[Any, Any],
        *,
        round_: bool = False,
        size: int = 15,
        **kw: Any,
    ) -> None:
        super().__init__(id, rect, **kw)
        self.label, self.action, self.colors, self.round_, self.size = (
            label,
            action,
            colors,
            round_,
            size,
        )

    def draw_self(self, img: Image.Image, win: Window) -> None:
        d = ImageDraw.Draw(img)
        fill, fg = self.colors
        r = self.rect.inset(2)
        radius = min(r.w, r.h) // 2 if self.round_ else 6
        rounded(d, r.box(), radius=radius, fill=fill, outline=(200, 200, 204))
        label = fit_text(self.label, r.w - 4, self.size)
        x = r.x + (r.w - text_width(label, self.size)) // 2
        y = r.y + (r.h - line_height(self.size)) // 2
        draw_text(img, (x, y), label, fg if self.enabled else (150, 150, 150), self.size)

    def on_click(self, x: float, y: float, win: Window) -> bool:
        if self.enabled:
            self.action()
            return True
        return False


class Keypad(Panel):
    """The calculator's content: takes typing and keys whatever key was clicked last."""

    focusable = True

    def __init__(self, id: str, rect: Rect, children: list[Widget], app: CalculatorApp, **kw):
        super().__init__(id, rect, children, **kw)
        self.app = app

    def on_type(self, text: str, win: Window) -> bool:
        self.app.type_text(text)
        return True

    def on_key(self, key: str, mods: frozenset[str], win: Window) -> bool:
        return self.app.key(key, mods, win)


class PassiveTabs(Tabs):
    focusable = False


class PassiveList(ListView):
    focusable = False


class PassiveDropdown(Dropdown):
    """A keypad flyout (Trigonometry, Function, Bitwise): shows its title, not a value."""

    focusable = False

    def on_click(self, x: float, y: float, win: Window) -> bool:
        items = [
            MenuItem(o, action=(lambda o=o: self.on_select(o)), id=f"{self.id}:{o}")
            for o in self.options
        ]
        win.desktop.open_popup(
            items,
            Rect(self.rect.x, self.rect.bottom, max(self.rect.w, 160), 0),
            owner=win,
            popup_id=f"dropdown:{self.id}",
        )
        return True


class Chip(Widget):
    """A segment of a segmented control (macOS base 8 / 10 / 16, a bit of the bit row)."""

    def __init__(self, id, rect, label, selected, action, *, size=13, **kw):
        super().__init__(id, rect, **kw)
        self.label, self.selected, self.action, self.size = label, selected, action, size

    def draw_self(self, img: Image.Image, win: Window) -> None:
        d = ImageDraw.Draw(img)
        fill = win.theme.color("accent") if self.selected else (230, 230, 233)
        fg = (255, 255, 255) if self.selected else (40, 40, 44)
        rounded(d, self.rect.inset(1).box(), radius=4, fill=fill)
        x = self.rect.x + (self.rect.w - text_width(self.label, self.size)) // 2
        draw_text(
            img,
            (x, self.rect.y + (self.rect.h - line_height(self.size)) // 2),
            self.label,
            fg,
            self.size,
        )

    def on_click(self, x: float, y: float, win: Window) -> bool:
        self.action()
        return True


class BaseRow(Panel):
    """Windows Programmer: one of the HEX / DEC / OCT / BIN rows; a click picks the base."""

    def __init__(self, id, rect, children, action, **kw):
        super().__init__(id, rect, children, **kw)
        self.action = action

    def on_click(self, x: float, y: float, win: Window) -> bool:
        self.action()
        return True


def _fit_size(text: str, width: int, size: int, minimum: int = 14) -> int:
    while size > minimum and text_width(text, size) > width:
        size -= 2
    return size


# ---------------------------------------------------------------- the app


class CalculatorApp(App):
    app_id = "calculator"
    icon_color = (255, 149, 0)
    icon_glyph = "="
    default_size = (264, 430)
    near_misses = ("skip_commit", "wrong_place")

    def __init__(self, desktop: Any, name: str) -> None:
        super().__init__(desktop, name)
        self.rng = random.Random(0)  # Rand is deterministic per episode
        self.engine = KeyEngine(self.rng)
        self.equation = EquationEngine()
        self.variables: dict[str, Decimal] = {}  # GNOME variables other than m
        self.second = False  # the 2nd key: sin becomes sin⁻¹
        self.show_history = False  # macOS View > Show History
        self.separators = self.theme_name != "linux"  # GNOME shows no grouping by default

    def initial_state(self) -> dict[str, Any]:
        return {
            "display": "" if self.theme_name == "linux" else "0",
            "mode": "basic",
            "base": 10,
            "angle_unit": "degrees",
            "memory": 0.0,
            "history": [],
        }

    def seed(self, rng: random.Random) -> None:
        # Earlier calculations of this session: none equals a task's expected result.
        for expression, result in rng.sample(SEED_HISTORY, k=rng.randint(0, 3)):
            self.state["history"].append({"expression": expression, "result": result})
        if rng.random() < 0.3:
            self.state["memory"] = rng.choice([12.0, 150.0, 42.5])
        self.show_history = rng.random() < 0.3

    # ---------------------------------------------------------------- state helpers

    @property
    def gnome(self) -> bool:
        return self.theme_name == "linux"

    @property
    def mode(self) -> str:
        mode = self.state.get("mode", "basic")
        return mode if mode in MODES else "basic"

    @property
    def base(self) -> int:
        return int(self.state.get("base", 10)) if self.mode == "programmer" else 10

    @property
    def unit(self) -> str:
        return self.state.get("angle_unit", "degrees")

    @property
    def memory(self) -> Decimal:
        return Decimal(repr(float(self.state.get("memory", 0.0) or 0.0)))

    def _digits(self) -> int:
        return {"macos": 12, "windows": 16}.get(self.theme_name, 9)

    def format(self, v: Decimal) -> str:
        if self.base != 10:
            return to_base(int(v), self.base)
        if self.gnome:
            return format_decimal_places(v, 9, self.separators)
        return format_number(v, digits=self._digits(), group=self.separators)

    def refresh(self) -> None:
        """Publish what the display shows to the state, redraw."""
        if self.gnome:
            self.state["display"] = self.equation.equation
        else:
            self.state["display"] = self.engine.display(self.base, self._digits(), self.separators)
        self.touch()

    def sync(self) -> None:
        if self.mode != "programmer" and self.state.get("base", 10) != 10:
            self.state["base"] = 10
        for win in self.main_windows():
            w, h = self.size_for()
            if win.maximized_from is None and (win.rect.w, win.rect.h) != (w, h):
                area = self.desktop.work_area
                x = min(max(area.x, win.rect.x), max(area.x, area.right - w))
                y = min(max(area.y, win.rect.y), max(area.y, area.bottom - h))
                win.rect = Rect(x, y, min(w, area.w), min(h, area.h))
                win.invalidate()
                self.desktop.changed()

    def size_for(self) -> tuple[int, int]:
        w, h = SIZES[(self.theme_name, self.mode)]
        if self.theme_name == "macos" and self.show_history:
            w += 220
        return w, h

    def open_main(self, rng: random.Random | None = None) -> Window:
        win = self.open_window("Calculator", rng=rng, size=self.size_for())
        win.focus_id = "calc.keypad"  # typing reaches the keypad from the start
        self.refresh()
        return win

    # ---------------------------------------------------------------- input

    def press(self, code: str) -> None:
        """One key of the keypad (clicked or typed)."""
        if self.gnome:
            self._press_gnome(code)
        else:
            self._press_keys(code)
        self.refresh()

    def _press_keys(self, code: str) -> None:
        e, base, windows = self.engine, self.base, self.theme_name == "windows"
        integer = self.mode == "programmer"
        immediate = windows and self.mode == "basic"
        if len(code) == 1 and code in "0123456789ABCDEF" or code in ("dot", "00", "FF"):
            e.digit({"dot": "."}.get(code, code), base)
        elif code in BINARY:
            e.operator(code, base, immediate, integer)
        elif code == "eq":
            done = e.equals(base, immediate, integer)
            if done is not None:
                self._record(*done)
        elif code == "pct":
            e.percent(base, standalone_zero=windows)
        elif code == "neg":
            e.negate(base)
        elif code == "clear":
            if not windows and e.entry not in (None, "0"):
                e.clear_entry()  # macOS: C clears the number, then AC clears all
            else:
                e.clear_all()
        elif code == "ce":
            e.clear_entry()
        elif code == "back":
            e.backspace()
        elif code == "lparen":
            e.open_paren()
        elif code == "rparen":
            e.close_paren(base, integer)
        elif code in ("mc", "mplus", "mminus", "ms", "mr"):
            self._memory_key(code)
        elif code == "angle":
            self._next_angle()
        elif code == "2nd":
            self.second = not self.second
        elif code in FUNCTIONS:
            name = INVERSE.get(code, code) if self.second else code
            e.function(name, FUNCTIONS[name], base, self.unit, integer)

    def _memory_key(self, code: str) -> None:
        e = self.engine
        if code == "mc":
            self.state["memory"] = 0.0
            return
        if code == "mr":
            e.recall(self.memory, self.base, self.mode == "programmer")
            return
        v = e.commit(self.base)
        with localcontext(CTX):
            new = {"ms": v, "mplus": self.memory + v, "mminus": self.memory - v}[code]
        self.state["memory"] = float(new)

    def _record(self, expression: str, result: Decimal) -> None:
        self.state.setdefault("history", []).append(
            {"expression": expression, "result": float(result)}
        )

    def _next_angle(self) -> None:
        if self.theme_name == "windows":
            i = ANGLES.index(self.unit) if self.unit in ANGLES else 0
            self.state["angle_unit"] = ANGLES[(i + 1) % 3]
        else:
            self.state["angle_unit"] = "radians" if self.unit == "degrees" else "degrees"

    def _press_gnome(self, code: str) -> None:
        eq = self.equation
        if len(code) == 1 and code in "0123456789ABCDEF":
            if code in "ABCDEF" and self.base != 16:
                return
            eq.insert(code)
        elif code == "eq":
            self._solve()
        elif code == "clear":
            eq.clear()
        elif code == "back":
            eq.backspace()
        elif code == "memory":
            win = self.main_windows()[-1] if self.main_windows() else None
            if win is not None:
                self.variables_dialog(win)
        elif code in GNOME_INSERT:
            eq.insert(GNOME_INSERT[code])

    def _variables(self) -> dict[str, Decimal]:
        out = {"ans": self.equation.ans, **self.variables}
        if self.state.get("memory"):
            out["m"] = self.memory
        return out

    def _value(self) -> Decimal | None:
        """The value of GNOME's equation, or None when it has none."""
        try:
            v = evaluate(
                self.equation.equation,
                base=self.base,
                unit=self.unit,
                variables=self._variables(),
                rng=self.rng,
            )
        except CalcError as err:
            self.equation.error = str(err)
            return None
        return Decimal(int(v)) if self.mode == "programmer" else v

    def _solve(self) -> None:
        eq = self.equation
        if not eq.equation.strip():
            return
        v = self._value()
        if v is None:
            return
        self._record(eq.equation, v)
        eq.equation, eq.fresh, eq.ans = self.format(v), True, v

    def type_text(self, text: str) -> None:
        for ch in text:
            if self.gnome:
                self._type_gnome(ch)
            else:
                code = self._typed_code(ch)
                if code is not None and self._has_key(code):
                    self._press_keys(code)
        self.refresh()

    def _typed_code(self, ch: str) -> str | None:
        if ch.isdigit():
            return ch
        if ch.upper() in "ABCDEF" and self.base == 16:
            return ch.upper()
        if self.theme_name == "windows" and ch in WINDOWS_TYPED:
            return WINDOWS_TYPED[ch]
        return TYPED.get(ch)

    def _has_key(self, code: str) -> bool:
        """The keyboard reaches only what the current keypad has (no x^y in Basic)."""
        if len(code) == 1 and code.isdigit() or code in ("dot", "eq", "back", "clear"):
            return True
        rows = LAYOUTS[(self.theme_name, self.mode)]
        codes = {k if isinstance(k, str) else k[0] for row in rows for k in row}
        if self.theme_name == "windows" and self.mode == "scientific":
            codes |= {"sin", "cos", "tan"}  # the Trigonometry flyout
        return code in codes

    def _type_gnome(self, ch: str) -> None:
        if ch in "=\n":
            self._solve()
            return
        if self.base == 16 and ch in "abcdef":
            ch = ch.upper()
        if ch.isspace() and ch != " ":
            return
        self.equation.insert(SYMBOLS.get(ch, ch))

    def key(self, key: str, mods: frozenset[str], win: Window) -> bool:
        """Keys the keypad handles itself (the menus' shortcuts come first)."""
        look = self.theme_name
        if look == "windows" and mods == {"alt"} and key in ("1", "2", "4"):
            self.set_mode({"1": "basic", "2": "scientific", "4": "programmer"}[key])
            return True
        if look == "windows" and mods == {"mod"} and key in WINDOWS_MEMORY_KEYS:
            self.press(WINDOWS_MEMORY_KEYS[key])
            return True
        if "mod" in mods and key == "c":
            self.desktop.clipboard = self.state.get("display", "")
            return True
        if "mod" in mods and key == "v":
            self.type_text(self.desktop.clipboard.replace(",", ""))
            return True
        if mods - {"shift"}:
            return False
        named = {"enter": "eq", "backspace": "back", "escape": "clear", "delete": "ce"}
        if key in named:
            code = named[key]
            if code == "ce" and look != "windows":
                code = "clear"
            self.press(code)
            return True
        if key == "f9" and look == "windows":
            self.press("neg")
            return True
        shifted = {"5": "%", "8": "*", "=": "+", "6": "^", "9": "(", "0": ")", "1": "!"}
        if "shift" in mods and key in shifted:
            self.type_text(shifted[key])
            return True
        if len(key) == 1 or key == "space":
            self.type_text(" " if key == "space" else key)
            return True
        return False

    # ---------------------------------------------------------------- modes and settings

    def set_mode(self, mode: str) -> None:
        if mode not in MODES:
            return
        if mode != "programmer" and self.base != 10:
            self.set_base(10)
        if self.gnome:
            self.state["mode"] = mode
        else:
            v = self.engine.commit(self.base)
            e = self.engine
            e.nums, e.ops, e.expr = [], [], []
            self.state["mode"] = mode
            if mode == "programmer":
                e.show(Decimal(int(v)), "", True)
        self.second = False
        self.sync()
        self.refresh()

    def set_base(self, base: int) -> None:
        if base == self.state.get("base", 10):
            return
        if self.gnome:
            v = self._value() if self.equation.equation.strip() else None
            self.state["base"] = base
            if v is not None:
                self.equation.equation, self.equation.fresh = to_base(int(v), base), True
        else:
            v = self.engine.commit(self.base)
            self.state["base"] = base
            self.engine.show(Decimal(int(v)), "", True)
        self.refresh()

    def toggle_bit(self, bit: int) -> None:
        v = int(self.engine.commit(self.base)) ^ (1 << bit)
        self.engine.show(Decimal(v), "", True)
        self.engine.last = "fn"
        self.refresh()

    # ---------------------------------------------------------------- menus

    def menus(self, win: Window) -> list[Menu]:
        if win.is_dialog:
            return []
        names = MODE_NAMES[self.theme_name]
        if self.theme_name == "windows":
            return []  # Windows Calculator has no menu bar: its modes are in the ☰ pane
        modes = [
            MenuItem(
                names[m],
                action=(lambda m=m: self.set_mode(m)),
                shortcut=MODE_KEYS[self.theme_name][m],
                checked=self.mode == m,
            )
            for m in MODES
        ]
        if self.theme_name == "macos":
            view = Menu(
                "View",
                [
                    *modes,
                    MenuItem(
                        "Show Thousands Separators",
                        action=self._toggle_separators,
                        checked=self.separators,
                        separator_before=True,
                    ),
                    MenuItem(
                        "Hide History" if self.show_history else "Show History",
                        action=self._toggle_history,
                        shortcut=("mod", "shift", "h"),
                    ),
                ],
            )
            edit = Menu(
                "Edit",
                [
                    MenuItem("Copy", action=lambda: self.key("c", frozenset({"mod"}), win)),
                    MenuItem("Paste", action=lambda: self.key("v", frozenset({"mod"}), win)),
                ],
            )
            return [edit, view]
        modes.insert(2, MenuItem("Financial", enabled=False, shortcut=("mod", "f")))
        modes.append(MenuItem("Keyboard", enabled=False, shortcut=("mod", "k")))
        app = [
            MenuItem("Preferences", action=lambda: self.preferences_dialog(win)),
            MenuItem("Keyboard Shortcuts", enabled=False),
            MenuItem("About Calculator", enabled=False),
        ]
        return [Menu("Mode", modes), Menu("Calculator", app)]

    def _toggle_separators(self) -> None:
        self.separators = not self.separators
        self.refresh()

    def _toggle_history(self) -> None:
        self.show_history = not self.show_history
        self.sync()
        self.touch()

    def _nav_menu(self, win: Window) -> None:
        """Windows: the ☰ navigation pane (as a menu of calculators and converters)."""
        names = MODE_NAMES["windows"]
        items = [
            MenuItem(names[m], action=(lambda m=m: self.set_mode(m)), checked=self.mode == m)
            for m in ("basic", "scientific")
        ]
        items += [
            MenuItem("Graphing", enabled=False),
            MenuItem(
                names["programmer"],
                action=lambda: self.set_mode("programmer"),
                checked=self.mode == "programmer",
            ),
            MenuItem("Date calculation", enabled=False),
            MenuItem("Currency", enabled=False, separator_before=True),
            MenuItem("Volume", enabled=False),
            MenuItem("Length", enabled=False),
            MenuItem("Temperature", enabled=False),
        ]
        nav = win.widget("calc.nav")
        anchor = win.to_screen(Rect(nav.rect.x, nav.rect.bottom, 0, 0)) if nav else Rect(0, 0, 0, 0)
        self.desktop.open_popup(items, anchor, owner=win, popup_id="menu:nav")

    # ---------------------------------------------------------------- dialogs (GNOME)

    def preferences_dialog(self, win: Window) -> None:
        names = {"degrees": "Degrees", "radians": "Radians", "gradians": "Gradians"}

        def view(dlg: Window) -> Widget:
            c = dlg.content()
            dlg.data["cancel"] = lambda: dialogs.close_dialog(dlg)
            return Panel(
                "prefs",
                c,
                [
                    Label("prefs.angle_label", Rect(24, c.y + 20, 140, 28), "Angle units"),
                    Dropdown(
                        "prefs.angle",
                        Rect(180, c.y + 20, 200, 28),
                        list(names.values()),
                        names.get(self.unit, "Degrees"),
                        lambda v: self._set_unit(next(k for k, n in names.items() if n == v)),
                    ),
                    Toggle(
                        "prefs.separators",
                        Rect(24, c.y + 64, 356, 28),
                        "Show thousands separators",
                        self.separators,
                        lambda on: self._toggle_separators(),
                    ),
                    Label(
                        "prefs.hint",
                        Rect(24, c.y + 108, 356, 24),
                        "Changes apply at once; close this window when done.",
                        color=(120, 120, 128),
                        size=12,
                    ),
                ],
            )

        dialogs.open_dialog(win, "Preferences", (420, 220), view, {})

    def _set_unit(self, unit: str) -> None:
        self.state["angle_unit"] = unit
        self.touch()

    def variables_dialog(self, win: Window) -> None:
        """GNOME's memory button: store the current value in a named variable."""

        def store(dlg: Window) -> None:
            name = dlg.data["name"].strip()
            if not name.isalpha() or name.lower() in ("ans", "rand", "e", "pi"):
                return
            v = self._value() if self.equation.equation.strip() else self.equation.ans
            if v is None:
                return
            dialogs.close_dialog(dlg)
            if name == "m":
                self.state["memory"] = float(v)
            else:
                self.variables[name] = v
            self.refresh()

        def insert(dlg: Window, key: str) -> None:
            dialogs.close_dialog(dlg)
            self.equation.insert(key)
            self.refresh()

        def view(dlg: Window) -> Widget:
            c = dlg.content()
            dlg.data["cancel"] = lambda: dialogs.close_dialog(dlg)
            rows = [Row(k, [k, self.format(v)]) for k, v in sorted(self._variables().items())]
            return Panel(
                "vars",
                c,
                [
                    TextField(
                        "vars.name",
                        Rect(16, c.y + 14, c.w - 132, 28),
                        dlg.data["name"],
                        lambda t: dlg.data.__setitem__("name", t),
                        on_submit=lambda: store(dlg),
                        placeholder="Variable name",
                    ),
                    _button(
                        "vars.store", Rect(c.w - 108, c.y + 14, 92, 28), "Store", lambda: store(dlg)
                    ),
                    ListView(
                        "vars.list",
                        Rect(16, c.y + 56, c.w - 32, c.h - 72),
                        rows,
                        columns=[("Variable", 120), ("Value", 180)],
                        on_activate=lambda k: insert(dlg, k),
                    ),
                ],
            )

        dlg = dialogs.open_dialog(win, "Variables", (380, 300), view, {"name": ""})
        dlg.focus_id = "vars.name"

    # ---------------------------------------------------------------- view

    def build(self, win: Window) -> Widget:
        c = win.content()
        look = self.theme_name
        if win.focus_id is None:
            win.focus_id = "calc.keypad"
        children: list[Widget] = []
        body = c
        if look == "windows":
            side = Rect(c.right - 260, c.y, 260, c.h)
            children += self._windows_side(win, side)
            body = Rect(c.x, c.y, c.w - 260, c.h)
        if look == "macos" and self.show_history:
            side = Rect(c.right - 220, c.y, 220, c.h)
            children.append(
                self._history_list(Rect(side.x + 6, side.y + 30, side.w - 12, side.h - 40))
            )
            children.append(
                Label(
                    "calc.history_title",
                    Rect(side.x + 10, side.y + 6, 200, 22),
                    "History",
                    bold=True,
                )
            )
            body = Rect(c.x, c.y, c.w - 220, c.h)
        children += self._main_area(win, body)
        color = {"macos": (30, 30, 32), "windows": (243, 243, 243), "linux": (246, 245, 244)}[look]
        return Keypad("calc.keypad", c, children, self, color=color)

    def _main_area(self, win: Window, r: Rect) -> list[Widget]:
        look, mode = self.theme_name, self.mode
        out: list[Widget] = []
        y = r.y
        if look == "windows":
            out.append(
                _button("calc.nav", Rect(r.x + 8, y + 6, 36, 30), "☰", lambda: self._nav_menu(win))
            )
            out.append(
                Label(
                    "calc.mode_title",
                    Rect(r.x + 52, y + 6, 200, 30),
                    MODE_NAMES["windows"][mode],
                    bold=True,
                    size=17,
                )
            )
            y += 40
        disp_h = {"macos": 96, "windows": 110, "linux": 130}[look]
        out.append(self._display(Rect(r.x + 6, y + 4, r.w - 12, disp_h)))
        y += disp_h + 8
        if mode == "programmer":
            y = self._programmer_controls(win, r, y, out)
        if look == "windows":
            y = self._windows_extras(win, r, y, out)
        keys = Rect(r.x + 6, y, r.w - 12, r.bottom - y - 6)
        out.append(self._keypad(keys))
        return out

    def _display(self, r: Rect) -> Widget:
        look = self.theme_name
        bg, fg = DISPLAY_BG[look], DISPLAY_FG[look]
        muted = (150, 150, 156) if look == "macos" else (110, 110, 118)
        text = self.state.get("display", "")
        widgets: list[Widget] = []
        if look == "linux":
            history = self.state.get("history", [])[-3:]
            for i, item in enumerate(history):
                yy = r.y + 6 + i * 22
                widgets.append(
                    Label(
                        f"calc.past.{i}",
                        Rect(r.x + 10, yy, r.w - 20, 20),
                        item["expression"],
                        color=muted,
                        size=13,
                    )
                )
                widgets.append(
                    Label(
                        f"calc.past_result.{i}",
                        Rect(r.x + 10, yy, r.w - 20, 20),
                        self.format(Decimal(repr(item["result"]))),
                        color=muted,
                        size=13,
                        align="right",
                    )
                )
            status = self.equation.error or ""
            if status:
                widgets.append(
                    Label(
                        "calc.status",
                        Rect(r.x + 10, r.bottom - 22, r.w - 20, 18),
                        status,
                        color=(192, 28, 40),
                        size=12,
                    )
                )
        else:
            widgets.append(
                Label(
                    "calc.expr",
                    Rect(r.x + 10, r.y + 6, r.w - 20, 20),
                    self.engine.pending(),
                    color=muted,
                    size=13,
                    align="right",
                )
            )
        flags = []
        if self.mode == "scientific" and look == "macos" and self.unit == "radians":
            flags.append("Rad")
        if self.state.get("memory") and look != "linux":
            flags.append("M")
        if self.mode == "programmer" and self.base != 10 and look != "windows":
            flags.append(BASE_NAMES[self.base][:3].upper())
        if flags:
            widgets.append(
                Label(
                    "calc.flags",
                    Rect(r.x + 10, r.bottom - 26, 120, 20),
                    "  ".join(flags),
                    color=muted,
                    size=12,
                )
            )
        size = _fit_size(text, r.w - 24, 40 if look != "linux" else 30)
        value_y = r.bottom - line_height(size) - (30 if look == "linux" else 8)
        widgets.append(
            Label(
                "calc.display",
                Rect(r.x + 10, value_y, r.w - 20, line_height(size)),
                text,
                color=fg,
                size=size,
                align="right",
            )
        )
        return Panel(
            "calc.screen",
            r,
            widgets,
            color=bg,
            border=(200, 200, 204) if look == "linux" else None,
            radius=6,
        )

    def _key(self, code: str, r: Rect) -> Key:
        look = self.theme_name
        label = LOOK_LABELS.get(look, {}).get(code, LABELS.get(code, code))
        if look == "windows" and self.mode == "programmer":
            label = WINDOWS_PROGRAMMER_LABELS.get(code, label)
        if code == "clear" and look == "macos":
            label = "C" if self.engine.entry not in (None, "0") else "AC"
        if code == "angle":
            label = (
                WINDOWS_ANGLE[self.unit]
                if look == "windows"
                else ("Deg" if self.unit == "radians" else "Rad")
            )
        if self.second and code in INVERSE:
            label += "⁻¹"
        is_digit = len(code) == 1 and code in "0123456789ABCDEF"
        kind = "digit" if is_digit or code in ("dot", "00", "FF") else "fn"
        if code in ("add", "sub", "mul", "div", "eq"):
            kind = "op"
        if code == "eq" and look != "macos":
            kind = "eq"
        if code == "clear" and look == "linux":
            kind = "clear"
        if code == "2nd" and self.second:
            kind = "on"
        colors = KEY_COLORS[look][kind]
        enabled = True
        if len(code) == 1 and code in "ABCDEF":
            enabled = self.base == 16
        elif len(code) == 1 and code.isdigit():
            enabled = int(code) < self.base
        elif code == "dot":
            enabled = self.base == 10 and self.mode != "programmer"
        elif code in ("mc", "mr") and look == "windows":
            enabled = bool(self.state.get("memory"))
        return Key(
            f"key.{code}",
            r,
            label,
            lambda: self.press(code),
            colors,
            round_=look == "macos" and self.mode == "basic",
            enabled=enabled,
            size=18 if self.mode == "basic" else 14,
        )

    def _keypad(self, r: Rect) -> Widget:
        rows = LAYOUTS[(self.theme_name, self.mode)]
        if self.theme_name == "windows":
            rows = [self._windows_memory_row(), *rows]
        cols = max(sum(k[1] if isinstance(k, tuple) else 1 for k in row) for row in rows)
        kw, kh = r.w // cols, r.h // len(rows)
        keys: list[Widget] = []
        for i, row in enumerate(rows):
            x = r.x
            for k in row:
                code, span = (k, 1) if isinstance(k, str) else k
                width = (
                    r.w // len(row)
                    if len(row) < cols and all(isinstance(q, str) for q in row)
                    else kw * span
                )
                keys.append(self._key(code, Rect(x, r.y + i * kh, width, kh)))
                x += width
        pad = Panel("calc.keys", r, keys)
        # The keys draw only from their own fields: reuse their pixels while these hold.
        pad.cache_key = tuple(
            (k.id, k.label, k.colors, k.round_, k.size, k.enabled, k.rect) for k in keys
        )
        return pad

    def _windows_memory_row(self) -> list[str]:
        return ["ms"] if self.mode == "programmer" else ["mc", "mr", "mplus", "mminus", "ms"]

    def _windows_extras(self, win: Window, r: Rect, y: int, out: list[Widget]) -> int:
        if self.mode != "scientific":
            if self.mode == "programmer":
                out.append(
                    PassiveDropdown(
                        "calc.bitwise",
                        Rect(r.x + 8, y, 150, 28),
                        ["AND", "OR", "NOT", "NAND", "NOR", "XOR"],
                        "Bitwise",
                        self._bitwise,
                    )
                )
                return y + 34
            return y
        out.append(
            _button(
                "key.angle",
                Rect(r.x + 8, y, 70, 28),
                WINDOWS_ANGLE[self.unit],
                lambda: self.press("angle"),
            )
        )
        out.append(
            PassiveDropdown(
                "calc.trig",
                Rect(r.x + 86, y, 150, 28),
                ["sin", "cos", "tan", "sin⁻¹", "cos⁻¹", "tan⁻¹"],
                "Trigonometry",
                self._trig_flyout,
            )
        )
        out.append(
            PassiveDropdown(
                "calc.func",
                Rect(r.x + 244, y, 120, 28),
                ["|x|", "⌊x⌋", "⌈x⌉", "rand"],
                "Function",
                self._func_flyout,
            )
        )
        return y + 34

    def _trig_flyout(self, choice: str) -> None:
        name = {"sin⁻¹": "asin", "cos⁻¹": "acos", "tan⁻¹": "atan"}.get(choice, choice)
        self.engine.function(name, FUNCTIONS[name], self.base, self.unit, False)
        self.refresh()

    def _func_flyout(self, choice: str) -> None:
        name = {"|x|": "abs", "⌊x⌋": "floor", "⌈x⌉": "ceil", "rand": "rand"}[choice]
        self.engine.function(name, FUNCTIONS[name], self.base, self.unit, False)
        self.refresh()

    def _bitwise(self, choice: str) -> None:
        if choice == "NOT":
            self.engine.function("not", "NOT", self.base, self.unit, True)
        else:
            self.engine.operator(choice.lower(), self.base, False, True)
        self.refresh()

    def _programmer_controls(self, win: Window, r: Rect, y: int, out: list[Widget]) -> int:
        look = self.theme_name
        if look == "windows":
            value = self.engine.current(self.base) if self.engine.error is None else Decimal(0)
            for i, (base, name) in enumerate(WINDOWS_BASES):
                rr = Rect(r.x + 6, y + i * 26, r.w - 12, 26)
                sel = self.base == base
                text = to_base(int(value), base)
                if base == 10:
                    text = group_int(text)
                out.append(
                    BaseRow(
                        f"base.{name.lower()}",
                        rr,
                        [
                            Label(
                                f"base.{name.lower()}.name",
                                Rect(rr.x + 12, rr.y, 50, rr.h),
                                name,
                                bold=sel,
                                color=(0, 95, 184) if sel else None,
                            ),
                            Label(
                                f"base.{name.lower()}.value",
                                Rect(rr.x + 70, rr.y, rr.w - 80, rr.h),
                                text,
                                size=12,
                            ),
                        ],
                        lambda b=base: self.set_base(b),
                        color=(229, 241, 251) if sel else None,
                    )
                )
            return y + 4 * 26 + 6
        if look == "macos":
            for i, base in enumerate((8, 10, 16)):
                out.append(
                    Chip(
                        f"base.{base}",
                        Rect(r.x + 10 + i * 50, y, 46, 24),
                        str(base),
                        self.base == base,
                        lambda b=base: self.set_base(b),
                    )
                )
            value = 0 if self.engine.error else int(self.engine.current(self.base))
            for bit in range(32):
                row, col = divmod(31 - bit, 16)
                bx = r.x + 170 + col * 25 + (col // 4) * 6
                out.append(
                    Chip(
                        f"bit.{bit}",
                        Rect(bx, y + row * 22 - 2, 22, 20),
                        "1" if value >> bit & 1 else "0",
                        False,
                        lambda b=bit: self.toggle_bit(b),
                        size=11,
                    )
                )
            return y + 48
        out.append(Label("calc.base_label", Rect(r.x + 10, y, 60, 28), "Base"))
        out.append(
            PassiveDropdown(
                "calc.base",
                Rect(r.x + 60, y, 170, 28),
                list(BASE_NAMES.values()),
                BASE_NAMES[self.base],
                lambda name: self.set_base(next(b for b, n in BASE_NAMES.items() if n == name)),
            )
        )
        return y + 36

    def _windows_side(self, win: Window, side: Rect) -> list[Widget]:
        tab = win.data.get("side", "History")
        tabs = PassiveTabs(
            "calc.side",
            Rect(side.x, side.y + 6, side.w, 30),
            ["History", "Memory"],
            tab,
            lambda t: (win.data.__setitem__("side", t), self.touch()),
        )
        body = Rect(side.x + 6, side.y + 44, side.w - 12, side.h - 52)
        if tab == "Memory":
            memory = self.state.get("memory") or 0.0
            rows = [Row("m", [self.format(self.memory)])] if memory else []
            lst = PassiveList(
                "calc.memory",
                body,
                rows,
                row_height=40,
                empty_text="There's nothing saved in memory",
                on_activate=lambda k: self.press("mr"),
            )
        else:
            lst = self._history_list(body)
        return [
            Panel("calc.side_panel", side, [tabs, lst], color=(238, 238, 238)),
        ]

    def _history_list(self, r: Rect) -> Widget:
        history = self.state.get("history", [])
        rows = [
            Row(str(i), [f"{h['expression']} = {self.format(Decimal(repr(h['result'])))}"])
            for i, h in reversed(list(enumerate(history)))
        ]

        def recall(key: str) -> None:
            item = history[int(key)]
            self.engine.recall(Decimal(repr(item["result"])), self.base, False)
            self.refresh()

        return PassiveList(
            "calc.history",
            r,
            rows,
            row_height=30,
            on_select=recall,
            empty_text="There's no history yet",
        )

    # ---------------------------------------------------------------- oracle

    def oracle(self, task: Task, d: Driver) -> Iterator[Action]:
        p, tid = task.params, task.template_id
        steps: dict[str, Callable[[], Iterator[Action]]] = {
            "order_of_operations": lambda: self._order_of_operations(d, p),
            "receipt_total": lambda: self._typed(d, f"{p['p1']:.2f}+{p['p2']:.2f}+{p['p3']:.2f}="),
            "percent_of": lambda: self._typed(d, f"{p['base']}*{p['pct']}%="),
            "tip_total": lambda: self._typed(d, f"{p['bill']:.2f}+{p['tip']}%="),
            "split_bill": lambda: self._typed(d, f"{p['total']:.2f}/{p['people']}="),
            "sale_price": lambda: self._typed(d, f"{p['price']:.2f}-{p['discount']}%="),
            "percent_change": lambda: self._typed(
                d,
                f"{_num(p['change']['new'])}-{_num(p['change']['old'])}="
                f"/{_num(p['change']['old'])}*100=",
            ),
            "fahrenheit_to_celsius": lambda: self._typed(d, f"{_num(p['f'])}-32=*5/9="),
            "miles_to_km": lambda: self._typed(d, f"{_num(p['miles'])}*1.609344="),
            "square_root": lambda: self._square_root(d, p["sq"]["n"]),
            "power_scientific": lambda: self._power(d, p["pw"]["base"], p["pw"]["exp"]),
            "trig_degrees": lambda: self._trig(d, p["trig"]["fn"], p["trig"]["angle"]),
            "decimal_to_base": lambda: self._to_base(d, p["conv"]["dec"], p["conv"]["base"]),
            "to_decimal": lambda: self._from_base(d, p["num"]["text"]),
            "memory_store": lambda: self._memory_store(d, f"{_num(p['a'])}*{_num(p['b'])}="),
            "memory_accumulate": lambda: self._memory_sum(d, [p["x"], p["y"], p["z"]]),
            "switch_mode": lambda: self._switch_mode(d, p["mode"]["key"], p["start"]),
            "weekly_and_yearly_cost": lambda: self._typed(
                d, f"{p['cost']['per_day']:.2f}*7={p['cost']['per_day']:.2f}*365="
            ),
        }
        if tid not in steps:
            raise OracleError(f"calculator has no oracle for template {tid!r}")
        if d.mistake == "wrong_place" and not self._has_wrong_place(tid):
            d.mistake = "skip_commit"  # no other place for this result: leave it unfinished
        yield from steps[tid]()
        yield d.finish()

    def _has_wrong_place(self, template_id: str) -> bool:
        """Templates with a plausible 'right value, wrong place' ending: the wrong mode,
        angle unit or base, or (GNOME) the memory stored under another variable."""
        places = {"power_scientific", "decimal_to_base", "to_decimal", "switch_mode"}
        if self.theme_name != "macos":
            places.add("trig_degrees")  # gradians instead of degrees
        if self.gnome:
            places |= {"memory_store", "memory_accumulate"}
        return template_id in places

    # -- pieces

    def _front(self, d: Driver) -> Iterator[Action]:
        """The calculator in front, no dialog open, nothing pending on the display."""
        for dlg in [w for w in self.desktop.windows_of(self.app_id) if w.is_dialog]:
            yield from d.focus(dlg)
            yield d.keys("escape")
        yield from d.open_app(self.app_id)
        clean = self.equation.equation == "" if self.gnome else self.engine.idle
        if not clean:
            yield d.keys("escape")

    def _win(self) -> Window:
        return self.main_windows()[-1]

    def _commit(self, d: Driver, text: str) -> str:
        """Drop the final = when the near miss is leaving the calculation unfinished."""
        return text[:-1] if d.mistake == "skip_commit" and text.endswith("=") else text

    def _typed(self, d: Driver, text: str) -> Iterator[Action]:
        yield from self._front(d)
        yield d.type(self._commit(d, text))

    def _order_of_operations(self, d: Driver, p: dict[str, Any]) -> Iterator[Action]:
        yield from self._front(d)
        if self.theme_name == "windows" and self.mode == "basic":
            # Standard mode finishes each step at once: do the multiplication first.
            text = f"{p['b']}*{p['c']}+{p['a']}="
        else:
            text = f"{p['a']}+{p['b']}*{p['c']}="
        yield d.type(self._commit(d, text))

    def _mode(self, d: Driver, mode: str) -> Iterator[Action]:
        if self.mode == mode:
            return
        win = self._win()
        name = MODE_NAMES[self.theme_name][mode]
        if self.theme_name == "windows":
            yield from d.choose(win, "calc.nav", name)
        else:
            yield from d.menu(win, "View" if self.theme_name == "macos" else "Mode", name)

    def _click(self, d: Driver, code: str) -> Action:
        return d.click(self._win(), f"key.{code}")

    def _square_root(self, d: Driver, n: int) -> Iterator[Action]:
        yield from self._front(d)
        if self.theme_name == "macos":
            yield from self._mode(d, "scientific")  # √x is a Scientific key on macOS
        if self.gnome:
            yield self._click(d, "sqrt")
            yield d.type(self._commit(d, f"{n}="))
            return
        yield d.type(str(n))
        if d.mistake != "skip_commit":
            yield self._click(d, "sqrt")

    def _power(self, d: Driver, base: int, exp: int) -> Iterator[Action]:
        yield from self._front(d)
        if d.mistake == "wrong_place":  # the right number, worked out in Basic mode
            yield d.type("*".join([str(base)] * exp) + "=")
            return
        yield from self._mode(d, "scientific")
        yield d.type(str(base))
        yield self._click(d, "pow")
        yield d.type(self._commit(d, f"{exp}="))

    def _trig(self, d: Driver, fn: str, angle: int) -> Iterator[Action]:
        yield from self._front(d)
        yield from self._mode(d, "scientific")
        target = "gradians" if d.mistake == "wrong_place" else "degrees"
        if d.mistake != "skip_commit":
            yield from self._angle(d, target)
        code = {"sine": "sin", "cosine": "cos", "tangent": "tan"}[fn]
        win = self._win()
        if self.gnome:
            yield self._click(d, code)
            yield d.type(f"{angle}=")
        elif self.theme_name == "windows":
            yield d.type(str(angle))
            yield from d.choose(win, "calc.trig", code)
        else:
            if self.second:
                yield self._click(d, "2nd")
            yield d.type(str(angle))
            yield self._click(d, code)

    def _angle(self, d: Driver, unit: str) -> Iterator[Action]:
        win = self._win()
        if self.gnome:
            names = {"degrees": "Degrees", "radians": "Radians", "gradians": "Gradians"}
            yield from d.menu(win, "Calculator", "Preferences")
            dlg = d.dialog(win)
            if self.unit != unit:
                yield from d.choose(dlg, "prefs.angle", names[unit])
            yield d.keys("escape")
            return
        for _ in range(3):
            if self.unit == unit:
                return
            yield self._click(d, "angle")

    def _to_base(self, d: Driver, dec: int, base: int) -> Iterator[Action]:
        yield from self._front(d)
        yield from self._mode(d, "programmer")
        if self.base != 10:
            yield from self._base(d, 10)
        if d.mistake == "wrong_place":  # switch first, then type the decimal digits
            yield from self._base(d, base)
            yield d.type(str(dec))
            return
        yield d.type(str(dec))
        if d.mistake != "skip_commit":
            yield from self._base(d, base)

    def _base(self, d: Driver, base: int) -> Iterator[Action]:
        win = self._win()
        if self.theme_name == "windows":
            name = dict(WINDOWS_BASES)[base].lower()
            yield d.click(win, f"base.{name}")
        elif self.theme_name == "macos":
            if base == 2:
                raise OracleError("macOS Calculator has no binary display base")
            yield d.click(win, f"base.{base}")
        else:
            yield from d.choose(win, "calc.base", BASE_NAMES[base])

    def _from_base(self, d: Driver, text: str) -> Iterator[Action]:
        words = text.split()
        digits, kind = words[-1], words[-3]  # "the binary number 101101"
        base = {"binary": 2, "octal": 8, "hexadecimal": 16}[kind]
        yield from self._front(d)
        yield from self._mode(d, "programmer")
        if d.mistake == "wrong_place":  # the digits typed while the display is decimal
            if self.base != 10:
                yield from self._base(d, 10)
            yield d.type(digits)
            return
        if self.theme_name == "macos" and base == 2:
            # macOS shows no binary base: the bit row below the display sets each bit.
            if self.base != 10:
                yield from self._base(d, 10)
            bits = [i for i, ch in enumerate(reversed(digits)) if ch == "1"]
            if d.mistake == "skip_commit":
                bits = bits[:-1]
            for bit in bits:
                yield d.click(self._win(), f"bit.{bit}")
            return
        if self.base != base:
            yield from self._base(d, base)
        yield d.type(digits)
        if d.mistake != "skip_commit":
            yield from self._base(d, 10)

    def _memory_store(self, d: Driver, text: str) -> Iterator[Action]:
        yield from self._front(d)
        if self.theme_name != "windows":
            yield from self._mode(d, "scientific")  # the memory keys' mode
        yield d.type(text)
        yield from self._store(d)

    def _store(self, d: Driver) -> Iterator[Action]:
        if self.gnome:
            yield self._click(d, "memory")
            dlg = d.dialog(self._win())
            yield d.type("n" if d.mistake == "wrong_place" else "m")  # wrong place: variable n
            if d.mistake == "skip_commit":
                yield d.keys("escape")
            else:
                yield d.click(dlg, "vars.store")
            return
        if d.mistake != "skip_commit":
            yield self._click(d, "ms" if self.theme_name == "windows" else "mplus")

    def _memory_sum(self, d: Driver, values: list[float]) -> Iterator[Action]:
        yield from self._front(d)
        if self.theme_name != "windows":
            yield from self._mode(d, "scientific")
        if self.gnome:
            yield d.type("+".join(f"{v:.2f}" for v in values) + "=")
            yield from self._store(d)
            return
        for i, v in enumerate(values):
            yield d.type(f"{v:.2f}")
            if d.mistake == "skip_commit" and i == len(values) - 1:
                return
            yield self._click(d, "mplus")

    def _switch_mode(self, d: Driver, mode: str, start: str) -> Iterator[Action]:
        yield from self._front(d)
        if d.mistake == "wrong_place":
            mode = next(m for m in MODES if m not in (mode, start))
        if d.mistake == "skip_commit":  # open the mode menu, then leave it
            win = self._win()
            if self.theme_name == "windows":
                yield d.click(win, "calc.nav")
            elif self.theme_name == "macos":
                r = next((r for t, r in self.desktop.top_menu_titles() if t == "View"), None)
                if r is None:
                    raise OracleError("no View menu in the menu bar")
                yield d.click_at(*r.center)
            else:
                yield d.chrome(win, "menu")
            yield d.keys("escape")
            return
        yield from self._mode(d, mode)


class PassiveButton(Button):
    """A push button that leaves keyboard focus on the keypad."""

    focusable = False


def _button(id: str, rect: Rect, text: str, action: Callable[[], None]) -> Widget:
    return PassiveButton(id, rect, text, action)


def _num(v: float) -> str:
    """A slot value as a person types it: 98.6, 3.2, 1200 (no trailing .0)."""
    return f"{v:g}" if isinstance(v, float) else str(v)

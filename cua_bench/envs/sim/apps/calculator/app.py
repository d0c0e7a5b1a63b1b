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

``views`` draws the window, menus and dialog forms from this state; the two engines
(``keypress``, ``equation``) and ``arithmetic`` do the computing.
"""

from __future__ import annotations

import random
from decimal import Decimal, localcontext
from typing import Any

from cua_bench.envs.sim import dialogs
from cua_bench.envs.sim.apps.base import App
from cua_bench.envs.sim.apps.calculator import views
from cua_bench.envs.sim.apps.calculator.arithmetic import (
    BINARY,
    CTX,
    CalcError,
    format_decimal_places,
    format_number,
    to_base,
)
from cua_bench.envs.sim.apps.calculator.data import (
    ANGLES,
    FUNCTIONS,
    GNOME_INSERT,
    INVERSE,
    LAYOUTS,
    MODES,
    SEED_HISTORY,
    SIZES,
    TYPED,
    WINDOWS_MEMORY_KEYS,
    WINDOWS_TYPED,
)
from cua_bench.envs.sim.apps.calculator.equation import SYMBOLS, EquationEngine, evaluate
from cua_bench.envs.sim.apps.calculator.keypress import KeyEngine
from cua_bench.envs.sim.geometry import Rect
from cua_bench.envs.sim.widgets import Menu, Widget
from cua_bench.envs.sim.window import Window


class CalculatorApp(App):
    app_id = "calculator"
    icon_color = (255, 149, 0)
    icon_glyph = "="
    default_size = (264, 430)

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

    def all_variables(self) -> dict[str, Decimal]:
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
                variables=self.all_variables(),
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

    # ---------------------------------------------------------------- view settings

    def toggle_separators(self) -> None:
        self.separators = not self.separators
        self.refresh()

    def toggle_history(self) -> None:
        self.show_history = not self.show_history
        self.sync()
        self.touch()

    # ---------------------------------------------------------------- keypad flyouts and lists

    def trig_flyout(self, choice: str) -> None:
        name = {"sin⁻¹": "asin", "cos⁻¹": "acos", "tan⁻¹": "atan"}.get(choice, choice)
        self.engine.function(name, FUNCTIONS[name], self.base, self.unit, False)
        self.refresh()

    def func_flyout(self, choice: str) -> None:
        name = {"|x|": "abs", "⌊x⌋": "floor", "⌈x⌉": "ceil", "rand": "rand"}[choice]
        self.engine.function(name, FUNCTIONS[name], self.base, self.unit, False)
        self.refresh()

    def bitwise(self, choice: str) -> None:
        if choice == "NOT":
            self.engine.function("not", "NOT", self.base, self.unit, True)
        else:
            self.engine.operator(choice.lower(), self.base, False, True)
        self.refresh()

    def recall(self, value: Decimal) -> None:
        """A history entry picked: its result on the display."""
        self.engine.recall(value, self.base, False)
        self.refresh()

    # ---------------------------------------------------------------- dialogs (GNOME)

    def preferences_dialog(self, win: Window) -> None:
        dialogs.open_dialog(
            win, "Preferences", (420, 220), lambda dlg: views.preferences_view(self, dlg), {}
        )

    def set_unit(self, unit: str) -> None:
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

        dlg = dialogs.open_dialog(
            win,
            "Variables",
            (380, 300),
            lambda dlg: views.variables_view(self, dlg, store, insert),
            {"name": ""},
        )
        dlg.focus_id = "vars.name"

    # ---------------------------------------------------------------- view

    def menus(self, win: Window) -> list[Menu]:
        return [] if win.is_dialog else views.menus(self, win)

    def build(self, win: Window) -> Widget:
        return views.build(self, win)

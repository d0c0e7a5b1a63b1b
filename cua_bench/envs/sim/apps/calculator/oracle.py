"""How a person solves each template of ``tasks/templates/calculator.yaml``: by typing
the calculation on the keypad, and through each look's mode menu / ☰ pane, base and
angle controls, memory keys and GNOME's Preferences and Variables dialogs.

Near misses: 'skip_commit' leaves the calculation unfinished (no final =, the base not
switched back, the memory key not pressed); 'wrong_place' gets the right number in the
wrong place (another mode, angle unit or base, or GNOME's memory stored as variable n).
Templates without such a place make the 'skip_commit' mistake instead.
"""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

from cua_bench.envs.sim.apps.base import AppOracle
from cua_bench.envs.sim.apps.calculator.app import CalculatorApp
from cua_bench.envs.sim.apps.calculator.data import BASE_NAMES, MODE_NAMES, MODES, WINDOWS_BASES
from cua_bench.envs.sim.oracle import OracleError
from cua_bench.envs.sim.window import Window
from cua_bench.schema import Action

Steps = Iterator[Action]


class CalculatorOracle(AppOracle[CalculatorApp]):
    near_misses = ("skip_commit", "wrong_place")

    instead_of_wrong_place = "skip_commit"  # no other place for this result: leave it unfinished

    def has_wrong_place(self) -> bool:
        """Templates with a plausible 'right value, wrong place' ending: the wrong mode,
        angle unit or base, or (GNOME) the memory stored under another variable."""
        places = {"power_scientific", "decimal_to_base", "to_decimal", "switch_mode"}
        if self.app.theme_name != "macos":
            places.add("trig_degrees")  # gradians instead of degrees
        if self.app.gnome:
            places |= {"memory_store", "memory_accumulate"}
        return self.task.template_id in places

    # ---------------------------------------------------------------- templates

    def solve_order_of_operations(self, p: dict[str, Any]) -> Steps:
        yield from self._front()
        if self.app.theme_name == "windows" and self.app.mode == "basic":
            # Standard mode finishes each step at once: do the multiplication first.
            text = f"{p['b']}*{p['c']}+{p['a']}="
        else:
            text = f"{p['a']}+{p['b']}*{p['c']}="
        yield self.d.type(self._commit(text))

    def solve_receipt_total(self, p: dict[str, Any]) -> Steps:
        yield from self._typed(f"{p['p1']:.2f}+{p['p2']:.2f}+{p['p3']:.2f}=")

    def solve_percent_of(self, p: dict[str, Any]) -> Steps:
        yield from self._typed(f"{p['base']}*{p['pct']}%=")

    def solve_tip_total(self, p: dict[str, Any]) -> Steps:
        yield from self._typed(f"{p['bill']:.2f}+{p['tip']}%=")

    def solve_split_bill(self, p: dict[str, Any]) -> Steps:
        yield from self._typed(f"{p['total']:.2f}/{p['people']}=")

    def solve_sale_price(self, p: dict[str, Any]) -> Steps:
        yield from self._typed(f"{p['price']:.2f}-{p['discount']}%=")

    def solve_percent_change(self, p: dict[str, Any]) -> Steps:
        yield from self._typed(
            f"{_num(p['change']['new'])}-{_num(p['change']['old'])}="
            f"/{_num(p['change']['old'])}*100="
        )

    def solve_fahrenheit_to_celsius(self, p: dict[str, Any]) -> Steps:
        yield from self._typed(f"{_num(p['f'])}-32=*5/9=")

    def solve_miles_to_km(self, p: dict[str, Any]) -> Steps:
        yield from self._typed(f"{_num(p['miles'])}*1.609344=")

    def solve_weekly_and_yearly_cost(self, p: dict[str, Any]) -> Steps:
        yield from self._typed(f"{p['cost']['per_day']:.2f}*7={p['cost']['per_day']:.2f}*365=")

    def solve_square_root(self, p: dict[str, Any]) -> Steps:
        n = p["sq"]["n"]
        yield from self._front()
        if self.app.theme_name == "macos":
            yield from self._mode("scientific")  # √x is a Scientific key on macOS
        if self.app.gnome:
            yield self._click("sqrt")
            yield self.d.type(self._commit(f"{n}="))
            return
        yield self.d.type(str(n))
        if not self.skip_commit:
            yield self._click("sqrt")

    def solve_power_scientific(self, p: dict[str, Any]) -> Steps:
        base, exp = p["pw"]["base"], p["pw"]["exp"]
        yield from self._front()
        if self.wrong_place:  # the right number, worked out in Basic mode
            yield self.d.type("*".join([str(base)] * exp) + "=")
            return
        yield from self._mode("scientific")
        yield self.d.type(str(base))
        yield self._click("pow")
        yield self.d.type(self._commit(f"{exp}="))

    def solve_trig_degrees(self, p: dict[str, Any]) -> Steps:
        fn, angle = p["trig"]["fn"], p["trig"]["angle"]
        yield from self._front()
        yield from self._mode("scientific")
        target = "gradians" if self.wrong_place else "degrees"
        if not self.skip_commit:
            yield from self._angle(target)
        code = {"sine": "sin", "cosine": "cos", "tangent": "tan"}[fn]
        win = self._win()
        if self.app.gnome:
            yield self._click(code)
            yield self.d.type(f"{angle}=")
        elif self.app.theme_name == "windows":
            yield self.d.type(str(angle))
            yield from self.d.choose(win, "calc.trig", code)
        else:
            if self.app.second:
                yield self._click("2nd")
            yield self.d.type(str(angle))
            yield self._click(code)

    def solve_decimal_to_base(self, p: dict[str, Any]) -> Steps:
        dec, base = p["conv"]["dec"], p["conv"]["base"]
        yield from self._front()
        yield from self._mode("programmer")
        if self.app.base != 10:
            yield from self._base(10)
        if self.wrong_place:  # switch first, then type the decimal digits
            yield from self._base(base)
            yield self.d.type(str(dec))
            return
        yield self.d.type(str(dec))
        if not self.skip_commit:
            yield from self._base(base)

    def solve_to_decimal(self, p: dict[str, Any]) -> Steps:
        text = p["num"]["text"]
        words = text.split()
        digits, kind = words[-1], words[-3]  # "the binary number 101101"
        base = {"binary": 2, "octal": 8, "hexadecimal": 16}[kind]
        yield from self._front()
        yield from self._mode("programmer")
        if self.wrong_place:  # the digits typed while the display is decimal
            if self.app.base != 10:
                yield from self._base(10)
            yield self.d.type(digits)
            return
        if self.app.theme_name == "macos" and base == 2:
            # macOS shows no binary base: the bit row below the display sets each bit.
            if self.app.base != 10:
                yield from self._base(10)
            bits = [i for i, ch in enumerate(reversed(digits)) if ch == "1"]
            if self.skip_commit:
                bits = bits[:-1]
            for bit in bits:
                yield self.d.click(self._win(), f"bit.{bit}")
            return
        if self.app.base != base:
            yield from self._base(base)
        yield self.d.type(digits)
        if not self.skip_commit:
            yield from self._base(10)

    def solve_memory_store(self, p: dict[str, Any]) -> Steps:
        text = f"{_num(p['a'])}*{_num(p['b'])}="
        yield from self._front()
        if self.app.theme_name != "windows":
            yield from self._mode("scientific")  # the memory keys' mode
        yield self.d.type(text)
        yield from self._store()

    def solve_memory_accumulate(self, p: dict[str, Any]) -> Steps:
        values = [p["x"], p["y"], p["z"]]
        yield from self._front()
        if self.app.theme_name != "windows":
            yield from self._mode("scientific")
        if self.app.gnome:
            yield self.d.type("+".join(f"{v:.2f}" for v in values) + "=")
            yield from self._store()
            return
        for i, v in enumerate(values):
            yield self.d.type(f"{v:.2f}")
            if self.skip_commit and i == len(values) - 1:
                return
            yield self._click("mplus")

    def solve_switch_mode(self, p: dict[str, Any]) -> Steps:
        mode, start = p["mode"]["key"], p["start"]
        yield from self._front()
        if self.wrong_place:
            mode = next(m for m in MODES if m not in (mode, start))
        if self.skip_commit:  # open the mode menu, then leave it
            win = self._win()
            if self.app.theme_name == "windows":
                yield self.d.click(win, "calc.nav")
            elif self.app.theme_name == "macos":
                r = next((r for t, r in self.app.desktop.top_menu_titles() if t == "View"), None)
                if r is None:
                    raise OracleError("no View menu in the menu bar")
                yield self.d.click_at(*r.center)
            else:
                yield self.d.chrome(win, "menu")
            yield self.d.keys("escape")
            return
        yield from self._mode(mode)

    # ---------------------------------------------------------------- pieces

    def _front(self) -> Iterator[Action]:
        """The calculator in front, no dialog open, nothing pending on the display."""
        for dlg in [w for w in self.app.desktop.windows_of(self.app.app_id) if w.is_dialog]:
            yield from self.d.focus(dlg)
            yield self.d.keys("escape")
        yield from self.d.open_app(self.app.app_id)
        clean = self.app.equation.equation == "" if self.app.gnome else self.app.engine.idle
        if not clean:
            yield self.d.keys("escape")

    def _win(self) -> Window:
        return self.app.main_windows()[-1]

    def _commit(self, text: str) -> str:
        """Drop the final = when the near miss is leaving the calculation unfinished."""
        return text[:-1] if self.skip_commit and text.endswith("=") else text

    def _typed(self, text: str) -> Iterator[Action]:
        yield from self._front()
        yield self.d.type(self._commit(text))

    def _mode(self, mode: str) -> Iterator[Action]:
        if self.app.mode == mode:
            return
        win = self._win()
        name = MODE_NAMES[self.app.theme_name][mode]
        if self.app.theme_name == "windows":
            yield from self.d.choose(win, "calc.nav", name)
        else:
            yield from self.d.menu(win, "View" if self.app.theme_name == "macos" else "Mode", name)

    def _click(self, code: str) -> Action:
        return self.d.click(self._win(), f"key.{code}")

    def _angle(self, unit: str) -> Iterator[Action]:
        win = self._win()
        if self.app.gnome:
            names = {"degrees": "Degrees", "radians": "Radians", "gradians": "Gradians"}
            yield from self.d.menu(win, "Calculator", "Preferences")
            dlg = self.d.dialog(win)
            if self.app.unit != unit:
                yield from self.d.choose(dlg, "prefs.angle", names[unit])
            yield self.d.keys("escape")
            return
        for _ in range(3):
            if self.app.unit == unit:
                return
            yield self._click("angle")

    def _base(self, base: int) -> Iterator[Action]:
        win = self._win()
        if self.app.theme_name == "windows":
            name = dict(WINDOWS_BASES)[base].lower()
            yield self.d.click(win, f"base.{name}")
        elif self.app.theme_name == "macos":
            if base == 2:
                raise OracleError("macOS Calculator has no binary display base")
            yield self.d.click(win, f"base.{base}")
        else:
            yield from self.d.choose(win, "calc.base", BASE_NAMES[base])

    def _store(self) -> Iterator[Action]:
        if self.app.gnome:
            yield self._click("memory")
            dlg = self.d.dialog(self._win())
            yield self.d.type("n" if self.wrong_place else "m")  # wrong place: variable n
            if self.skip_commit:
                yield self.d.keys("escape")
            else:
                yield self.d.click(dlg, "vars.store")
            return
        if not self.skip_commit:
            yield self._click("ms" if self.app.theme_name == "windows" else "mplus")


def _num(v: float) -> str:
    """A slot value as a person types it: 98.6, 3.2, 1200 (no trailing .0)."""
    return f"{v:g}" if isinstance(v, float) else str(v)

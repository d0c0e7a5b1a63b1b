"""The key-press engine of the Calculator app (macOS Calculator, Windows Calculator): a
number is typed, operators are pressed, functions apply at once to the number shown.
With ``immediate`` (Windows Standard mode) every operator finishes the pending one, so
``2 + 3 × 4 =`` is 20; otherwise operators keep their precedence (14).
"""

from __future__ import annotations

import random
from decimal import Decimal, InvalidOperation, localcontext

from cua_bench.envs.sim.apps.calculator.arithmetic import (
    BINARY,
    CTX,
    DIGITS,
    CalcError,
    binary,
    format_number,
    group_int,
    parse_number,
    unary,
)


class KeyEngine:
    """macOS / Windows Calculator: state between key presses."""

    def __init__(self, rng: random.Random | None = None) -> None:
        self.rng = rng or random.Random(0)
        self.clear_all()

    def clear_all(self) -> None:
        self.value = Decimal(0)  # the number shown when nothing is being typed
        self.entry: str | None = None  # digits being typed, in the display base
        self.text = ""  # the current operand as the history will write it
        self.nums: list[Decimal] = []
        self.ops: list[str] = []  # pending operators and "(" markers
        self.expr: list[str] = []  # the calculation so far, for the history
        self.last = "clear"  # what the last key was: digit, op, eq, fn, mem, open, close
        self.repeat: tuple[str, Decimal] | None = None
        self.error: str | None = None

    @property
    def idle(self) -> bool:
        """Nothing pending and zero shown: the state right after AC / C."""
        return (
            not self.nums
            and not self.ops
            and self.entry is None
            and self.value == 0
            and self.error is None
        )

    def current(self, base: int) -> Decimal:
        return parse_number(self.entry, base) if self.entry is not None else self.value

    def show(self, v: Decimal, text: str, integer: bool) -> None:
        """Put a value on the display (not being typed); ``text`` is how history writes it."""
        self.value = Decimal(int(v)) if integer else v
        self.entry = None
        self.text = text

    # -- keys

    def digit(self, d: str, base: int, max_digits: int = 16) -> None:
        if self.error:
            self.clear_all()
        if d == "." and base != 10:
            return
        if d not in "." and DIGITS.index(d[0]) >= base:
            return
        if self.last == "eq":
            self.clear_all()
        entry = self.entry if self.entry is not None else ""
        if d == ".":
            if "." in entry:
                return
            entry = (entry or "0") + "."
        else:
            if sum(c.isalnum() for c in entry) + len(d) > max_digits:
                return
            entry = d if entry in ("0", "-0", "") else entry + d
            if entry.startswith("0") and len(entry) > 1 and entry[1] != ".":
                entry = entry.lstrip("0") or "0"
        self.entry = entry
        self.text = entry
        self.last = "digit"

    def backspace(self) -> None:
        if self.error:
            self.clear_all()
            return
        if self.entry is None:
            return
        entry = self.entry[:-1]
        self.entry = "0" if entry in ("", "-") else entry
        self.text = self.entry

    def clear_entry(self) -> None:
        if self.error:
            self.clear_all()
            return
        self.entry = "0"
        self.text = "0"
        self.last = "digit"

    def negate(self, base: int) -> None:
        if self.entry is not None:
            self.entry = self.entry[1:] if self.entry.startswith("-") else "-" + self.entry
            self.text = self.entry
            return
        self.show(-self.value, format_number(-self.value, base=base), False)
        self.last = "fn"

    def _reduce(self, prec: int, immediate: bool, right_assoc: bool = False) -> None:
        while self.ops and self.ops[-1] != "(":
            top = BINARY[self.ops[-1]][0]
            if not (immediate or top > prec or (top == prec and not right_assoc)):
                break
            op = self.ops.pop()
            b, a = self.nums.pop(), self.nums.pop()
            self.nums.append(binary(op, a, b))
            self.repeat = (op, b)

    def operator(self, op: str, base: int, immediate: bool, integer: bool) -> None:
        if self.error:
            return
        if self.last == "op" and self.ops and self.ops[-1] != "(":
            self.ops[-1] = op  # a second operator replaces the first
            self.expr[-1] = BINARY[op][1]
            return
        self.nums.append(self.current(base))
        if self.text:
            self.expr.append(self.text)
        self._guard(lambda: self._reduce(BINARY[op][0], immediate, op == "pow"))
        if self.error:
            return
        top = self.nums[-1]
        self.show(Decimal(int(top)) if integer else top, "", integer)
        self.ops.append(op)
        self.expr.append(BINARY[op][1])
        self.last = "op"

    def open_paren(self) -> None:
        if self.error:
            self.clear_all()
        if self.last == "eq":
            self.clear_all()
        self.ops.append("(")
        self.expr.append("(")
        self.entry, self.text = None, ""
        self.value = Decimal(0)
        self.last = "open"

    def close_paren(self, base: int, integer: bool) -> None:
        if self.error or "(" not in self.ops:
            return
        self.nums.append(self.current(base))
        if self.text:
            self.expr.append(self.text)
        self._guard(lambda: self._reduce(-1, True))
        if self.error:
            return
        self.ops.pop()
        self.expr.append(")")
        self.show(self.nums.pop(), "", integer)
        self.last = "close"

    def equals(self, base: int, immediate: bool, integer: bool) -> tuple[str, Decimal] | None:
        """Finish the calculation; returns (expression, result) for the history."""
        if self.error:
            self.clear_all()
            return None
        if not self.ops and self.last == "eq" and self.repeat:
            op, b = self.repeat
            a = self.value
            expression = (
                f"{format_number(a, base=base)} {BINARY[op][1]} {format_number(b, base=base)}"
            )
            result = self._guard(lambda: binary(op, a, b))
            if self.error:
                return None
            self.show(result, "", integer)
            return expression, self.value
        if not self.ops:
            had_fn = self.last == "fn" and bool(self.text) and "(" in self.text
            x = self.current(base)
            expression = self.text
            self.show(x, "", integer)
            self.last = "eq"
            return (expression, x) if had_fn else None
        self.nums.append(self.current(base))
        if self.text:
            self.expr.append(self.text)
        last_op = next((o for o in reversed(self.ops) if o != "("), None)
        last_operand = self.nums[-1]

        def finish() -> None:
            while self.ops:
                if self.ops[-1] == "(":
                    self.ops.pop()
                    self.expr.append(")")
                    continue
                self._reduce(-1, True)

        self._guard(finish)
        if self.error:
            return None
        result = self.nums.pop()
        result = Decimal(int(result)) if integer else result
        expression = " ".join(self.expr)
        self.nums, self.expr = [], []
        if last_op is not None:
            self.repeat = (last_op, last_operand)
        self.show(result, "", integer)
        self.last = "eq"
        return expression, result

    def percent(self, base: int, standalone_zero: bool) -> None:
        """x% : of the pending sum's left side after + or −, else x / 100."""
        if self.error:
            return
        x = self.current(base)
        with localcontext(CTX):
            if self.ops and self.ops[-1] in ("add", "sub") and self.nums:
                v = self.nums[-1] * x / 100
            elif self.ops and self.ops[-1] != "(":
                v = x / 100
            else:
                v = Decimal(0) if standalone_zero else x / 100
        self.show(v, format_number(v), False)
        self.last = "fn"

    def function(self, name: str, label: str, base: int, unit: str, integer: bool) -> None:
        if self.error:
            return
        x = self.current(base)
        shown = self.text or format_number(x, base=base)
        v = self._guard(lambda: unary(name, x, unit, self.rng))
        if self.error:
            return
        constant = name in ("pi", "e", "rand")
        self.show(v, format_number(v, base=base) if constant else f"{label}({shown})", integer)
        self.last = "fn"

    def recall(self, v: Decimal, base: int, integer: bool) -> None:
        if self.last == "eq":
            self.clear_all()
        self.show(v, format_number(v, base=base), integer)
        self.last = "fn"

    def commit(self, base: int) -> Decimal:
        """The number on the display as a value (memory keys, base changes)."""
        v = self.current(base)
        if self.entry is not None:
            self.show(v, self.entry, False)
        self.last = "mem" if self.last != "eq" else "eq"
        return v

    def _guard(self, fn):
        try:
            return fn()
        except (ArithmeticError, InvalidOperation, ValueError, OverflowError) as err:
            self.error = str(err) if isinstance(err, CalcError) else "Not a number"
            self.nums, self.ops, self.expr = [], [], []
            self.entry = None
            return Decimal(0)

    def display(self, base: int, digits: int, group: bool) -> str:
        if self.error:
            return self.error
        if self.entry is not None:
            return group_int(self.entry) if group and base == 10 else self.entry
        return format_number(self.value, base=base, digits=digits, group=group and base == 10)

    def pending(self) -> str:
        """The calculation typed so far, shown above the number (Windows, macOS)."""
        return " ".join(self.expr)

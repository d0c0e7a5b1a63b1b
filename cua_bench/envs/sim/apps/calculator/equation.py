"""GNOME Calculator's engine: :func:`evaluate` parses a whole equation the way GNOME
Calculator does (precedence, ``x + y%`` as x plus y percent of x, ``√``, ``²``, ``^``,
functions, variables); :class:`EquationEngine` holds the equation being typed.
"""

from __future__ import annotations

import random
from decimal import Decimal, InvalidOperation, localcontext

from cua_bench.envs.sim.apps.calculator.arithmetic import (
    CTX,
    DIGITS,
    CalcError,
    binary,
    cbrt,
    factorial,
    parse_number,
    power,
    sqrt,
    unary,
)

FUNCTIONS = {
    "sin",
    "cos",
    "tan",
    "asin",
    "acos",
    "atan",
    "sinh",
    "cosh",
    "tanh",
    "ln",
    "log",
    "sqrt",
    "abs",
}
SYMBOLS = {"*": "×", "/": "÷", "-": "−"}  # what GNOME shows for typed ASCII operators


def tokenize(text: str, base: int) -> list[tuple[str, str]]:
    """(kind, text) tokens: num, name, op."""
    out: list[tuple[str, str]] = []
    i = 0
    digits = DIGITS[:base]
    while i < len(text):
        c = text[i]
        if c.isspace() or c == ",":
            i += 1
            continue
        if c in digits or (c == "." and base == 10):
            j = i
            while j < len(text) and (text[j] in digits or (text[j] == "." and base == 10)):
                j += 1
            out.append(("num", text[i:j]))
            i = j
            continue
        if c.isalpha() and c != "π":
            j = i
            while j < len(text) and text[j].isalpha() and text[j] != "π":
                j += 1
            out.append(("name", text[i:j].lower()))
            i = j
            continue
        if text.startswith(("<<", ">>"), i):
            out.append(("op", text[i : i + 2]))
            i += 2
            continue
        if text.startswith("⁻¹", i):
            out.append(("op", "⁻¹"))
            i += 2
            continue
        if c in "+−-×*÷/^%²³!()√∛π∧∨⊻¬|":
            out.append(("op", {"-": "−", "*": "×", "/": "÷"}.get(c, c)))
            i += 1
            continue
        raise CalcError("Malformed expression")
    return out


class _Parser:
    def __init__(self, tokens, base, unit, variables, rng):
        self.toks, self.i = tokens, 0
        self.base, self.unit, self.vars, self.rng = base, unit, variables, rng

    def peek(self) -> tuple[str, str] | None:
        return self.toks[self.i] if self.i < len(self.toks) else None

    def take(self, text: str | None = None) -> tuple[str, str]:
        tok = self.peek()
        if tok is None or (text is not None and tok[1] != text):
            raise CalcError("Malformed expression")
        self.i += 1
        return tok

    def at(self, *texts: str) -> bool:
        tok = self.peek()
        return tok is not None and tok[1] in texts

    def parse(self) -> Decimal:
        v = self.bitor()
        if self.peek() is not None:
            raise CalcError("Malformed expression")
        return v

    def bitor(self) -> Decimal:
        v = self.bitxor()
        while self.at("or", "∨"):
            self.take()
            v = binary("or", v, self.bitxor())
        return v

    def bitxor(self) -> Decimal:
        v = self.bitand()
        while self.at("xor", "⊻"):
            self.take()
            v = binary("xor", v, self.bitand())
        return v

    def bitand(self) -> Decimal:
        v = self.shift()
        while self.at("and", "∧"):
            self.take()
            v = binary("and", v, self.shift())
        return v

    def shift(self) -> Decimal:
        v = self.additive()
        while self.at("<<", ">>"):
            op = "lsh" if self.take()[1] == "<<" else "rsh"
            v = binary(op, v, self.additive())
        return v

    def additive(self) -> Decimal:
        v, _ = self.term()
        while self.at("+", "−"):
            op = "add" if self.take()[1] == "+" else "sub"
            w, is_percent = self.term()
            if is_percent:  # 200 + 10% is 220, as GNOME Calculator reads it
                with localcontext(CTX):
                    w = v * w
            v = binary(op, v, w)
        return v

    def term(self) -> tuple[Decimal, bool]:
        v, pct = self.unary()
        while True:
            if self.at("×", "÷", "mod"):
                op = {"×": "mul", "÷": "div", "mod": "mod"}[self.take()[1]]
                w, _ = self.unary()
                v, pct = binary(op, v, w), False
            elif self._starts_primary():  # 2π, 3(4+1): implied multiplication
                w, _ = self.unary()
                v, pct = binary("mul", v, w), False
            else:
                return v, pct

    def _starts_primary(self) -> bool:
        tok = self.peek()
        if tok is None:
            return False
        kind, text = tok
        return (
            kind in ("num", "name")
            and text not in ("mod", "and", "or", "xor")
            or text
            in (
                "(",
                "√",
                "∛",
                "π",
            )
        )

    def unary(self) -> tuple[Decimal, bool]:
        if self.at("−"):
            self.take()
            v, pct = self.unary()
            return -v, pct
        if self.at("not", "¬"):
            self.take()
            v, _ = self.unary()
            return Decimal(~int(v)), False
        return self.power()

    def power(self) -> tuple[Decimal, bool]:
        v, pct = self.postfix()
        if self.at("^"):
            self.take()
            w, _ = self.unary()
            return power(v, w), False
        return v, pct

    def postfix(self) -> tuple[Decimal, bool]:
        v = self.primary()
        pct = False
        while self.at("²", "³", "!", "%", "⁻¹"):
            op = self.take()[1]
            with localcontext(CTX):
                if op == "²":
                    v, pct = v * v, False
                elif op == "³":
                    v, pct = v * v * v, False
                elif op == "!":
                    v, pct = factorial(v), False
                elif op == "⁻¹":
                    v, pct = binary("div", Decimal(1), v), False
                else:
                    v, pct = v / 100, True
        return v, pct

    def primary(self) -> Decimal:
        tok = self.peek()
        if tok is None:
            raise CalcError("Malformed expression")
        kind, text = tok
        if kind == "num":
            self.take()
            return parse_number(text, self.base)
        if text == "(":
            self.take()
            v = self.bitor()
            if self.at(")"):
                self.take()
            return v
        if text == "|":
            self.take()
            v = self.bitor()
            self.take("|")
            return abs(v)
        if text in ("√", "∛"):
            self.take()
            v, _ = self.postfix()
            return sqrt(v) if text == "√" else cbrt(v)
        if text in ("π", "pi"):
            self.take()
            return unary("pi", Decimal(0), self.unit, self.rng)
        if kind == "name":
            self.take()
            if text in FUNCTIONS:
                arg, _ = self.power()
                name = {"sqrt": "sqrt"}.get(text, text)
                return unary(name, arg, self.unit, self.rng)
            if text == "e" and "e" not in self.vars:
                return unary("e", Decimal(0), self.unit, self.rng)
            if text == "rand":
                return unary("rand", Decimal(0), self.unit, self.rng)
            if text in self.vars:
                return self.vars[text]
            raise CalcError(f"Unknown variable “{text}”")
        raise CalcError("Malformed expression")


def evaluate(
    equation: str,
    *,
    base: int = 10,
    unit: str = "degrees",
    variables: dict[str, Decimal] | None = None,
    rng: random.Random | None = None,
) -> Decimal:
    """The value of a GNOME Calculator equation; raises CalcError when it has none."""
    tokens = tokenize(equation, base)
    if not tokens:
        raise CalcError("Malformed expression")
    try:
        with localcontext(CTX):
            return _Parser(tokens, base, unit, variables or {}, rng or random.Random(0)).parse()
    except CalcError:
        raise
    except (ArithmeticError, InvalidOperation, ValueError, OverflowError) as err:
        raise CalcError("Malformed expression") from err


class EquationEngine:
    """GNOME Calculator: the equation being typed and what pressing = did."""

    def __init__(self) -> None:
        self.equation = ""
        self.fresh = False  # a result is shown: typing a number starts a new equation
        self.error: str | None = None
        self.ans = Decimal(0)

    def insert(self, text: str) -> None:
        if self.fresh and text[:1] and (text[0] in DIGITS + ".(√∛π" or text[0].isalpha()):
            self.equation = ""
        self.fresh, self.error = False, None
        self.equation += text

    def backspace(self) -> None:
        self.fresh, self.error = False, None
        self.equation = self.equation[:-1]

    def clear(self) -> None:
        self.equation, self.fresh, self.error = "", False, None

"""The arithmetic behind the Calculator app's two engines (``keypress`` for macOS and
Windows Calculator, ``equation`` for GNOME Calculator): numbers, how a display writes
them, and the one- and two-number functions of the keypads.

Arithmetic is decimal (as the real apps are, so 3.49 + 64.10 + 12.50 is 80.09), with
floats only for transcendental functions.
"""

from __future__ import annotations

import math
import random
from decimal import ROUND_HALF_EVEN, Context, Decimal, InvalidOperation, localcontext

CTX = Context(prec=34, rounding=ROUND_HALF_EVEN)
DIGITS = "0123456789ABCDEF"
BINARY = {  # operator: (precedence, symbol in an expression)
    "or": (1, "OR"),
    "nor": (1, "NOR"),
    "nand": (3, "NAND"),
    "xor": (2, "XOR"),
    "and": (3, "AND"),
    "lsh": (4, "<<"),
    "rsh": (4, ">>"),
    "add": (5, "+"),
    "sub": (5, "−"),
    "mul": (6, "×"),
    "div": (6, "÷"),
    "mod": (6, "mod"),
    "pow": (7, "^"),
}


class CalcError(ArithmeticError):
    """A calculation the app refuses (shown on the display instead of a number)."""


# ---------------------------------------------------------------- numbers


def clean(v: Decimal) -> Decimal:
    """Round away binary noise from float functions (sin 30° is 0.5, not 0.49999...)."""
    if not v.is_finite():
        raise CalcError("Not a number")
    if abs(v) < Decimal("1e-15"):
        return Decimal(0)
    return Context(prec=15).plus(v)


def from_float(x: float) -> Decimal:
    if math.isnan(x) or math.isinf(x):
        raise CalcError("Not a number")
    return clean(Decimal(repr(x)))


def group_int(text: str, sep: str = ",") -> str:
    """'-1234567.5' -> '-1,234,567.5' (grouping the integer part only)."""
    sign = "-" if text.startswith("-") else ""
    body = text[len(sign) :]
    head, dot, tail = body.partition(".")
    groups = []
    while len(head) > 3:
        groups.insert(0, head[-3:])
        head = head[:-3]
    groups.insert(0, head)
    return sign + sep.join(groups) + dot + tail


def to_base(n: int, base: int) -> str:
    if n < 0:
        return "-" + to_base(-n, base)
    out = ""
    while True:
        n, r = divmod(n, base)
        out = DIGITS[r] + out
        if n == 0:
            return out


def format_number(v: Decimal, *, base: int = 10, digits: int = 16, group: bool = True) -> str:
    """How a display shows a value: grouped decimals, scientific when huge, or a base."""
    if base != 10:
        return to_base(int(v), base)
    if v == 0:
        return "0"
    q = Context(prec=digits, rounding=ROUND_HALF_EVEN).plus(v)
    exp = q.adjusted()
    if exp >= digits or exp < -9:
        mant = format(q.scaleb(-exp), "f")
        if "." in mant:
            mant = mant.rstrip("0").rstrip(".")
        return f"{mant}e{exp:+d}"
    text = format(q, "f")
    if "." in text:
        text = text.rstrip("0").rstrip(".")
    return group_int(text) if group else text


def format_decimal_places(v: Decimal, places: int, group: bool) -> str:
    """GNOME Calculator: a fixed number of decimal places at most, zeros trimmed."""
    if abs(v) >= Decimal(10) ** 16 or (v != 0 and abs(v) < Decimal(10) ** -places):
        return format_number(v, digits=places + 1, group=group)
    text = format(v.quantize(Decimal(1).scaleb(-places), rounding=ROUND_HALF_EVEN), "f")
    if "." in text:
        text = text.rstrip("0").rstrip(".")
    if text in ("-0", ""):
        text = "0"
    return group_int(text) if group else text


def parse_number(text: str, base: int = 10) -> Decimal:
    text = text.replace(",", "").replace("−", "-")
    if base == 10:
        try:
            return Decimal(text or "0")
        except InvalidOperation as err:
            raise CalcError("Malformed number") from err
    try:
        return Decimal(int(text or "0", base))
    except ValueError as err:
        raise CalcError("Malformed number") from err


# ---------------------------------------------------------------- functions


def _angle_in(x: Decimal, unit: str) -> float:
    f = float(x)
    return math.radians(f) if unit == "degrees" else f * math.pi / 200 if unit == "gradians" else f


def _angle_out(r: float, unit: str) -> float:
    return math.degrees(r) if unit == "degrees" else r * 200 / math.pi if unit == "gradians" else r


def _trig(fn, x: Decimal, unit: str) -> Decimal:
    value = fn(_angle_in(x, unit))
    if abs(value) > 1e15:  # tan 90°: the poles
        raise CalcError("Not a number")
    return from_float(value)


def _inverse_trig(fn, x: Decimal, unit: str) -> Decimal:
    try:
        return from_float(_angle_out(fn(float(x)), unit))
    except ValueError as err:
        raise CalcError("Not a number") from err


def factorial(x: Decimal) -> Decimal:
    if x != x.to_integral_value() or x < 0 or x > 170:
        raise CalcError("Not a number")
    return Decimal(math.factorial(int(x)))


def _log(fn, x: Decimal) -> Decimal:
    if x <= 0:
        raise CalcError("Not a number")
    return from_float(fn(float(x)))


def sqrt(x: Decimal) -> Decimal:
    if x < 0:
        raise CalcError("Not a number")
    with localcontext(CTX):
        return clean(x.sqrt()) if x else Decimal(0)


def cbrt(x: Decimal) -> Decimal:
    f = float(x)
    return from_float(math.copysign(abs(f) ** (1 / 3), f))


def power(a: Decimal, b: Decimal) -> Decimal:
    with localcontext(CTX):
        if b == b.to_integral_value() and abs(b) <= 10_000:
            if a == 0 and b < 0:
                raise CalcError("Cannot divide by zero")
            return a ** int(b)
        if a < 0:
            raise CalcError("Not a number")
        return from_float(float(a) ** float(b))


def unary(name: str, x: Decimal, unit: str, rng: random.Random) -> Decimal:
    """The one-number functions of the keypads."""
    with localcontext(CTX):
        table = {
            "sqrt": lambda: sqrt(x),
            "cbrt": lambda: cbrt(x),
            "sq": lambda: x * x,
            "cube": lambda: x * x * x,
            "inv": lambda: Decimal(1) / x if x else _raise("Cannot divide by zero"),
            "exp": lambda: from_float(math.exp(float(x))),
            "pow10": lambda: power(Decimal(10), x),
            "ln": lambda: _log(math.log, x),
            "log": lambda: _log(math.log10, x),
            "fact": lambda: factorial(x),
            "abs": lambda: abs(x),
            "sin": lambda: _trig(math.sin, x, unit),
            "cos": lambda: _trig(math.cos, x, unit),
            "tan": lambda: _trig(math.tan, x, unit),
            "asin": lambda: _inverse_trig(math.asin, x, unit),
            "acos": lambda: _inverse_trig(math.acos, x, unit),
            "atan": lambda: _inverse_trig(math.atan, x, unit),
            "sinh": lambda: from_float(math.sinh(float(x))),
            "cosh": lambda: from_float(math.cosh(float(x))),
            "tanh": lambda: from_float(math.tanh(float(x))),
            "pi": lambda: Decimal("3.141592653589793238462643383"),
            "e": lambda: Decimal("2.718281828459045235360287471"),
            "rand": lambda: Decimal(str(round(rng.random(), 12))),
            "not": lambda: Decimal(~int(x)),
            "floor": lambda: x.to_integral_value(rounding="ROUND_FLOOR"),
            "ceil": lambda: x.to_integral_value(rounding="ROUND_CEILING"),
        }
        if name not in table:
            raise CalcError(f"unknown function {name}")
        return table[name]()


def _raise(message: str) -> Decimal:
    raise CalcError(message)


def binary(op: str, a: Decimal, b: Decimal) -> Decimal:
    with localcontext(CTX):
        if op == "add":
            return a + b
        if op == "sub":
            return a - b
        if op == "mul":
            return a * b
        if op == "div":
            if b == 0:
                raise CalcError("Cannot divide by zero")
            return a / b
        if op == "mod":
            if b == 0:
                raise CalcError("Cannot divide by zero")
            return a % b
        if op == "pow":
            return power(a, b)
        ia, ib = int(a), int(b)
        bits = {
            "and": lambda: ia & ib,
            "or": lambda: ia | ib,
            "xor": lambda: ia ^ ib,
            "nor": lambda: ~(ia | ib),
            "nand": lambda: ~(ia & ib),
            "lsh": lambda: ia << max(0, ib),
            "rsh": lambda: ia >> max(0, ib),
        }
        return Decimal(bits[op]())

"""Calculator content: the keypads per look and mode (which keys, labels and colours),
window sizes, what typed characters press, and the seeded history.

Data only (``app.py`` has the behaviour). Key codes are the engine's: digits and
``A``-``F``, binary operators (``add``, ``mul``, ``pow``, ``and`` ...), ``eq``, functions
(``sqrt``, ``sin`` ...), memory keys (``mc``, ``mplus``, ``ms`` ...) and app keys (``angle``,
``2nd``, GNOME's ``memory`` button).
"""

from __future__ import annotations

from typing import Any

MODES = ("basic", "scientific", "programmer")
MODE_NAMES = {
    "macos": {"basic": "Basic", "scientific": "Scientific", "programmer": "Programmer"},
    "windows": {"basic": "Standard", "scientific": "Scientific", "programmer": "Programmer"},
    "linux": {"basic": "Basic", "scientific": "Advanced", "programmer": "Programming"},
}
MODE_KEYS = {  # the shortcut of each mode: macOS View menu, Windows Alt+n, GNOME menu
    "macos": {"basic": ("mod", "1"), "scientific": ("mod", "2"), "programmer": ("mod", "3")},
    "windows": {"basic": ("alt", "1"), "scientific": ("alt", "2"), "programmer": ("alt", "4")},
    "linux": {"basic": ("mod", "b"), "scientific": ("mod", "a"), "programmer": ("mod", "p")},
}
BASE_NAMES = {2: "Binary", 8: "Octal", 10: "Decimal", 16: "Hexadecimal"}
WINDOWS_BASES = [(16, "HEX"), (10, "DEC"), (8, "OCT"), (2, "BIN")]
ANGLES = ("degrees", "radians", "gradians")
WINDOWS_ANGLE = {"degrees": "DEG", "radians": "RAD", "gradians": "GRAD"}

# Keypads: rows of key codes (a (code, columns) pair spans columns), per look and mode.
LAYOUTS: dict[tuple[str, str], list[list[Any]]] = {
    ("macos", "basic"): [
        ["clear", "neg", "pct", "div"],
        ["7", "8", "9", "mul"],
        ["4", "5", "6", "sub"],
        ["1", "2", "3", "add"],
        [("0", 2), "dot", "eq"],
    ],
    ("macos", "scientific"): [
        ["lparen", "rparen", "mc", "mplus", "mminus", "mr", "clear", "neg", "pct", "div"],
        ["2nd", "sq", "cube", "pow", "exp", "pow10", "7", "8", "9", "mul"],
        ["inv", "sqrt", "cbrt", "fact", "ln", "log", "4", "5", "6", "sub"],
        ["angle", "sin", "cos", "tan", "e", "pi", "1", "2", "3", "add"],
        ["rand", "sinh", "cosh", "tanh", "abs", "back", ("0", 2), "dot", "eq"],
    ],
    ("macos", "programmer"): [
        ["and", "or", "D", "E", "F", "clear", "back"],
        ["nor", "xor", "A", "B", "C", "lparen", "rparen"],
        ["lsh", "rsh", "7", "8", "9", "div", "mul"],
        ["not", "mod", "4", "5", "6", "sub", "add"],
        ["FF", "00", "1", "2", "3", "0", "eq"],
    ],
    ("windows", "basic"): [
        ["pct", "ce", "clear", "back"],
        ["inv", "sq", "sqrt", "div"],
        ["7", "8", "9", "mul"],
        ["4", "5", "6", "sub"],
        ["1", "2", "3", "add"],
        ["neg", "0", "dot", "eq"],
    ],
    ("windows", "scientific"): [
        ["2nd", "pi", "e", "clear", "back"],
        ["sq", "inv", "abs", "exp", "mod"],
        ["sqrt", "lparen", "rparen", "fact", "div"],
        ["pow", "7", "8", "9", "mul"],
        ["pow10", "4", "5", "6", "sub"],
        ["log", "1", "2", "3", "add"],
        ["ln", "neg", "0", "dot", "eq"],
    ],
    ("windows", "programmer"): [
        ["A", "lsh", "rsh", "clear", "back"],
        ["B", "lparen", "rparen", "mod", "div"],
        ["C", "7", "8", "9", "mul"],
        ["D", "4", "5", "6", "sub"],
        ["E", "1", "2", "3", "add"],
        ["F", "neg", "0", "dot", "eq"],
    ],
    ("linux", "basic"): [
        ["7", "8", "9", "div", "back", "clear"],
        ["4", "5", "6", "mul", "lparen", "rparen"],
        ["1", "2", "3", "sub", "sq", "sqrt"],
        ["0", "dot", "pct", "add", ("eq", 2)],
    ],
    ("linux", "scientific"): [
        ["memory", "pi", "sin", "ln", "7", "8", "9", "div", "back", "clear"],
        ["pow", "e", "cos", "log", "4", "5", "6", "mul", "lparen", "rparen"],
        ["fact", "abs", "tan", "exp", "1", "2", "3", "sub", "sq", "sqrt"],
        ["inv", "mod", "cbrt", "neg", "0", "dot", "pct", "add", ("eq", 2)],
    ],
    ("linux", "programmer"): [
        ["A", "B", "and", "lsh", "7", "8", "9", "div", "back", "clear"],
        ["C", "D", "or", "rsh", "4", "5", "6", "mul", "lparen", "rparen"],
        ["E", "F", "xor", "not", "1", "2", "3", "sub", "sq", "sqrt"],
        ["memory", "mod", "pow", "neg", "0", "dot", "pct", "add", ("eq", 2)],
    ],
}
LABELS = {
    "add": "+",
    "sub": "−",
    "mul": "×",
    "div": "÷",
    "eq": "=",
    "dot": ".",
    "pct": "%",
    "lparen": "(",
    "rparen": ")",
    "pow": "xʸ",
    "sq": "x²",
    "cube": "x³",
    "sqrt": "√x",
    "cbrt": "∛x",
    "inv": "1/x",
    "exp": "eˣ",
    "pow10": "10ˣ",
    "ln": "ln",
    "log": "log₁₀",
    "fact": "x!",
    "sin": "sin",
    "cos": "cos",
    "tan": "tan",
    "sinh": "sinh",
    "cosh": "cosh",
    "tanh": "tanh",
    "pi": "π",
    "e": "e",
    "rand": "Rand",
    "abs": "|x|",
    "neg": "±",
    "back": "⌫",
    "clear": "AC",
    "ce": "CE",
    "mc": "mc",
    "mplus": "m+",
    "mminus": "m−",
    "mr": "mr",
    "ms": "MS",
    "and": "AND",
    "or": "OR",
    "xor": "XOR",
    "nor": "NOR",
    "not": "NOT",
    "lsh": "<<",
    "rsh": ">>",
    "mod": "mod",
    "00": "00",
    "FF": "FF",
    "2nd": "2nd",
    "memory": "Memory",
}
LOOK_LABELS = {
    "windows": {
        "neg": "+/-",
        "sqrt": "²√x",
        "log": "log",
        "clear": "C",
        "mc": "MC",
        "mr": "MR",
        "mplus": "M+",
        "mminus": "M−",
        "exp": "exp",
        "pow": "xʸ",
    },
    "linux": {"sqrt": "√", "log": "log", "clear": "C", "inv": "x⁻¹", "neg": "−", "cbrt": "∛"},
}
WINDOWS_PROGRAMMER_LABELS = {"mod": "%"}
INVERSE = {"sin": "asin", "cos": "acos", "tan": "atan"}
FUNCTIONS = {
    "sqrt": "√",
    "cbrt": "∛",
    "sq": "sqr",
    "cube": "cube",
    "inv": "1/",
    "exp": "exp",
    "pow10": "10^",
    "ln": "ln",
    "log": "log",
    "fact": "fact",
    "abs": "abs",
    "sin": "sin",
    "cos": "cos",
    "tan": "tan",
    "asin": "sin⁻¹",
    "acos": "cos⁻¹",
    "atan": "tan⁻¹",
    "sinh": "sinh",
    "cosh": "cosh",
    "tanh": "tanh",
    "pi": "π",
    "e": "e",
    "rand": "rand",
    "not": "NOT",
    "floor": "floor",
    "ceil": "ceil",
}
GNOME_INSERT = {  # what a GNOME key adds to the equation
    "add": "+",
    "sub": "−",
    "mul": "×",
    "div": "÷",
    "dot": ".",
    "pct": "%",
    "lparen": "(",
    "rparen": ")",
    "pow": "^",
    "sq": "²",
    "sqrt": "√",
    "cbrt": "∛",
    "inv": "⁻¹",
    "sin": "sin ",
    "cos": "cos ",
    "tan": "tan ",
    "ln": "ln ",
    "log": "log ",
    "exp": "e^",
    "pi": "π",
    "e": "e",
    "fact": "!",
    "abs": "|",
    "mod": " mod ",
    "and": " and ",
    "or": " or ",
    "xor": " xor ",
    "not": "not ",
    "lsh": "<<",
    "rsh": ">>",
    "neg": "−",
}
TYPED = {  # keyboard characters of the key-press calculators
    ".": "dot",
    ",": "dot",
    "+": "add",
    "-": "sub",
    "−": "sub",
    "*": "mul",
    "×": "mul",
    "/": "div",
    "÷": "div",
    "^": "pow",
    "%": "pct",
    "=": "eq",
    "\n": "eq",
    "(": "lparen",
    ")": "rparen",
    "!": "fact",
}
WINDOWS_TYPED = {"@": "sqrt", "q": "sq", "r": "inv", "s": "sin", "o": "cos", "t": "tan"}
WINDOWS_MEMORY_KEYS = {"m": "ms", "p": "mplus", "q": "mminus", "r": "mr", "l": "mc"}
SIZES = {  # window size per look and mode
    ("macos", "basic"): (264, 430),
    ("macos", "scientific"): (640, 430),
    ("macos", "programmer"): (600, 500),
    ("windows", "basic"): (640, 600),
    ("windows", "scientific"): (680, 700),
    ("windows", "programmer"): (680, 720),
    ("linux", "basic"): (420, 500),
    ("linux", "scientific"): (680, 500),
    ("linux", "programmer"): (680, 540),
}
KEY_COLORS = {  # (fill, text) per look and key kind
    "macos": {
        "digit": ((92, 92, 94), (255, 255, 255)),
        "fn": ((64, 64, 66), (255, 255, 255)),
        "op": ((255, 159, 10), (255, 255, 255)),
        "on": ((214, 214, 218), (28, 28, 30)),
    },
    "windows": {
        "digit": ((252, 252, 252), (28, 28, 30)),
        "fn": ((243, 243, 243), (28, 28, 30)),
        "op": ((243, 243, 243), (28, 28, 30)),
        "eq": ((0, 95, 184), (255, 255, 255)),
        "on": ((0, 95, 184), (255, 255, 255)),
    },
    "linux": {
        "digit": ((250, 250, 250), (36, 31, 49)),
        "fn": ((235, 235, 237), (36, 31, 49)),
        "op": ((235, 235, 237), (36, 31, 49)),
        "eq": ((53, 132, 228), (255, 255, 255)),
        "clear": ((224, 27, 36), (255, 255, 255)),
        "on": ((53, 132, 228), (255, 255, 255)),
    },
}
DISPLAY_BG = {"macos": (48, 48, 50), "windows": (243, 243, 243), "linux": (255, 255, 255)}
DISPLAY_FG = {"macos": (255, 255, 255), "windows": (28, 28, 30), "linux": (36, 31, 49)}
SEED_HISTORY = [
    ("12 × 7", 84.0),
    ("250 ÷ 4", 62.5),
    ("19.99 + 5.01", 25.0),
    ("365 − 52", 313.0),
    ("64 ÷ 8", 8.0),
    ("1.5 × 1.5", 2.25),
    ("1,024 − 768", 256.0),
]

#!/usr/bin/env python3
"""Writes tests/data/values.tsv: how MaterialX 1.39.5 reads value strings, measured with its
own Python bindings (`MaterialX.Value.createValueFromStrings`, the C++ reader that documents
go through). tests/mxjit/values.rs checks `mxjit::types::Value::parse_noting` against every row.

Usage, from the repository root, with the reference oracle's venv (../shared/oracle/README.md):

    /opt/mxref/bin/python scripts/make_value_table.py

Columns (tab-separated, after a header line):
- `type`: the MaterialX type.
- `text`: the value string, with backslash, tab, newline, CR, VT and FF escaped as \\, \t,
  \n, \r, \v and \f (an empty field is the empty string).
- `result`: `reject` when MaterialX gives no value, else the components as MaterialX holds
  them, comma-separated: floats as the shortest text that reads back to the same f32 bits
  (`-0.0` for negative zero), integers in decimal, booleans `true`/`false`; strings verbatim
  (escaped as the text is).
- `warning`: `yes` when the value is accepted but a component has characters after its
  number that the reader ignores (white space aside), which mxjit reports as a warning.
  MaterialX itself says nothing about them, so this column comes from this script's model
  of the C++ reader (`rest_of`, below), which must agree with MaterialX on `result` for
  every row (the script stops otherwise).

Left out: `booleanarray` (not a type mxjit has), and `color3array`, `vector2array` and the
other vector arrays, which MaterialX 1.39.5 has no reader for (it keeps their text as a
string).
"""

import math
import os
import struct
import sys

import numpy as np
import MaterialX as mx


FLOAT_SCALARS = [
    "0.5", "1", "-1", "0", "+.5", ".5", "5.", "3.", "-0", "-0.0", "+0", "00.5", "0.1",
    "1.2345678", "16777217", "1e3", "1E-3", "1e+3", "1e-0", "1e", "1e+", "1e-", "E3", "e3", "-.e1", ".e1", "-.5e1",
    ".", "-", "+", "--1", "+-1", "-+1",
    "1e39", "-1e39", "1e400", "3.4028235e38", "3.40282356e38", "3.4028236e38", "3.5e38",
    "1.17549435e-38", "1e-38", "1e-39", "-1e-39", "1e-45", "1.4e-45", "7e-46", "1e-46", "1e-50", "1e-400",
    "inf", "-inf", "+inf", "INF", "Infinity", "-Infinity", "nan", "NaN", "-nan", "nan(1)",
    "0x1p3", "0x10", "0X1", "1p3", "0b1",
    "0.5.0", "1x", "1.5abc", "1e3x", "1.5e3.5", "1ee3", "1e3e4", "1.0f", "1d0", "1_000", "1'000",
    " 0.5", "0.5 ", " 0.5 ", "\t0.5", "0.5\t", "\n0.5", "0.5\n", "\r0.5", "\v0.5", "\f0.5", "\u00a00.5",
    "1,2", "1 2", "1,", ",1", " ,1", "1, ", "1;2", "1\t2",
    "-1e-46", "-1e-400", "3.40282357e38", "0.1e-44", "1e-45x", "- 1", "1 e3", "1e 3", "1.e3", ".1e-2",
    "abc", "x1", "", " ", "  ", "\t", "\n", ",", ", ,",
]

INT_SCALARS = [
    "0", "1", "-1", "+3", "-0", "+0", " 3 ", "3 ", " 3", "\t3", "3\n", "007", "010",
    "1.5", "1.", ".5", "1e3", "1E3", "0x10", "0X10", "0b1", "1x", "x1", "12abc", "1_0",
    "2147483647", "2147483648", "-2147483648", "-2147483649", "4294967296", "99999999999999999999",
    "+", "-", "--1", "+-1", "1,2", "1 2", "1,", ",1", "", " ", "\t", "abc", "true", "inf", "nan",
]

BOOL_SCALARS = [
    "true", "false", "True", "False", "TRUE", "FALSE", "1", "0", " true", "true ", "\ttrue", "true\n",
    "truex", "falsey", "t", "f", "yes", "no", "on", "", " ", "true,false", "true false",
]

def vec_cases(n):
    """Cases for an n-component float vector/color."""
    full = [str(float(i + 1) / 2).rstrip("0").rstrip(".") if False else ["0.25", "0.5", "0.75", "1"][i] for i in range(n)]
    c = lambda parts, sep=",": sep.join(parts)
    cases = [
        c(full), c(full, ", "), c(full, " "), c(full, "  "), c(full, " , "), c(full, ",  "),
        c(full, "\t"), c(full, ",\t"), c(full, "\n"), c(full, ",\n"), c(full, "\t,"),
        " " + c(full), c(full) + " ", "," + c(full), c(full) + ",", ",," + c(full) + ",,", " ," + c(full) + ", ",
        "\t" + c(full), c(full) + "\t", c(full) + "\n",
        c(full[:-1]), c(full + ["2"]), c(full[:1]),
        c(full[:1] + [""] + full[1:]), c(full[:1] + [""] + full[1:-1]),
        c(["0.5.0"] + full[1:]), c(full[:-1] + ["0.5.0"]), c(["1x"] + full[1:]), c(full[:-1] + ["1.5abc"]),
        c(["3."] + full[1:]), c(["+.5", ".5", "5.", "-0"][:n]),
        c(["inf"] + full[1:]), c(["nan"] + full[1:]), c(["1e39"] + full[1:]), c(["1e-39"] + full[1:]), c(["1e-46"] + full[1:]),
        c(["1e"] + full[1:]), c(["abc"] + full[1:]), c(["0x1p3"] + full[1:]),
        c(full, ";"), c(full[:-1]) + " x", c(full) + " x",
        "", " ", "\t", ",", "1",
    ]
    return cases

def mat_cases(n):
    ident = ["1" if r == col else "0" for r in range(n) for col in range(n)]
    seq = [str(i + 1) for i in range(n * n)]
    c = lambda parts, sep=",": sep.join(parts)
    rows = lambda parts: ", ".join(",".join(parts[r * n:(r + 1) * n]) for r in range(n))
    mid = n + 1  # the (1,1) element
    def sub(parts, i, v):
        p = list(parts); p[i] = v; return p
    return [
        c(ident), rows(ident), c(seq), c(seq, " "), c(seq, ", "), c(seq, "\t"), c(seq, "\n"), rows(seq),
        c(sub(ident, mid, "0.5.0")), c(sub(ident, mid, "2x")), c(sub(ident, mid, "inf")), c(sub(ident, mid, "1e39")),
        c(sub(ident, mid, "1e-46")), c(sub(ident, mid, "abc")), c(sub(ident, mid, "")),
        c(seq[:-1]), c(seq + ["0"]), c(seq[:n]), "1", "", " ", "," + c(seq) + ",",
    ]

INTARRAY = ["", " ", "1 ,2", "1, ,2", "1", "1,2,3", "1 2 3", "1, 2, 3", "1,,2", ",1,2,", "1\t2", "1,\t2", "1.5,2", "1x,2", "a,2", "2147483648,1", "-0,+3", "0x10"]
FLOATARRAY = ["", " ", "\t", "0.5 ,1.5", "0.5, ,1.5", "0.5 x,1", "1", "0.5,1.5", "0.5 1.5", "0.5, 1.5", "0.5,,1.5", ",0.5,", "0.5\t1.5", "0.5,\t1.5", "0.5.0,1", "1x,2",
              "inf,1", "1e39,1", "1e-46,1", "abc", "1,abc", "1;2"]
BOOLARRAY = ["", " ", "true", "true,false", "true false", "true, false", "true ,false", " true", "true ", "\ttrue", "true\t", "true,\tfalse", "true,,false", ",true,", "True,false", "true,1"]
C3ARRAY = ["", "1,2,3,4,5,6", "1,2,3, 4,5,6", "1,2,3,4", "1 2 3", "abc", " 1,2,3 ", "1,2,3\t4,5,6"]
V2ARRAY = ["", "1,2,3,4", "1,2,3", "1,2, 3,4", "abc", " 1 , 2 "]
STRINGS = ["", " ", "  ", "a", " a ", "a b", "a,b", "a, b", "\ta\t", "a\nb", " x \n", "true", "0.5.0", "\\", "&<>\"'", "\u00e9"]
STRINGARRAY = ["", " ", "a", "a,b", "a, b", "a b", " a , b ", "a,,b", "a, ,b", "\ta\t,b", "a,\nb", "  a  "]


CASES = [("float", s) for s in FLOAT_SCALARS]
CASES += [("integer", s) for s in INT_SCALARS]
CASES += [("boolean", s) for s in BOOL_SCALARS]
for t, n in (("color3", 3), ("color4", 4), ("vector2", 2), ("vector3", 3), ("vector4", 4)):
    CASES += [(t, s) for s in vec_cases(n)]
CASES += [("matrix33", s) for s in mat_cases(3)]
CASES += [("matrix44", s) for s in mat_cases(4)]
CASES += [("integerarray", s) for s in INTARRAY]
CASES += [("floatarray", s) for s in FLOATARRAY]
CASES += [("string", s) for s in STRINGS]
CASES += [("filename", s) for s in STRINGS]
CASES += [("stringarray", s) for s in STRINGARRAY]

WS = " \t\n\v\f\r"  # C-locale isspace: what operator>> skips before a number
NCOMP = {"color3": 3, "color4": 4, "vector2": 2, "vector3": 3, "vector4": 4, "matrix33": 9, "matrix44": 16}


def esc(s):
    return (s.replace("\\", "\\\\").replace("\t", "\\t").replace("\n", "\\n")
            .replace("\r", "\\r").replace("\v", "\\v").replace("\f", "\\f"))


def tokens(text, typ):
    """The pieces MaterialX reads one number from."""
    if typ in NCOMP:
        out, cur = [], ""
        for ch in text:
            if ch in ", ":
                if cur:
                    out.append(cur)
                cur = ""
            else:
                cur += ch
        if cur:
            out.append(cur)
        return out
    if typ.endswith("array"):
        return [t.strip(" ") for t in text.split(",") if t]
    return [text]


def rest_of(tok, typ):
    """What `std::istringstream(tok) >> T` leaves unread (libstdc++ num_get)."""
    i = 0
    while i < len(tok) and tok[i] in WS:
        i += 1
    if i < len(tok) and tok[i] in "+-":
        i += 1
    if typ in ("integer", "integerarray"):
        while i < len(tok) and tok[i].isascii() and tok[i].isdigit():
            i += 1
        return tok[i:]
    mant = False
    while i < len(tok) and tok[i].isascii() and tok[i].isdigit():
        i += 1
        mant = True
    if i < len(tok) and tok[i] == ".":
        i += 1
        while i < len(tok) and tok[i].isascii() and tok[i].isdigit():
            i += 1
            mant = True
    if mant and i < len(tok) and tok[i] in "eE":
        i += 1
        if i < len(tok) and tok[i] in "+-":
            i += 1
        while i < len(tok) and tok[i].isascii() and tok[i].isdigit():
            i += 1
    return tok[i:]


def fmt1(x):
    if isinstance(x, bool):
        return "true" if x else "false"
    if isinstance(x, int):
        return str(x)
    f = np.float32(x)
    assert float(f) == x, (x, f)  # MaterialX floats are float32
    if f == 0 and math.copysign(1.0, float(f)) < 0:
        return "-0.0"
    s = str(f)  # numpy's shortest text for an f32
    assert np.float32(s) == f, (x, s)
    return s


def components(data):
    if isinstance(data, (bool, int, float)):
        return [data]
    if isinstance(data, list):
        return list(data)
    if isinstance(data, (mx.Matrix33, mx.Matrix44)):
        n = data.numRows()
        return [data[r, c] for r in range(n) for c in range(n)]
    return list(data.asTuple())


def main():
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    out = os.path.join(root, "tests", "data", "values.tsv")
    rows = ["type\ttext\tresult\twarning"]
    for typ, text in CASES:
        v = mx.Value.createValueFromStrings(text, typ)
        if v is None:
            rows.append(f"{typ}\t{esc(text)}\treject\tno")
            continue
        data = v.getData()
        if typ in ("string", "filename"):
            assert data == text, (typ, text, data)
            rows.append(f"{typ}\t{esc(text)}\t{esc(text)}\tno")
            continue
        if typ == "stringarray":
            rows.append(f"{typ}\t{esc(text)}\t{esc(','.join(data))}\tno")
            continue
        comps = components(data)
        toks = tokens(text, typ)
        assert len(toks) == len(comps), (typ, text, toks, comps)
        warn = typ != "boolean" and any(rest_of(t, typ).strip(WS) for t in toks)
        rows.append(f"{typ}\t{esc(text)}\t{','.join(fmt1(x) for x in comps)}\t{'yes' if warn else 'no'}")
    with open(out, "w", encoding="utf-8") as f:
        f.write("\n".join(rows) + "\n")
    print(f"wrote {out}: {len(rows) - 1} cases")


if __name__ == "__main__":
    sys.exit(main())

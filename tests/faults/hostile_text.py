"""Hostile scene files and path files, for hostile_inputs.py.

Scene values at and beyond every bound of the scene key table (config/SceneSchema.hpp, read
here, with the field types of config/Scene.hpp), values of the wrong kind for every key, and
whole documents built to exhaust a parser: YAML aliases nested to 10^6 expansions, nesting
10^4 deep, strings of 10^7 characters. Path files (csm ve --path) with bad headers, bad
numbers, a deformation gradient that inverts the cell, absurd strains and stresses, long lines."""
import json
import math
import os
import re

import yaml

SCHEMA = os.path.join(os.path.dirname(__file__), "..", "..", "config")
BIG = 10**7


def scene_keys():
    """(section, key, c++ type, range text) of every key of the scene schema."""
    schema = open(os.path.join(SCHEMA, "SceneSchema.hpp"), encoding="utf-8").read()
    header = open(os.path.join(SCHEMA, "Scene.hpp"), encoding="utf-8").read()
    sections = dict((struct, name) for name, struct in re.findall(
        r'k\.section\("(\w+)", s\.(\w+)\)', schema))
    members = {}
    for struct, body in re.findall(r"struct (\w+Params) \{(.*?)\n\};", header, re.S):
        for ctype, field in re.findall(r"^\s+([\w:<>, ]+?) (\w+)(?: =|;|\{)", body, re.M):
            members[(struct, field)] = ctype
    keys = []
    for struct, body in re.findall(r"void declare\(Keys& k, (\w+Params)& p\) \{(.*?)\n\}", schema, re.S):
        member = struct[0].lower() + re.sub(r"Params$", "", struct[1:])
        section = sections.get(member, member)
        for key, field, bounds in re.findall(r'k\("(\w+)", p\.(\w+), (.*?\)), k\w+\)', body):
            keys.append((section, key, members.get((struct, field), "double"), bounds))
    return keys


def _range(text):
    """(lo, hi, lo_open, hi_open) of a Range expression of SceneSchema.hpp; None for any()."""
    match = re.match(r"(\w+)\((.*)\)", text)
    kind, args = match.group(1), [float(a) for a in match.group(2).split(",") if a.strip()]
    return {"positive": (0.0, math.inf, True, False),
            "at_least": (args[0] if args else 0.0, math.inf, False, False),
            "closed": (*args[:2], False, False), "open_closed": (*args[:2], True, False),
            "closed_open": (*args[:2], False, True), "open": (*args[:2], True, True)}.get(kind)


def _beside(x, direction, integer):
    if integer:
        return int(x) + direction
    return math.nextafter(x, direction * math.inf)


def _number(x, integer):
    return str(int(x)) if integer else repr(float(x))


def bound_values(ctype, bounds):
    """(yaml text, must_refuse) at and beyond each end of the key's range, and of every kind."""
    if ctype == "std::string":  # any scalar is a string; a map, a sequence or nothing is not
        return [(".nan", False), ("'text'", False), ("12", False), ("!!binary aGVsbG8=", False),
                ("{a: 1}", True), ("~", True), ("[]", True)]
    integer = ctype in ("int", "std::int64_t", "std::array<int, 2>")
    out = [(".nan", True), (".inf", True), ("-.inf", True), ("'text'", True), ("{a: 1}", True),
           ("~", True), ("1e400", True), ("'1'", True), ("!!binary aGVsbG8=", True)]
    r = _range(bounds)
    if r is None:  # a choice or a flag
        return out + [("12", True), ("[]", True)]
    lo, hi, lo_open, hi_open = r
    for end, is_open, direction in ((lo, lo_open, -1), (hi, hi_open, 1)):
        if math.isinf(end):
            out += [("1e308", integer), ("9223372036854775808", integer),
                    ("2147483648", ctype in ("int", "std::array<int, 2>"))]
            continue
        out.append((_number(end, integer), is_open))
        out.append((_number(_beside(end, direction, integer), integer), True))
        if is_open:
            out.append((_number(_beside(end, -direction, integer), integer), False))
    if integer:
        out.append(("2.5", True))
    if ctype == "std::array<int, 2>":
        out = [(f"[{v}, 0]", refuse) for v, refuse in out] + [("[0, 0, 0]", True), ("[]", True)]
    return out


def emit(scene):
    """A scene dict as YAML text (values already YAML text)."""
    lines = []
    for key, value in scene.items():
        if isinstance(value, dict):
            lines.append(f"{key}:")
            lines += [f"  {k}: {v}" for k, v in value.items()]
        else:
            lines.append(f"{key}: {value}")
    return "\n".join(lines) + "\n"


def _scalar(value):
    """A loaded value as YAML text; PyYAML (YAML 1.1) reads 7.0e6 as a string: kept a number."""
    if isinstance(value, str) and re.fullmatch(r"[-+]?[0-9.]+[eE][-+]?[0-9]+", value):
        return value
    return json.dumps(value)


def _as_text(scene):
    return {k: ({kk: _scalar(vv) for kk, vv in v.items()} if isinstance(v, dict) else _scalar(v))
            for k, v in scene.items()}


def scene_variants(base_text):
    """(label, text, must_refuse) of every key at its bounds, then the hostile documents."""
    base = _as_text(yaml.safe_load(base_text))
    variants = []
    for section, key, ctype, bounds in scene_keys():
        for value, refuse in bound_values(ctype, bounds):
            scene = {k: (dict(v) if isinstance(v, dict) else v) for k, v in base.items()}
            if section == "scene":
                scene[key] = value
            else:
                scene.setdefault(section, {})[key] = value
            variants.append((f"{section}.{key}: {value}", emit(scene), refuse))
    return variants + [(label, text, "(valid)" not in label and "tag" not in label)
                       for label, text in scene_documents(base_text)]


def _laughs(levels=6, width=10):
    """Anchors a0..a{levels}, each a list of `width` aliases of the one before: 10^6 leaves."""
    lines = ['a0: &a0 ["lol"]']
    for k in range(1, levels + 1):
        lines.append(f"a{k}: &a{k} [" + ", ".join([f"*a{k - 1}"] * width) + "]")
    return lines


def scene_documents(base):
    """(label, text) of documents built to exhaust a parser or a reader, and other malformed ones."""
    laughs = _laughs()
    unnamed = "\n".join(line for line in base.splitlines() if not line.startswith("name:")) + "\n"
    bomb = "[" + ", ".join(line.split(": ", 1)[1] for line in laughs) + "]"
    deep_seq = "[" * 10**4 + "]" * 10**4
    deep_map = "{a: " * 10**4 + "1" + "}" * 10**4
    long = "a" * BIG
    return [
        ("aliases expanding to 10^6 under an unknown key", "\n".join(laughs) + "\n" + base),
        ("aliases expanding to 10^6 as the name", unnamed + f"name: {bomb}\n"),
        ("aliases expanding to 10^6 merged into a section",
         "\n".join(laughs) + "\n" + base.replace("grains:\n", "grains:\n  <<: *a6\n", 1)),
        ("sequences nested 10^4 deep as the name", unnamed + f"name: {deep_seq}\n"),
        ("maps nested 10^4 deep as a section", base + f"\nparallel: {deep_map}\n"),
        ("maps nested 10^4 deep as the document", deep_map + "\n"),
        ("a name of 10^7 characters", unnamed + f"name: {long}\n"),
        ("a key of 10^7 characters", base + f"\n{long}: 1\n"),
        ("a number of 10^7 digits", base.replace("count: 20", "count: 1" + "0" * BIG)),
        ("a double-quoted value of 10^7 escapes", unnamed + 'name: "' + "\\u00e9" * (BIG // 6) + '"\n'),
        ("not UTF-8", unnamed + "name: \udcff\udcfe\n"),
        ("NUL bytes", base.replace("grains:", "gra\x00ins:")),
        ("an empty file", ""),
        ("a sequence, not a map", "- 1\n- 2\n"),
        ("10^4 documents", "a: 1\n---\n" * 10**4),
        ("10^5 unknown keys", base + "".join(f"k{i}: {i}\n" for i in range(10**5))),
        ("a section given twice", base + "\ngrains:\n  count: 30\n"),
        ("tabs for indentation", base.replace("\n  ", "\n\t")),
        ("a comment of 10^7 characters (valid)", base + "# " + long + "\n"),
        ("CRLF line ends (valid)", base.replace("\n", "\r\n")),
        ("a custom tag on a section", base.replace("grains:", "grains: !custom", 1)),
        ("an undefined alias", base + "\nname: *nowhere\n"),
        ("an anchor on a section, aliased by another", base.replace("grains:", "grains: &g", 1)
         + "\nparallel: *g\n"),
    ]


def path_variants():
    """(label, text, must_refuse) of path files. The base path is two small compression rows."""
    header, rows = "F11,F12,F21,F22", ["1,0,0,0.999", "1,0,0,0.998"]
    base = lambda h=header, r=rows: h + "\n" + "\n".join(r) + "\n"
    out = [("the base path (valid)", base(), False), ("an empty file", "", True),
           ("a header only", header + "\n", True), ("no header", "\n".join(rows) + "\n", True)]
    for bad in ("F11,F12,F21", "F11,F12,F21,F22,F33", "F11,F12,F21,F33", "f11,f12,f21,f22",
                "F11,F11,F21,F22", "\ufeffF11,F12,F21,F22", '"F11","F12","F21","F22"',
                "s11,s12,s21,s22", "F11 , F12 , F21 , F22", "F" * BIG):
        out.append((f"header {bad[:30]!r}", base(h=bad), bad not in ("F11 , F12 , F21 , F22",
                                                                     "s11,s12,s21,s22")))
    values = ("nan", "inf", "-inf", "1e308", "-1e308", "", "abc", "1e-400", "0x1p0", "+1",
              "1.0.0", "--1", "1" + "0" * BIG, "0." + "0" * BIG + "1", "9" * 400)
    # hex and signed numbers parse; a tiny value is 0: valid off the diagonal only
    maybe = ("0x1p0", "+1", "1e-400", "0." + "0" * BIG + "1")
    for h in (header, "s11,F12,F21,F22"):
        for line in range(2):
            for column in range(4):
                for value in values:
                    changed = list(rows)
                    row = changed[line].split(",")
                    row[column] = value
                    changed[line] = ",".join(row)
                    out.append((f"{h[:3]} row {line + 1} column {column + 1} = {value[:20]!r}",
                                base(h=h, r=changed), value not in maybe))
    for label, row, refuse in (("F22 = 0 (a flat cell)", "1,0,0,0", True),
                               ("F11 = -1 (the cell inverted)", "-1,0,0,1", True),
                               ("F a reflection (det -1)", "0,1,1,0", True),
                               ("det F = 1e-12", "1e-6,0,0,1e-6", False),
                               ("F22 = 1e6 (a millionfold stretch)", "1,0,0,1e6", True),
                               ("F12 = 1e3 (a thousandfold shear)", "1,1e3,0,1", True),
                               ("F22 = 0.5 in one row", "1,0,0,0.5", False)):
        out.append((label, base(r=[row]), refuse))
    for label, row, refuse in (("stress target 1e300 Pa", "-1e300,0,0,0.999", True),
                               ("stress target 1e12 Pa", "-1e12,0,0,0.999", False),
                               ("stress target nan", "nan,0,0,0.999", True),
                               ("zero lateral stress", "0,0,0,0.999", False)):
        out.append((label, base(h="s11,F12,F21,F22", r=[row]), refuse))
    out += [("10^6 rows, the last one bad", base(r=["1,0,0,1"] * 10**6 + ["1,0,0,x"]), True),
            ("a line of 10^7 commas", base(r=["," * BIG]), True),
            ("NUL bytes in a row", base(r=["1,0,\x000,0.999"]), True),
            ("random bytes", os.urandom(4096).decode("latin-1"), True),
            ("CRLF line ends (valid)", base().replace("\n", "\r\n"), False),
            ("blank lines between rows (valid)", base().replace("\n", "\n\n"), False),
            ("a comment line", base(r=["# compression", *rows]), True),
            ("a trailing comma", base(r=[rows[0] + ","]), True),
            ("100 identity rows (valid)", base(r=["1,0,0,1"] * 100), False)]
    return out


def inflated_scenes():
    """(label, text) of scenes whose sizes no memory holds, for csm run: refused before any
    allocation, naming the limit."""
    base = open(os.path.join(os.path.dirname(__file__), "tiny.yaml"), encoding="utf-8").read()
    mesh = lambda nx, ny: base.replace("nx: 1", f"nx: {nx}").replace("ny: 1", f"ny: {ny}")
    return [("a 10^5 x 10^5 mesh", mesh(10**5, 10**5)),
            ("a 10^6 x 10^6 mesh", mesh(10**6, 10**6)),
            ("a 10^9 x 1 mesh", mesh(10**9, 1)),
            ("a 2147483647 x 2147483647 mesh", mesh(2**31 - 1, 2**31 - 1)),
            ("a 1000 x 1000 mesh of 20-grain VEs", mesh(1000, 1000)),
            ("a 100 x 100 mesh of 10^5-grain VEs",
             mesh(100, 100).replace("count: 20", "count: 100000")),
            ("a 50 x 50 mesh of distinct 10^5-grain VEs",
             mesh(50, 50).replace("count: 20", "count: 100000") +
             "localisation:\n  trigger: distinct_seeds\n")]

# gdb pretty-printers for rasterpipe: vectors, matrices (printed as rows, the way they are
# stored: m[row][column]), quaternions [s, v], fixed-point positions, varyings by slot name,
# clip-space triangles and clipped polygons (only their `count` vertices, each with its
# weights on the input triangle and the plane that created it), NDC and screen polygons,
# edge functions, and the debugger's stage records (rasterpipe::debug::*).
#
# Load it with one line, in gdb or in ~/.gdbinit (docs/debugging.md):
#     source tools/gdb/rasterpipe_printers.py
# (a path relative to gdb's working directory; give the full path from elsewhere).
# `print/r VALUE` shows the raw structure when you want it.

import gdb
import gdb.printing

PLANE_NAMES = ["left", "right", "bottom", "top", "near", "far"]
SUBPIXEL_SCALE = 256  # kSubpixelBits = 8 (raster/fixed_point.hpp)
VARYING_SLOTS = {
    "color": (0, 4),
    "uv": (4, 2),
    "normal": (6, 3),
    "eye": (9, 3),
    "uv1": (12, 2),
}


def _num(value):
    """A scalar as a short decimal: floats with up to 9 significant digits."""
    code = value.type.strip_typedefs().code
    if code == gdb.TYPE_CODE_FLT:
        return "%.9g" % (float(value) + 0.0)  # + 0.0: −0 prints as 0
    if code == gdb.TYPE_CODE_BOOL:
        return "true" if bool(value) else "false"
    return str(int(value))


def _vec(value, names):
    return "(" + ", ".join(_num(value[n]) for n in names) + ")"


def _plane_list(bits):
    bits = int(bits)
    names = [PLANE_NAMES[i] for i in range(6) if bits & (1 << i)]
    return ", ".join(names) if names else "none"


def _std_string(value):
    try:
        length = int(value["_M_string_length"])
        return value["_M_dataplus"]["_M_p"].string(length=length)
    except gdb.error:
        return str(value)


def _array_element(array_value, index):
    """Element `index` of a std::array (libstdc++ stores it in _M_elems)."""
    try:
        return array_value["_M_elems"][index]
    except gdb.error:
        return array_value[index]


class Vec2Printer:
    def __init__(self, val):
        self.val = val

    def to_string(self):
        return _vec(self.val, ["x", "y"])


class Vec3Printer:
    def __init__(self, val):
        self.val = val

    def to_string(self):
        return _vec(self.val, ["x", "y", "z"])


class Vec4Printer:
    def __init__(self, val):
        self.val = val

    def to_string(self):
        return _vec(self.val, ["x", "y", "z", "w"])


class MatrixPrinter:
    """Mat3 / Mat4: one child per row, "[a  b  c  d]"."""

    def __init__(self, val, size):
        self.val = val
        self.size = size

    def to_string(self):
        return "Mat%d (rows)" % self.size

    def children(self):
        m = self.val["m"]
        for r in range(self.size):
            row = "[" + "  ".join(_num(m[r][c]) for c in range(self.size)) + "]"
            yield ("row %d" % r, row)


class QuaternionPrinter:
    def __init__(self, val):
        self.val = val

    def to_string(self):
        return "[" + _num(self.val["s"]) + ", " + _vec(self.val["v"], ["x", "y", "z"]) + "]"


class FixedPoint2Printer:
    def __init__(self, val):
        self.val = val

    def to_string(self):
        x, y = int(self.val["x"]), int(self.val["y"])
        return "(%d, %d) subpixels = (%.9g, %.9g) px" % (x, y, x / SUBPIXEL_SCALE, y / SUBPIXEL_SCALE)


class VaryingsPrinter:
    def __init__(self, val):
        self.val = val

    def to_string(self):
        values = self.val["values"]
        parts = []
        for name, (first, count) in VARYING_SLOTS.items():
            numbers = [_num(_array_element(values, first + i)) for i in range(count)]
            parts.append("%s (%s)" % (name, ", ".join(numbers)))
        return " ".join(parts)


class ClipSpaceVertexPrinter:
    def __init__(self, val):
        self.val = val

    def to_string(self):
        p = self.val["position"]
        bits = 0
        x, y, z, w = (float(p[n]) for n in ["x", "y", "z", "w"])
        distances = [w + x, w - x, w + y, w - y, w + z, w - z]
        for i, d in enumerate(distances):
            if d < 0:
                bits |= 1 << i
        return "clip %s outside: %s" % (_vec(p, ["x", "y", "z", "w"]), _plane_list(bits))


class ClipSpaceTrianglePrinter:
    def __init__(self, val):
        self.val = val

    def to_string(self):
        return "ClipSpaceTriangle"

    def children(self):
        vertices = self.val["vertices"]
        for i in range(3):
            yield ("v%d" % i, _array_element(vertices, i))


class ClippedVertexPrinter:
    def __init__(self, val):
        self.val = val

    def to_string(self):
        w = self.val["weights"]
        text = "%s = %s·v0 + %s·v1 + %s·v2" % (
            _vec(self.val["vertex"]["position"], ["x", "y", "z", "w"]),
            _num(w["x"]), _num(w["y"]), _num(w["z"]))
        plane = int(self.val["createdByPlane"])
        if plane >= 0:
            text += " (new, on the %s plane)" % PLANE_NAMES[plane]
        return text


class ClippedPolygonPrinter:
    def __init__(self, val):
        self.val = val

    def to_string(self):
        v = self.val
        count = int(v["count"])
        if bool(v["triviallyRejected"]):
            verdict = "trivially rejected"
        elif bool(v["triviallyAccepted"]):
            verdict = "trivially accepted"
        elif count == 0:
            verdict = "clipped away"
        else:
            verdict = "cut by " + _plane_list(v["planesCut"])
        outcodes = ", ".join("v%d %s" % (i, _plane_list(v["outcodes"][i])) for i in range(3))
        return "ClippedPolygon: %d vertices, %s; input outside: %s" % (count, verdict, outcodes)

    def children(self):
        vertices = self.val["vertices"]
        for i in range(int(self.val["count"])):
            yield ("p%d" % i, _array_element(vertices, i))


class CountedPolygonPrinter:
    """NdcPolygon and ScreenPolygon: only the `count` vertices that are used."""

    def __init__(self, val, name):
        self.val = val
        self.name = name

    def to_string(self):
        return "%s: %d vertices" % (self.name, int(self.val["count"]))

    def children(self):
        vertices = self.val["vertices"]
        for i in range(int(self.val["count"])):
            yield ("p%d" % i, _array_element(vertices, i))


class NdcVertexPrinter:
    def __init__(self, val):
        self.val = val

    def to_string(self):
        return "ndc %s 1/w %s" % (_vec(self.val["ndc"], ["x", "y", "z"]), _num(self.val["inverseW"]))


class ScreenVertexPrinter:
    def __init__(self, val):
        self.val = val

    def to_string(self):
        return "screen %s depth %s 1/w %s" % (
            _vec(self.val["position"], ["x", "y"]), _num(self.val["depth"]), _num(self.val["inverseW"]))


class EdgeFunctionPrinter:
    def __init__(self, val):
        self.val = val

    def to_string(self):
        v = self.val
        return "E(p) = %d·(x − %d) + %d·(y − %d)%s" % (
            int(v["stepX"]), int(v["origin"]["x"]), int(v["stepY"]), int(v["origin"]["y"]),
            " (top-left)" if bool(v["topLeft"]) else " (bias −1)")


class TriangleJourneyPrinter:
    def __init__(self, val):
        self.val = val

    def to_string(self):
        v = self.val
        return "TriangleJourney: triangle %d of instance %d '%s', %s" % (
            int(v["triangleIndex"]), int(v["instanceIndex"]), _std_string(v["instanceName"]),
            ClippedPolygonPrinter(v["clipped"]).to_string())

    def children(self):
        for name in ["vertices", "clipped", "ndc", "screen", "pieces"]:
            yield (name, self.val[name])


class TracedVertexPrinter:
    def __init__(self, val):
        self.val = val

    def to_string(self):
        v = self.val
        return "mesh vertex %d: object %s → world %s → eye %s → clip %s, outside: %s" % (
            int(v["meshIndex"]), _vec(v["object"]["position"], "xyz"), _vec(v["world"]["position"], "xyz"),
            _vec(v["eye"]["position"], "xyz"), _vec(v["clip"]["position"], "xyzw"), _plane_list(v["outcode"]))


class TracedFragmentPrinter:
    def __init__(self, val):
        self.val = val

    def to_string(self):
        v = self.val
        return "TracedFragment (journey %d, piece %d): %s; coverage 0x%x, passed depth 0x%x" % (
            int(v["journey"]), int(v["piece"]), _std_string(v["verdict"]), int(v["coverage"]), int(v["passedDepth"]))

    def children(self):
        for name in ["centreEdgeValues", "centreLambdaScreen", "centreLambdaOriginal", "samples", "input", "output"]:
            yield (name, self.val[name])


class TracedSamplePrinter:
    def __init__(self, val):
        self.val = val

    def to_string(self):
        v = self.val
        e = v["edgeValues"]
        text = "sample %d: E %d %d %d, %s" % (
            int(v["index"]), int(_array_element(e, 0)), int(_array_element(e, 1)), int(_array_element(e, 2)),
            "covered" if bool(v["covered"]) else "outside")
        if bool(v["covered"]):
            text += ", depth %s vs stored %s: %s" % (
                _num(v["depth"]), _num(v["storedDepth"]), "pass" if bool(v["passedDepth"]) else "fail")
        return text


class StdArrayPrinter:
    """std::array<T, N> as its elements (libstdc++ has no printer for it; without this one
    every array member of a stage struct prints as {_M_elems = {...}})."""

    def __init__(self, val):
        self.val = val

    def to_string(self):
        return None

    def display_hint(self):
        return "array"

    def children(self):
        elems = self.val["_M_elems"]
        low, high = elems.type.strip_typedefs().range()
        for i in range(low, high + 1):
            yield ("[%d]" % i, elems[i])


def build_pretty_printer():
    pp = gdb.printing.RegexpCollectionPrettyPrinter("rasterpipe")
    pp.add_printer("std::array", r"^std::array<.*>$", StdArrayPrinter)
    pp.add_printer("Vec2", r"^rasterpipe::Vec2<.*>$", Vec2Printer)
    pp.add_printer("Vec3", r"^rasterpipe::Vec3<.*>$", Vec3Printer)
    pp.add_printer("Vec4", r"^rasterpipe::Vec4<.*>$", Vec4Printer)
    pp.add_printer("Mat3", r"^rasterpipe::Mat3<.*>$", lambda val: MatrixPrinter(val, 3))
    pp.add_printer("Mat4", r"^rasterpipe::Mat4<.*>$", lambda val: MatrixPrinter(val, 4))
    pp.add_printer("Quaternion", r"^rasterpipe::Quaternion<.*>$", QuaternionPrinter)
    pp.add_printer("FixedPoint2", r"^rasterpipe::FixedPoint2$", FixedPoint2Printer)
    pp.add_printer("Varyings", r"^rasterpipe::Varyings$", VaryingsPrinter)
    pp.add_printer("ClipSpaceVertex", r"^rasterpipe::ClipSpaceVertex$", ClipSpaceVertexPrinter)
    pp.add_printer("ClipSpaceTriangle", r"^rasterpipe::ClipSpaceTriangle$", ClipSpaceTrianglePrinter)
    pp.add_printer("ClippedVertex", r"^rasterpipe::ClippedVertex$", ClippedVertexPrinter)
    pp.add_printer("ClippedPolygon", r"^rasterpipe::ClippedPolygon$", ClippedPolygonPrinter)
    pp.add_printer("NdcPolygon", r"^rasterpipe::NdcPolygon$", lambda val: CountedPolygonPrinter(val, "NdcPolygon"))
    pp.add_printer("ScreenPolygon", r"^rasterpipe::ScreenPolygon$", lambda val: CountedPolygonPrinter(val, "ScreenPolygon"))
    pp.add_printer("NdcVertex", r"^rasterpipe::NdcVertex$", NdcVertexPrinter)
    pp.add_printer("ScreenVertex", r"^rasterpipe::ScreenVertex$", ScreenVertexPrinter)
    pp.add_printer("EdgeFunction", r"^rasterpipe::EdgeFunction$", EdgeFunctionPrinter)
    pp.add_printer("TriangleJourney", r"^rasterpipe::debug::TriangleJourney$", TriangleJourneyPrinter)
    pp.add_printer("TracedVertex", r"^rasterpipe::debug::TracedVertex$", TracedVertexPrinter)
    pp.add_printer("TracedFragment", r"^rasterpipe::debug::TracedFragment$", TracedFragmentPrinter)
    pp.add_printer("TracedSample", r"^rasterpipe::debug::TracedSample$", TracedSamplePrinter)
    return pp


gdb.printing.register_pretty_printer(gdb.current_objfile(), build_pretty_printer(), replace=True)
print("rasterpipe pretty-printers loaded (vectors, matrices as rows, quaternions, clip polygons, stage records)")

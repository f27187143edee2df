#!/usr/bin/env python3
"""Writes the hostile-input test files of tests/cli/hostile_input.sh into DIR.

Layout (ROOT = DIR):
  ROOT/secret.png                 a picture outside the scenes' folder: it must never be read
  ROOT/scenes/…                   the scenes, each named after its case
  ROOT/scenes/escape -> ROOT      a symbolic link inside the folder that leads outside it
Every glTF is a 1 m quad facing the default camera, textured or coloured as the case needs;
the *_clean files are the same scenes without what the case adds, for picture comparisons.
usage: make_hostile_files.py DIR
"""
import base64
import json
import math
import os
import struct
import sys
import zlib

ROOT = sys.argv[1]
SCENES = os.path.join(ROOT, "scenes")
os.makedirs(SCENES, exist_ok=True)
FLOAT, USHORT = 5126, 5123


def png(width, height, rgb):
    """A truecolour PNG (ISO/IEC 15948) of one colour."""
    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)
    rows = b"".join(b"\x00" + bytes(rgb) * width for _ in range(height))
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)) +
            chunk(b"IDAT", zlib.compress(rows)) + chunk(b"IEND", b""))


def write(name, data):
    with open(os.path.join(SCENES, name) if not os.path.isabs(name) else name, "wb" if isinstance(data, bytes) else "w") as f:
        f.write(data)


class Gltf:
    """A glTF document with one buffer; attributes are FLOAT, indices UNSIGNED_SHORT."""
    def __init__(self):
        self.data = bytearray()
        # A camera of its own, so that what a case drops does not move the automatic camera.
        self.doc = {"asset": {"version": "2.0"}, "scenes": [{"nodes": [0, 1]}], "scene": 0,
                    "nodes": [{"mesh": 0}, {"camera": 0, "translation": [0, 0, 2]}],
                    "cameras": [{"type": "perspective", "perspective": {"yfov": 0.8, "znear": 0.1, "zfar": 10}}],
                    "meshes": [], "accessors": [], "bufferViews": [], "buffers": []}

    def accessor(self, values, kind, components, component_type=FLOAT):
        while len(self.data) % 4:
            self.data.append(0)
        offset = len(self.data)
        fmt = "<f" if component_type == FLOAT else "<H"
        for v in values:
            self.data += struct.pack(fmt, v)
        self.doc["bufferViews"].append({"buffer": 0, "byteOffset": offset, "byteLength": len(self.data) - offset})
        count = len(values) // components
        acc = {"bufferView": len(self.doc["bufferViews"]) - 1, "componentType": component_type, "count": count, "type": kind}
        if kind == "VEC3" and component_type == FLOAT and all(math.isfinite(v) for v in values):
            acc["min"] = [min(values[i::3]) for i in range(3)]
            acc["max"] = [max(values[i::3]) for i in range(3)]
        self.doc["accessors"].append(acc)
        return len(self.doc["accessors"]) - 1

    def finish(self, buffer_uri=None):
        uri = buffer_uri or "data:application/octet-stream;base64," + base64.b64encode(bytes(self.data)).decode()
        self.doc["buffers"] = [{"byteLength": len(self.data), "uri": uri}]
        return self.doc

    def save(self, name, buffer_uri=None):
        write(name, json.dumps(self.finish(buffer_uri), indent=1))


def quad(texture_uri=None, extra_triangle=None, bad=None, extra_attributes=None):
    """Two triangles of a quad; `extra_triangle` adds a third, smaller one in front (its
    vertices 4, 5, 6); `bad` = (attribute, component) puts a NaN into vertex 5 of it."""
    positions = [-0.5, -0.5, 0, 0.5, -0.5, 0, 0.5, 0.5, 0, -0.5, 0.5, 0]
    normals = [0, 0, 1] * 4
    uvs = [0, 1, 1, 1, 1, 0, 0, 0]
    colors = [1, 1, 1, 1] * 4
    indices = [0, 1, 2, 0, 2, 3]
    if extra_triangle:
        positions += [-0.3, -0.3, 0.2, 0.3, -0.3, 0.2, 0, 0.3, 0.2]
        normals += [0, 0, 1] * 3
        uvs += [0, 0, 1, 0, 0.5, 1]
        colors += [1, 0, 0, 1] * 3
        indices += [4, 5, 6]
    arrays = {"POSITION": positions, "NORMAL": normals, "TEXCOORD_0": uvs, "COLOR_0": colors}
    if bad:
        attribute, value = bad
        size = {"POSITION": 3, "NORMAL": 3, "TEXCOORD_0": 2, "COLOR_0": 4}[attribute]
        arrays[attribute][5 * size] = value
    g = Gltf()
    kinds = {"POSITION": "VEC3", "NORMAL": "VEC3", "TEXCOORD_0": "VEC2", "COLOR_0": "VEC4"}
    sizes = {"VEC2": 2, "VEC3": 3, "VEC4": 4}
    attributes = {name: g.accessor(values, kinds[name], sizes[kinds[name]]) for name, values in arrays.items()}
    for name in extra_attributes or []:
        attributes[name] = g.accessor([0.0, 0.0] * (len(positions) // 3), "VEC2", 2)
    primitive = {"attributes": attributes, "indices": g.accessor(indices, "SCALAR", 1, USHORT)}
    if texture_uri is not None:
        g.doc["images"] = [{"uri": texture_uri}]
        g.doc["textures"] = [{"source": 0}]
        g.doc["materials"] = [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}]
        primitive["material"] = 0
    g.doc["meshes"].append({"primitives": [primitive]})
    return g


def glb(doc, bin_chunk, version=2):
    """A .glb container (glTF 2.0 §4.4) of `doc` and `bin_chunk`."""
    text = json.dumps(doc).encode()
    text += b" " * (-len(text) % 4)
    bin_chunk = bytes(bin_chunk) + b"\x00" * (-len(bin_chunk) % 4)
    body = struct.pack("<I", len(text)) + b"JSON" + text + struct.pack("<I", len(bin_chunk)) + b"BIN\x00" + bin_chunk
    return struct.pack("<III", 0x46546C67, version, 12 + len(body)) + body


secret = png(4, 4, (255, 0, 255))
write(os.path.join(ROOT, "secret.png"), secret)
write("inside.png", secret)  # the same picture, inside the folder
if not os.path.lexists(os.path.join(SCENES, "escape")):
    os.symlink(ROOT, os.path.join(SCENES, "escape"))

# Confinement: every way out of the folder, and the same texture inside it.
quad("inside.png").save("texture_inside.gltf")
quad("../secret.png").save("texture_dotdot.gltf")
quad(os.path.join(ROOT, "secret.png")).save("texture_absolute.gltf")
quad("file://" + os.path.join(ROOT, "secret.png")).save("texture_file_uri.gltf")
quad("http://example.com/secret.png").save("texture_http.gltf")
quad("escape/secret.png").save("texture_symlink.gltf")
quad("%2e%2e/secret.png").save("texture_percent.gltf")
quad("data:image/png;base64,iVBORw0KGgo!!!!").save("texture_bad_base64.gltf")
quad("data:image/gif;base64," + base64.b64encode(secret).decode()).save("texture_wrong_mime.gltf")
quad("data:image/jpeg;base64," + base64.b64encode(secret).decode()).save("texture_mislabelled.gltf")
quad("data:image/png;base64," + base64.b64encode(secret).decode()).save("texture_data_uri.gltf")
g = quad()
write(os.path.join(ROOT, "outside.bin"), bytes(g.data))
g.save("buffer_dotdot.gltf", buffer_uri="../outside.bin")
g = quad()
doc = g.finish()
doc["buffers"][0]["uri"] = "data:application/octet-stream;base64,AAAA@AAA"
write("buffer_bad_base64.gltf", json.dumps(doc))
g = quad("../secret.png")
doc = g.finish()
del doc["buffers"][0]["uri"]
write("glb_texture_dotdot.glb", glb(doc, g.data))
g = quad()
doc = g.finish()
del doc["buffers"][0]["uri"]
write("glb_version_1.glb", glb(doc, g.data, version=1))
write("glb_clean.glb", glb(doc, g.data))
# A JSON scene may include a glTF of its own folder only; the glTF's own URIs are confined
# to the glTF's folder.
scene = {"image": {"width": 64, "height": 48}, "camera": {"position": [0, 0, 2], "look_at": [0, 0, 0]}}
write("include_dotdot.json", json.dumps({**scene, "objects": [{"gltf": "../outside.gltf"}]}))
quad().save(os.path.join(ROOT, "outside.gltf"))
write("include_texture_dotdot.json", json.dumps({**scene, "objects": [{"gltf": "texture_dotdot.gltf"}]}))
write("include_http.json", json.dumps({**scene, "objects": [{"gltf": "http://example.com/a.gltf"}]}))

# Versions.
for name, asset in [("version_3.gltf", {"version": "3.0"}), ("min_version_2_1.gltf", {"version": "2.1", "minVersion": "2.1"}),
                    ("version_2_1.gltf", {"version": "2.1"}), ("version_missing.gltf", {"generator": "x"})]:
    doc = quad().finish()
    doc["asset"] = asset
    write(name, json.dumps(doc))

# Warnings: an extension used but not implemented, an attribute not read, a dropped texture,
# a transform that overflows.
doc = quad().finish()
doc["extensionsUsed"] = ["KHR_materials_clearcoat"]
write("extension_used.gltf", json.dumps(doc))
quad(extra_attributes=["TEXCOORD_4"]).save("attribute_ignored.gltf")
quad("missing.png").save("texture_missing.gltf")
doc = quad().finish()
doc["nodes"] = [{"scale": [1e200, 1e200, 1e200], "children": [2]}, doc["nodes"][1], {"mesh": 0, "scale": [1e200, 1e200, 1e200]}]
write("transform_overflow.gltf", json.dumps(doc))

# Limits: about 1 KB of JSON that claims gigabytes.
doc = quad().finish()
doc["accessors"].append({"componentType": FLOAT, "count": 60000000, "type": "VEC3",
                         "sparse": {"count": 1, "indices": {"bufferView": 0, "componentType": USHORT},
                                    "values": {"bufferView": 0}}})
doc["meshes"][0]["primitives"][0]["attributes"] = {"POSITION": len(doc["accessors"]) - 1}
del doc["meshes"][0]["primitives"][0]["indices"]
write("huge_accessor.gltf", json.dumps(doc))
doc = quad().finish()
doc["buffers"].append({"byteLength": 8000000000, "uri": "huge.bin"})
write("huge_buffer.gltf", json.dumps(doc))
write("deep_nesting.gltf", '{"asset": {"version": "2.0"}, "extras": ' + "[" * 100000 + "]" * 100000 + "}")

# Non-finite numbers: a third triangle with a NaN (or infinity) in one attribute of one of its
# vertices must vanish, and nothing else change: the picture equals the quad alone.
quad(texture_uri="inside.png").save("nan_clean.gltf")
for attribute in ["POSITION", "NORMAL", "TEXCOORD_0", "COLOR_0"]:
    for name, value in [("nan", float("nan")), ("inf", float("inf"))]:
        quad(texture_uri="inside.png", extra_triangle=True, bad=(attribute, value)).save(f"{name}_{attribute}.gltf")
json_scene = {"image": {"width": 64, "height": 48, "samples": 4}, "camera": {"position": [0, 0, 3], "look_at": [0, 0, 0]}}
write("nan_include_clean.json", json.dumps({**json_scene, "objects": [{"gltf": "nan_clean.gltf"}]}))
write("nan_include.json", json.dumps({**json_scene, "objects": [{"gltf": "nan_NORMAL.gltf"}, {"gltf": "nan_POSITION.gltf"}]}))
# A triangle whose world positions overflow (1e308 scaled by 10): the pipeline's guard drops it.
floor = {"primitive": "plane", "color": "#3366cc", "transform": {"orientation": {"euler-xyz": [90, 0, 0]}}}
write("overflow_clean.json", json.dumps({**json_scene, "objects": [floor]}))
write("overflow.json", json.dumps({**json_scene, "objects": [
    floor, {"primitive": "triangle", "vertices": [[0, 0, 0.5], [1e308, 0, 0.5], [0, 1e308, 0.5]], "transform": {"scale": 10}}]}))
# The third triangle when it is finite: visible (so that the comparisons above can fail).
quad(texture_uri="inside.png", extra_triangle=True).save("nan_none.gltf")

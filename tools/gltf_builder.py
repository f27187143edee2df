"""A tiny glTF 2.0 writer for rasterpipe's test scenes (python3 standard library only).

Builder collects one binary buffer, buffer views and accessors; save() writes a .gltf with
the buffer embedded as a data URI or as an external .bin, or a .glb. write_png() writes an
RGBA8 PNG with zlib and struct.
"""
import base64
import json
import math
import struct
import zlib

BYTE, UBYTE, SHORT, USHORT, UINT, FLOAT = 5120, 5121, 5122, 5123, 5125, 5126
FORMAT = {BYTE: "b", UBYTE: "B", SHORT: "h", USHORT: "H", UINT: "I", FLOAT: "f"}
SIZE = {BYTE: 1, UBYTE: 1, SHORT: 2, USHORT: 2, UINT: 4, FLOAT: 4}
TYPES = {1: "SCALAR", 2: "VEC2", 3: "VEC3", 4: "VEC4", 16: "MAT4"}
POINTS, LINES, LINE_LOOP, LINE_STRIP, TRIANGLES, TRIANGLE_STRIP, TRIANGLE_FAN = range(7)
NEAREST, LINEAR = 9728, 9729
NEAREST_MIPMAP_NEAREST, LINEAR_MIPMAP_NEAREST, NEAREST_MIPMAP_LINEAR, LINEAR_MIPMAP_LINEAR = 9984, 9985, 9986, 9987
REPEAT, CLAMP_TO_EDGE, MIRRORED_REPEAT = 10497, 33071, 33648


def write_png(path, width, height, rgba):
    """rgba: list of (r, g, b, a) bytes, row 0 at the top."""
    raw = b""
    for y in range(height):
        raw += b"\x00" + bytes(c for p in rgba[y * width:(y + 1) * width] for c in p)

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)

    png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0))
    png += chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b"")
    with open(path, "wb") as f:
        f.write(png)
    return png


def png_bytes(width, height, rgba):
    raw = b""
    for y in range(height):
        raw += b"\x00" + bytes(c for p in rgba[y * width:(y + 1) * width] for c in p)

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)

    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0)) +
            chunk(b"IDAT", zlib.compress(raw, 9)) + chunk(b"IEND", b""))


def checker(n, cell, a, b_):
    """An n×n checkerboard of cell×cell squares, colours a and b_ (RGBA bytes), a at the top left."""
    return [a if ((x // cell) + (y // cell)) % 2 == 0 else b_ for y in range(n) for x in range(n)]


class Builder:
    def __init__(self):
        self.data = bytearray()
        self.gltf = {"asset": {"version": "2.0", "generator": "rasterpipe tools/make-gltf-test-scenes"},
                     "buffers": [], "bufferViews": [], "accessors": [], "meshes": [], "nodes": [],
                     "scenes": [{"nodes": []}], "scene": 0}

    def _align(self, n=4):
        while len(self.data) % n:
            self.data.append(0)

    def view(self, payload, stride=None, target=None):
        self._align()
        v = {"buffer": 0, "byteOffset": len(self.data), "byteLength": len(payload)}
        if stride:
            v["byteStride"] = stride
        if target:
            v["target"] = target
        self.data += payload
        self.gltf["bufferViews"].append(v)
        return len(self.gltf["bufferViews"]) - 1

    def accessor(self, values, components, component_type=FLOAT, normalized=False, minmax=False, view=None,
                 byte_offset=0, count=None):
        """values: flat list (count × components). Packs them unless `view` is given."""
        if view is None:
            payload = struct.pack("<" + FORMAT[component_type] * len(values), *values)
            view = self.view(payload)
        a = {"bufferView": view, "componentType": component_type, "count": count or len(values) // components,
             "type": TYPES[components]}
        if byte_offset:
            a["byteOffset"] = byte_offset
        if normalized:
            a["normalized"] = True
        if minmax:
            a["min"] = [min(values[i::components]) for i in range(components)]
            a["max"] = [max(values[i::components]) for i in range(components)]
        self.gltf["accessors"].append(a)
        return len(self.gltf["accessors"]) - 1

    def positions(self, xyz):
        return self.accessor(xyz, 3, FLOAT, minmax=True)

    def mesh(self, primitives, name=None):
        m = {"primitives": primitives}
        if name:
            m["name"] = name
        self.gltf["meshes"].append(m)
        return len(self.gltf["meshes"]) - 1

    def node(self, root=True, **fields):
        self.gltf["nodes"].append(fields)
        index = len(self.gltf["nodes"]) - 1
        if root:
            self.gltf["scenes"][0]["nodes"].append(index)
        return index

    def add(self, key, item):
        self.gltf.setdefault(key, []).append(item)
        return len(self.gltf[key]) - 1

    def unlit_material(self, factor=(1, 1, 1, 1), texture=None, **extra):
        m = {"pbrMetallicRoughness": {"baseColorFactor": list(factor)}, "extensions": {"KHR_materials_unlit": {}}}
        if texture is not None:
            m["pbrMetallicRoughness"]["baseColorTexture"] = texture if isinstance(texture, dict) else {"index": texture}
        m.update(extra)
        self.use_extension("KHR_materials_unlit")
        return self.add("materials", m)

    def use_extension(self, name, required=False):
        used = self.gltf.setdefault("extensionsUsed", [])
        if name not in used:
            used.append(name)
        if required:
            req = self.gltf.setdefault("extensionsRequired", [])
            if name not in req:
                req.append(name)

    def texture(self, png, sampler=None, name=None):
        self._align()
        view = self.view(png)
        image = {"bufferView": view, "mimeType": "image/png"}
        if name:
            image["name"] = name
        image_index = self.add("images", image)
        t = {"source": image_index}
        if sampler is not None:
            t["sampler"] = self.add("samplers", sampler)
        return self.add("textures", t)

    def camera_node(self, camera, translation=(0, 0, 5), rotation=None, name=None, root=True):
        c = dict(camera)
        if name:
            c["name"] = name
        index = self.add("cameras", c)
        fields = {"camera": index, "translation": list(translation)}
        if rotation:
            fields["rotation"] = list(rotation)
        if name:
            fields["name"] = name + " node"
        return self.node(root=root, **fields)

    def finish(self):
        self._align()
        self.gltf["buffers"] = [{"byteLength": len(self.data)}]
        return self.gltf

    def save(self, path, layout="embedded"):
        """layout: embedded (data URI), external (PATH.bin beside), glb."""
        g = self.finish()
        self._align()
        if layout == "embedded":
            g["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64.b64encode(bytes(self.data)).decode()
            with open(path, "w") as f:
                json.dump(g, f, indent=1)
                f.write("\n")
        elif layout == "external":
            bin_name = path.rsplit("/", 1)[-1].rsplit(".", 1)[0] + ".bin"
            g["buffers"][0]["uri"] = bin_name
            with open(path.rsplit("/", 1)[0] + "/" + bin_name, "wb") as f:
                f.write(self.data)
            with open(path, "w") as f:
                json.dump(g, f, indent=1)
                f.write("\n")
        else:
            text = json.dumps(g, separators=(",", ":")).encode()
            while len(text) % 4:
                text += b" "
            body = bytes(self.data)
            total = 12 + 8 + len(text) + 8 + len(body)
            with open(path, "wb") as f:
                f.write(struct.pack("<III", 0x46546C67, 2, total))
                f.write(struct.pack("<II", len(text), 0x4E4F534A) + text)
                f.write(struct.pack("<II", len(body), 0x004E4942) + body)


def quat_axis_angle(axis, degrees):
    n = math.sqrt(sum(a * a for a in axis))
    s = math.sin(math.radians(degrees) / 2)
    return [axis[0] / n * s, axis[1] / n * s, axis[2] / n * s, math.cos(math.radians(degrees) / 2)]

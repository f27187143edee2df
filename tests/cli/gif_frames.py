#!/usr/bin/env python3
"""Decodes an animated GIF (GIF89a) with the standard library alone — LZW, local and global
colour tables, transparency, disposal methods 0-2, frames composited on the logical screen as
a viewer shows them — and prints what the CLI tests check, independently of OpenImageIO:

  gif_frames.py FILE info              -> "W H FRAMES DELAY_CS LOOPS" (first frame's delay;
                                          LOOPS from the NETSCAPE2.0 block, 0 forever, - none)
  gif_frames.py FILE ppm K OUT.ppm     -> frame K, composited, as a binary PPM
  gif_frames.py FILE differ A B        -> how many pixels differ between frames A and B
"""
import struct
import sys


def lzw_decode(data, minimum_size, pixel_count):
    clear, end = 1 << minimum_size, (1 << minimum_size) + 1
    size = minimum_size + 1
    table = [bytes([i]) for i in range(clear)] + [b"", b""]
    out, previous = bytearray(), None
    bit_buffer = bits = 0
    for byte in data:
        bit_buffer |= byte << bits
        bits += 8
        while bits >= size:
            code = bit_buffer & ((1 << size) - 1)
            bit_buffer >>= size
            bits -= size
            if code == clear:
                size, table, previous = minimum_size + 1, table[:clear + 2], None
                continue
            if code == end:
                return out[:pixel_count]
            if previous is None:
                entry = table[code]
            elif code < len(table):
                entry = table[code]
                table.append(previous + entry[:1])
            else:
                entry = previous + previous[:1]
                table.append(entry)
            out += entry
            previous = entry
            if len(table) == (1 << size) and size < 12:
                size += 1
    return out[:pixel_count]


def read_gif(path):
    data = open(path, "rb").read()
    if data[:6] not in (b"GIF87a", b"GIF89a"):
        sys.exit(f"{path}: not a GIF")
    width, height, flags, background, _ = struct.unpack("<HHBBB", data[6:13])
    pos = 13
    global_table = None
    if flags & 0x80:
        n = 3 * (2 << (flags & 7))
        global_table = data[pos:pos + n]
        pos += n
    canvas = bytearray(width * height * 3)
    frames, delays, loops = [], [], "-"
    transparent, disposal, delay = None, 0, 0
    while pos < len(data):
        kind = data[pos]
        pos += 1
        if kind == 0x3B:
            break
        if kind == 0x21:
            label = data[pos]
            pos += 1
            blocks = []
            while data[pos] != 0:
                blocks.append(data[pos + 1:pos + 1 + data[pos]])
                pos += 1 + data[pos]
            pos += 1
            if label == 0xF9 and blocks:
                packed, delay, index = struct.unpack("<BHB", blocks[0][:4])
                disposal = (packed >> 2) & 7
                transparent = index if packed & 1 else None
            elif label == 0xFF and blocks and blocks[0][:11] == b"NETSCAPE2.0" and len(blocks) > 1:
                loops = str(struct.unpack("<H", blocks[1][1:3])[0])
            continue
        if kind != 0x2C:
            sys.exit(f"{path}: unexpected block {kind:#x}")
        left, top, w, h, packed = struct.unpack("<HHHHB", data[pos:pos + 9])
        pos += 9
        table = global_table
        if packed & 0x80:
            n = 3 * (2 << (packed & 7))
            table = data[pos:pos + n]
            pos += n
        if packed & 0x40:
            sys.exit(f"{path}: interlaced frames are not handled")
        minimum = data[pos]
        pos += 1
        compressed = bytearray()
        while data[pos] != 0:
            compressed += data[pos + 1:pos + 1 + data[pos]]
            pos += 1 + data[pos]
        pos += 1
        indices = lzw_decode(compressed, minimum, w * h)
        before = bytes(canvas)
        for y in range(h):
            for x in range(w):
                i = indices[y * w + x] if y * w + x < len(indices) else 0
                if i == transparent:
                    continue
                c = ((top + y) * width + left + x) * 3
                canvas[c:c + 3] = table[i * 3:i * 3 + 3]
        frames.append(bytes(canvas))
        delays.append(delay)
        if disposal == 2:
            for y in range(h):
                for x in range(w):
                    c = ((top + y) * width + left + x) * 3
                    canvas[c:c + 3] = b"\0\0\0"
        elif disposal == 3:
            canvas = bytearray(before)
        transparent, disposal, delay = None, 0, 0
    return width, height, frames, delays, loops


def main():
    path, what = sys.argv[1], sys.argv[2]
    width, height, frames, delays, loops = read_gif(path)
    if what == "info":
        print(width, height, len(frames), delays[0] if delays else 0, loops)
    elif what == "ppm":
        k, out = int(sys.argv[3]), sys.argv[4]
        with open(out, "wb") as f:
            f.write(b"P6 %d %d 255\n" % (width, height) + frames[k])
    elif what == "differ":
        a, b = frames[int(sys.argv[3])], frames[int(sys.argv[4])]
        print(sum(1 for i in range(0, len(a), 3) if a[i:i + 3] != b[i:i + 3]))
    else:
        sys.exit(f"unknown query {what}")


main()

#!/usr/bin/env python3
"""Reads an 8-bit PNG (non-interlaced, grey/RGB/grey+alpha/RGBA, as rasterpipe writes them)
with the standard library alone (zlib; PNG 1.2 §9 filters) and prints what the CLI tests check,
independently of rasterpipe's own reader:

  png_pixels.py FILE size          -> "W H CHANNELS"
  png_pixels.py FILE alpha-box     -> "X0 Y0 X1 Y1 COUNT": the box of pixels with alpha > 0
                                      (inclusive) and their count; "none 0" if none
  png_pixels.py FILE pixel X Y     -> the channel values of one pixel
  png_pixels.py FILE mean          -> each channel's mean over the image
  png_pixels.py FILE bright        -> "COUNT MEAN_X": pixels whose R, G and B are all above
                                      200, and their mean column ("0 -" if none)
"""
import struct
import sys
import zlib


def read_png(path):
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        sys.exit(f"{path}: not a PNG")
    pos, idat, header = 8, b"", None
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    width, height, depth, colour, _, _, interlace = header
    if depth != 8 or interlace != 0 or colour not in (0, 2, 4, 6):
        sys.exit(f"{path}: only 8-bit non-interlaced grey/RGB(A) PNGs")
    channels = {0: 1, 2: 3, 4: 2, 6: 4}[colour]
    raw = zlib.decompress(idat)
    stride = width * channels
    rows, previous = [], bytearray(stride)
    for y in range(height):
        kind = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - channels] if i >= channels else 0
            b = previous[i]
            c = previous[i - channels] if i >= channels else 0
            if kind == 1:
                line[i] = (line[i] + a) & 255
            elif kind == 2:
                line[i] = (line[i] + b) & 255
            elif kind == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif kind == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                predictor = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
                line[i] = (line[i] + predictor) & 255
        rows.append(line)
        previous = line
    return width, height, channels, rows


def main():
    path, what = sys.argv[1], sys.argv[2]
    width, height, channels, rows = read_png(path)
    if what == "size":
        print(width, height, channels)
    elif what == "alpha-box":
        if channels not in (2, 4):
            sys.exit(f"{path}: no alpha channel")
        xs, ys, count = [], [], 0
        for y, row in enumerate(rows):
            for x in range(width):
                if row[x * channels + channels - 1] > 0:
                    xs.append(x)
                    ys.append(y)
                    count += 1
        print(f"{min(xs)} {min(ys)} {max(xs)} {max(ys)} {count}" if count else "none 0")
    elif what == "pixel":
        x, y = int(sys.argv[3]), int(sys.argv[4])
        print(*rows[y][x * channels:(x + 1) * channels])
    elif what == "mean":
        sums = [0] * channels
        for row in rows:
            for i, v in enumerate(row):
                sums[i % channels] += v
        print(*[f"{s / (width * height):.2f}" for s in sums])
    elif what == "bright":
        xs = [x for row in rows for x in range(width) if min(row[x * channels:x * channels + 3]) > 200]
        print(f"{len(xs)} {sum(xs) / len(xs):.1f}" if xs else "0 -")
    else:
        sys.exit(f"unknown query {what}")


main()

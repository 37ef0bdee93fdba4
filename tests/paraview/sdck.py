# SPDX-License-Identifier: GPL-3.0-or-later
"""A small reader of SudoDEM-NG checkpoints (.sdck, format version 2), for tests: the
metadata document (scene, shapes, materials, engines) and the body arrays, read without the
kernel so that a test can compare the kernel's other outputs against the saved state.

Layout (kernel/include/sudodem/kernel/CheckpointFile.hpp): a 64-byte header (magic, format
version, ABI, chunk size, file size, data size, chunk count, CRC), then chunks, each with
its raw length, packed length (high bit: stored, not deflated) and CRC-32 in front, raw
deflate inside. The data: u64 length + CBOR metadata, then one array per body field.
"""

import struct
import zlib

MAGIC = b"SDCK\r\n\x1a\n"
STORED = 0x80000000
# (name, bytes per body) in stream order, as kBodyArrays in kernel/src/CheckpointFile.cpp.
BODY_ARRAYS = [("shape", 4), ("material", 4), ("pos", 24), ("vel", 24), ("angVel", 24), ("angMom", 24),
               ("force", 24), ("torque", 24), ("inertia", 24), ("ori", 32), ("mass", 8), ("aabbMin", 24),
               ("aabbMax", 24), ("color", 24), ("blockedDOFs", 1), ("labelLength", 4)]


def _stream(path):
    with open(path, "rb") as f:
        data = f.read()
    if data[:8] != MAGIC:
        raise ValueError(f"{path}: not a checkpoint")
    version, = struct.unpack_from("<I", data, 8)
    if version != 2:
        raise ValueError(f"{path}: checkpoint format {version}, this reader knows 2")
    file_size, raw_size, chunks = struct.unpack_from("<QQQ", data, 24)
    if struct.unpack_from("<I", data, 60)[0] != zlib.crc32(data[:60]):
        raise ValueError(f"{path}: header CRC")
    if file_size != len(data):
        raise ValueError(f"{path}: {len(data)} bytes, header says {file_size}")
    out, at = [], 64
    for _ in range(chunks):
        raw_len, tag, crc = struct.unpack_from("<III", data, at)
        n = tag & ~STORED
        body = data[at + 12:at + 12 + n]
        if zlib.crc32(body, zlib.crc32(data[at:at + 8])) != crc:
            raise ValueError(f"{path}: chunk CRC")
        piece = body if tag & STORED else zlib.decompress(body, -15)
        if len(piece) != raw_len:
            raise ValueError(f"{path}: chunk length")
        out.append(piece)
        at += 12 + n
    stream = b"".join(out)
    if len(stream) != raw_size:
        raise ValueError(f"{path}: data size")
    return stream


class _Cbor:
    """The subset of CBOR (RFC 8949) nlohmann::json::to_cbor writes."""

    def __init__(self, b):
        self.b, self.i = b, 0

    def _arg(self, info):
        if info < 24:
            return info
        size = {24: 1, 25: 2, 26: 4, 27: 8}[info]
        v = int.from_bytes(self.b[self.i:self.i + size], "big")
        self.i += size
        return v

    def item(self):
        ib = self.b[self.i]
        self.i += 1
        major, info = ib >> 5, ib & 31
        if major == 0:
            return self._arg(info)
        if major == 1:
            return -1 - self._arg(info)
        if major in (2, 3):
            n = self._arg(info)
            s = self.b[self.i:self.i + n]
            self.i += n
            return s if major == 2 else s.decode("utf-8")
        if major == 4:
            return [self.item() for _ in range(self._arg(info))]
        if major == 5:
            d = {}
            for _ in range(self._arg(info)):
                k = self.item()
                d[k] = self.item()
            return d
        if major == 6:  # a tag: the value follows
            self._arg(info)
            return self.item()
        if info == 20:
            return False
        if info == 21:
            return True
        if info in (22, 23):
            return None
        fmt = {25: ">e", 26: ">f", 27: ">d"}[info]
        size = struct.calcsize(fmt)
        v, = struct.unpack_from(fmt, self.b, self.i)
        self.i += size
        return v


def read(path):
    """(metadata dict, bodies dict of lists: shape index, material, pos (x y z), ori (w x y z), mass ...)"""
    s = _stream(path)
    meta_len, = struct.unpack_from("<Q", s, 0)
    meta = _Cbor(s[8:8 + meta_len]).item()
    n = meta["bodies"]["count"]
    at = 8 + meta_len
    bodies = {}
    for name, size in BODY_ARRAYS:
        raw = s[at:at + n * size]
        at += n * size
        if size == 24:
            bodies[name] = [struct.unpack_from("<3d", raw, 24 * k) for k in range(n)]
        elif name == "ori":  # Eigen stores a quaternion as x y z w
            bodies[name] = [(lambda x, y, z, w: (w, x, y, z))(*struct.unpack_from("<4d", raw, 32 * k))
                            for k in range(n)]
        elif name == "mass":
            bodies[name] = list(struct.unpack_from(f"<{n}d", raw))
        elif size == 4:
            bodies[name] = list(struct.unpack_from(f"<{n}i", raw))
        else:
            bodies[name] = list(raw)
    return meta, bodies

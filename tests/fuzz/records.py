"""Test helpers: take dustagg records (.agg, checkpoints) apart and put them back together with a
valid checksum, so that a mutation reaches the check it is aimed at instead of the checksum."""
import json
import os
import struct
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "python"))
import dustagg_io  # noqa: E402


def split(raw):
    """(magic, header dict, data bytes) of a record."""
    m = raw.index(b"\n") + 1
    (n,) = struct.unpack_from("<Q", raw, m)
    return raw[:m], json.loads(raw[m + 8:m + 8 + n]), raw[m + 8 + n:]


def join(magic, header, data, sign=True):
    """A record from its parts: with sign, the checksum is the header's last key and is valid."""
    h = {k: v for k, v in header.items() if k != "checksum"}
    text = json.dumps(h, separators=(",", ":")).encode()
    if not sign:
        return magic + struct.pack("<Q", len(text)) + text + data
    text = text[:-1] + dustagg_io.CHECKSUM_KEY + b"0" * dustagg_io.DIGITS + b'"}'
    raw = bytearray(magic + struct.pack("<Q", len(text)) + text + data)
    at = len(magic) + 8 + len(text) - dustagg_io.DIGITS - 2
    raw[at:at + dustagg_io.DIGITS] = b"%016x" % dustagg_io.xxh64(bytes(raw))
    return bytes(raw)


def array(header, name):
    return next(a for a in header["arrays"] if a["name"] == name)

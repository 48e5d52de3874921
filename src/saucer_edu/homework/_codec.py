"""Light obfuscation of the few reference values that cannot be computed from the library.

Most reference answers are *computed* at check time by calling :mod:`saucer_edu.core` with the
question's parameters, so they are stored nowhere. The rest (for example an exponent that the
student must find) are kept as ``base64(xor(zlib(json(value)), sha256(salt + question)))``.
This is deterrence, not security: it keeps answers out of plain sight in the installed package,
so that a student reading the files does not stumble on them.
"""

from __future__ import annotations

import base64
import hashlib
import json
import zlib

_SALT = b"saucer_edu.homework/v1:"


def _key(question: str) -> bytes:
    return hashlib.sha256(_SALT + question.encode("utf-8")).digest()


def _xor(data: bytes, key: bytes) -> bytes:
    return bytes(b ^ key[i % len(key)] for i, b in enumerate(data))


def encode(question: str, value: object) -> str:
    """Encode a JSON-serialisable ``value`` for question ``question`` (maintainer helper)."""
    raw = zlib.compress(json.dumps(value).encode("utf-8"))
    return base64.b64encode(_xor(raw, _key(question))).decode("ascii")


def decode(question: str, blob: str) -> object:
    """Inverse of :func:`encode`."""
    raw = _xor(base64.b64decode(blob.encode("ascii")), _key(question))
    return json.loads(zlib.decompress(raw).decode("utf-8"))

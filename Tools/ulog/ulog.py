#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""A ULog reader (standard library and numpy): the format of ../shared/reference/ulog.md.

    log = ULog('flight.ulg')
    odometry = log.topic('vehicle_odometry')       # {'timestamp': array, 'q[0]': array, ...}
    log.info['ver_sw'], log.params['MPC_Q_XY'], log.logged_messages, log.dropouts

Columns are named as pyulog names them. Format version 0 (no flag bits message) reads like 1. A file
cut anywhere reads up to its last complete message (`truncated` says so). A message that cannot be
right (unknown type, a size its format contradicts, an unknown subscription, a definition that does
not parse) is reported in `errors` with its byte offset and loses only itself when the messages after
it still look like a stream; otherwise reading resumes where they do again, or at the next sync
message, whichever comes first.
"""
import struct
import sys

import numpy as np

MAGIC = b'ULog\x01\x12\x35'
SYNC = bytes([0x2F, 0x73, 0x13, 0x20, 0x25, 0x0C, 0xBB, 0x12])
TYPES = {
    'int8_t': 'i1', 'uint8_t': 'u1', 'int16_t': '<i2', 'uint16_t': '<u2', 'int32_t': '<i4', 'uint32_t': '<u4',
    'int64_t': '<i8', 'uint64_t': '<u8', 'float': '<f4', 'double': '<f8', 'bool': '?', 'char': 'S1',
}
KNOWN = set(b'BFIMPQADLCSOR')
DATA_SECTION = set(b'ADLCOSR')  # a message of these ends the definitions
MAX_NESTING = 8


class ULogError(Exception):
    pass


def parse_field(text, key=False):
    """'float[3] x' -> ('float', 3, 'x'); count 0 for a scalar. A format's field is named like a
    C identifier; an info or parameter `key` may hold any printable character but a space."""
    kind, name = text.strip().split(' ', 1)
    count = 0
    if '[' in kind:
        kind, rest = kind.split('[', 1)
        if not rest.endswith(']') or not rest[:-1].isdigit():  # char[0]: a string continued ('M')
            raise ULogError(f"field '{text}'")
        count = int(rest[:-1])
    name = name.strip()
    if not kind.isidentifier() or not (name.isprintable() and ' ' not in name and name if key else name.isidentifier()):
        raise ULogError(f"field '{text}'")
    return kind, count, name


class ULog:
    def __init__(self, path):
        with open(path, 'rb') as f:
            self._bytes = f.read()
        self.path = path
        self.version = 0
        self.start_us = 0
        self.formats = {}          # name -> [(type, count, field)], the first definition of each
        self.info = {}
        self.params = {}           # first value of every parameter
        self.param_changes = []    # (offset, name, value) after the definitions
        self.param_defaults = {}   # 'Q' messages: default type bit (0 system, 1 airframe) -> {name: value}
        self.subscriptions = {}    # msg_id -> (format name, multi_id)
        self.logged_messages = []  # 'L': (level, timestamp_us, text)
        self.logged_messages_tagged = {}  # 'C': tag -> [(level, timestamp_us, text)]
        self.dropouts = []         # duration_ms
        self.errors = []           # (offset, what)
        self.truncated = False
        self.info_multiple = {}    # 'M' messages: name -> list of values
        self._appended = []        # offsets where appended data starts
        self._layouts = {}         # msg_id -> (itemsize, trailing padding bytes) of its subscription
        self._lost = set()         # msg_ids whose subscription could not be read: their data is skipped
        self.skipped_data = 0      # data messages of those
        self._rows = {}            # (format name, multi_id) -> list of payloads
        self._dtypes = {}
        self._parse()

    # --- parsing ---
    def _parse(self):
        b = self._bytes
        if len(b) < 16 or b[:7] != MAGIC:
            raise ULogError(f'{self.path}: not a ULog file')
        self.version = b[7]
        self.start_us = struct.unpack_from('<Q', b, 8)[0]
        offset = 16
        self._definitions = True
        while offset < len(b):
            if self._appended and offset >= self._appended[0]:
                offset = self._appended.pop(0)  # a partly written message may precede it
            elif self._appended and offset + 3 <= len(b) and offset + 3 + struct.unpack_from('<H', b, offset)[0] > self._appended[0]:
                offset = self._appended.pop(0)
            if offset + 3 > len(b):
                self.truncated = True
                break
            size, kind = struct.unpack_from('<HB', b, offset)
            if kind in KNOWN and offset + 3 + size > len(b):
                resume = self._resync(offset + 1)
                if resume == len(b):  # nothing after it looks like a stream: the file ends inside it
                    self.truncated = True
                    break
                self.errors.append((offset, f'a message of {size} bytes past the end of the file'))
                offset = resume
                continue
            try:
                if kind not in KNOWN:
                    raise ULogError(f'unknown message type 0x{kind:02x}')
                if kind == ord('B') and offset != 16:
                    raise ULogError("flag bits ('B') after the first message")
                if kind in DATA_SECTION:
                    self._definitions = False
                self._message(chr(kind), b[offset + 3:offset + 3 + size], offset)
            except (ULogError, struct.error, ValueError, KeyError, IndexError, TypeError, UnicodeDecodeError,
                    RecursionError) as e:
                self.errors.append((offset, str(e)))
                following = offset + 3 + size
                if kind in KNOWN and size and self._plausible(following):
                    offset = following  # the message alone is bad: the stream goes on after it
                else:
                    offset = self._resync(offset + 1)  # its header is bad too
                continue
            offset += 3 + size

    def _plausible(self, offset, depth=3):
        """Whether `depth` messages from `offset` look like a ULog stream (or it ends there)."""
        b = self._bytes
        subscribed = set()  # by an 'A' among these messages
        for _ in range(depth):
            if offset == len(b):
                return True
            if offset + 3 > len(b):
                return False
            size, kind = struct.unpack_from('<HB', b, offset)
            if kind not in KNOWN or kind == ord('B') or not size or offset + 3 + size > len(b):
                return False
            if kind == ord('A') and size >= 3:
                subscribed.add(struct.unpack_from('<H', b, offset + 4)[0])
            if kind == ord('D'):
                msg_id = struct.unpack_from('<H', b, offset + 3)[0] if size >= 2 else None
                known = msg_id in self._layouts and size - 2 in self._sizes(msg_id)
                if not (known or msg_id in self._lost or msg_id in subscribed):
                    return False
            offset += 3 + size
        return True

    def _resync(self, offset):
        """The first offset from `offset` on where a plausible stream starts (after a sync message
        if one comes first), or the end of the file."""
        b = self._bytes
        sync = b.find(SYNC, offset)
        limit = min(len(b) if sync < 0 else sync, len(b) - 2)
        for candidate in range(offset, limit):
            if b[candidate + 2] in KNOWN and self._plausible(candidate):
                return candidate
        return len(b) if sync < 0 else sync + len(SYNC)  # the sync payload ends there

    def _sizes(self, msg_id):
        itemsize, trailing = self._layouts[msg_id]
        return (itemsize, itemsize - trailing)

    def _message(self, kind, p, offset):
        if kind == 'B':
            if len(p) < 40:
                raise ULogError('flag bits too short')
            if p[8] & ~1 or any(p[9:16]):
                raise ULogError('incompatible flags set')
            if p[8] & 1:  # data appended: the stream continues at these offsets
                offsets = struct.unpack_from('<3Q', p, 16)
                self._appended = sorted(o for o in offsets if 16 < o <= len(self._bytes))
        elif kind == 'F':
            name, fields = p.decode('ascii').split(':', 1)
            if not name.isidentifier():
                raise ULogError(f"format name '{name}'")
            if name in self.formats:
                raise ULogError(f"format '{name}' defined again")
            self.formats[name] = [parse_field(f) for f in fields.split(';') if f.strip()]
        elif kind in ('I', 'M', 'P', 'Q'):
            start = 1 if kind in ('M', 'Q') else 0  # 'M': is_continued, 'Q': default types
            key_len = p[start]
            key = p[start + 1:start + 1 + key_len].decode('ascii')
            kind_text, count, name = parse_field(key, key=True)
            value = self._value(kind_text, count, p[start + 1 + key_len:])
            if kind == 'Q':
                for bit in range(8):
                    if p[0] & (1 << bit):
                        self.param_defaults.setdefault(bit, {})[name] = value
            elif kind == 'M':
                previous = self.info_multiple.setdefault(name, [])
                if p[0] and previous:
                    previous[-1] += value
                else:
                    previous.append(value)
            elif kind == 'P':
                if self._definitions or name not in self.params:
                    self.params.setdefault(name, value)
                if not self._definitions:
                    self.param_changes.append((offset, name, value))
            else:
                self.info[name] = value
        elif kind == 'A':
            multi_id, msg_id = struct.unpack_from('<BH', p, 0)
            self._lost.add(msg_id)  # until it is read
            name = p[3:].decode('ascii')
            if not name.isidentifier():
                raise ULogError(f"subscription to '{name}'")
            if name not in self.formats:
                raise ULogError(f"subscription to unknown format '{name}'")
            if ('uint64_t', 0, 'timestamp') not in self.formats[name]:
                raise ULogError(f"subscription to '{name}', a format without a uint64_t timestamp")
            dtype = self._dtype(name)
            self._columns(name, np.zeros(0, dtype=dtype), '', {}, top=True)  # every nested format known
            self.subscriptions[msg_id] = (name, multi_id)
            self._layouts[msg_id] = (dtype.itemsize, self._trailing_padding(name))
            self._rows.setdefault((name, multi_id), [])
            self._lost.discard(msg_id)
        elif kind == 'D':
            msg_id = struct.unpack_from('<H', p, 0)[0]
            if msg_id in self._lost:
                self.skipped_data += 1  # its subscription's error says why
                return
            if msg_id not in self.subscriptions:
                raise ULogError(f'data for unknown subscription {msg_id}')
            itemsize, trailing = self._layouts[msg_id]
            size = len(p) - 2
            if size == itemsize:
                self._rows[self.subscriptions[msg_id]].append(p[2:])
            elif size == itemsize - trailing:
                self._rows[self.subscriptions[msg_id]].append(p[2:] + bytes(trailing))  # PX4 leaves the tail padding out
            else:
                raise ULogError(f'data of {size} bytes, its format has {itemsize}')
        elif kind in ('L', 'C'):
            level = p[0]
            start = 3 if kind == 'C' else 1  # 'C': a uint16 tag after the level
            timestamp = struct.unpack_from('<Q', p, start)[0]
            entry = (level - ord('0') if level >= ord('0') else level, timestamp, p[start + 8:].decode('utf-8', 'replace'))
            if kind == 'C':
                self.logged_messages_tagged.setdefault(struct.unpack_from('<H', p, 1)[0], []).append(entry)
            else:
                self.logged_messages.append(entry)
        elif kind in ('R', 'O') and len(p) != 2:
            raise ULogError(f"'{kind}' of {len(p)} bytes")
        elif kind == 'R':
            msg_id = struct.unpack_from('<H', p, 0)[0]
            self.subscriptions.pop(msg_id, None)
            self._layouts.pop(msg_id, None)
            self._lost.discard(msg_id)
        elif kind == 'O':
            self.dropouts.append(struct.unpack_from('<H', p, 0)[0])
        elif kind == 'S':
            if p != SYNC:
                raise ULogError('bad sync magic')

    @staticmethod
    def _value(kind, count, raw):
        if kind == 'char':
            if count and len(raw) != count:  # a writer declares a string's length exactly
                raise ULogError(f'a string of {len(raw)} bytes for char[{count}]')
            return raw.decode('utf-8', 'replace')
        if kind not in TYPES:
            raise ULogError(f"unknown value type '{kind}'")
        dtype = np.dtype(TYPES[kind])
        if len(raw) != dtype.itemsize * max(count, 1):
            raise ULogError(f'a value of {len(raw)} bytes for {kind}[{count}]')
        values = np.frombuffer(raw, dtype=dtype)
        return values.tolist() if count else values[0].item()

    def _trailing_padding(self, name):
        """Bytes of the padding fields that end a format (PX4 may leave them out of 'D')."""
        trailing = 0
        for kind, count, field in reversed(self.formats[name]):
            if not field.startswith('_padding'):
                break
            trailing += self._element(kind, 0).itemsize * max(count, 1)
        return trailing

    def _element(self, kind, depth):
        if kind in TYPES:
            return np.dtype(TYPES[kind])
        if kind in self.formats:
            return self._dtype(kind, depth + 1)  # a nested format
        raise ULogError(f"unknown field type '{kind}'")

    def _dtype(self, name, depth=0):
        if depth > MAX_NESTING:
            raise ULogError(f"format '{name}' nests itself")
        if name not in self._dtypes:
            fields = []
            for kind, count, field in self.formats[name]:
                element = self._element(kind, depth)
                fields.append((field, element, (count,)) if count else (field, element))
            self._dtypes[name] = np.dtype(fields)
        return self._dtypes[name]

    def _columns(self, name, array, prefix, columns, top=False):
        """Flattened as pyulog names them: 'x', 'x[k]' for an array of more than one, nested
        'field.sub' and 'field[k].sub'; only the padding that ends the top-level format left out."""
        fields = self.formats[name]
        if top:
            while fields and fields[-1][2].startswith('_padding'):
                fields = fields[:-1]
        for kind, count, field in fields:
            values = array[field]
            if kind == 'char' and count:
                columns[prefix + field] = np.array([bytes(v).split(b'\0', 1)[0].decode('utf-8', 'replace') for v in values])
            elif kind in self.formats:
                if count > 1:
                    for k in range(count):
                        self._columns(kind, values[:, k], f'{prefix}{field}[{k}].', columns)
                else:
                    self._columns(kind, values[:, 0] if count else values, f'{prefix}{field}.', columns)
            elif count > 1:
                for k in range(count):
                    columns[f'{prefix}{field}[{k}]'] = values[:, k]
            else:
                columns[prefix + field] = values[:, 0] if count else values

    # --- access ---
    def topic_names(self):
        """(format name, multi_id) of every subscription with data."""
        return sorted(key for key, rows in self._rows.items() if rows)

    def topic(self, name, instance=0):
        """Columns of a topic instance: 'timestamp', scalars by name, arrays as 'x[0]', 'x[1]', ...
        (the padding that ends the format left out), every column a numpy array; None if the log
        has no such data."""
        rows = self._rows.get((name, instance))
        if not rows:
            return None
        array = np.frombuffer(b''.join(rows), dtype=self._dtype(name))
        columns = {}
        self._columns(name, array, '', columns, top=True)
        return columns


def main():
    if len(sys.argv) != 2:
        print('usage: ulog.py FILE.ulg', file=sys.stderr)
        return 2
    try:
        log = ULog(sys.argv[1])
    except (OSError, ULogError) as e:
        print(f'error: {e}', file=sys.stderr)
        return 1
    tagged = sum(len(m) for m in log.logged_messages_tagged.values())
    print(f'{log.path}: version {log.version}, start {log.start_us} us, {len(log.params)} parameters, '
          f'{len(log.logged_messages) + tagged} logged strings, '
          f'{len(log.dropouts)} dropouts{", truncated" if log.truncated else ""}')
    for key, value in sorted(log.info.items()):
        print(f'  info {key}: {value}')
    for name, instance in log.topic_names():
        columns = log.topic(name, instance)
        print(f'  {name}[{instance}]: {len(columns["timestamp"])} samples, {len(columns) - 1} fields')
    for offset, what in log.errors:
        print(f'  corrupt message at byte {offset}: {what}')
    return 1 if log.errors else 0


if __name__ == '__main__':
    sys.exit(main())

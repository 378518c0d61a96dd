#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""A ULog reader (standard library and numpy): the format of ../shared/reference/ulog.md.

    log = ULog('flight.ulg')
    odometry = log.topic('vehicle_odometry')       # {'timestamp': array, 'q[0]': array, ...}
    log.info['ver_sw'], log.params['MPC_Q_XY'], log.logged_messages, log.dropouts

A file cut anywhere reads up to its last complete message (`truncated` says so). A message that
cannot be right (unknown type, a size its format contradicts, an unknown subscription) is
reported in `errors` with its byte offset, and reading resumes at the next sync message.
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


class ULogError(Exception):
    pass


def parse_field(text):
    """'float[3] x' -> ('float', 3, 'x'); count 0 for a scalar."""
    kind, name = text.strip().split(' ', 1)
    count = 0
    if '[' in kind:
        kind, rest = kind.split('[', 1)
        count = int(rest.rstrip(']'))
    return kind, count, name.strip()


class ULog:
    def __init__(self, path):
        with open(path, 'rb') as f:
            self._bytes = f.read()
        self.path = path
        self.start_us = 0
        self.formats = {}          # name -> [(type, count, field)]
        self.info = {}
        self.params = {}           # first value of every parameter
        self.param_changes = []    # (offset, name, value) after the definitions
        self.subscriptions = {}    # msg_id -> (format name, multi_id)
        self.logged_messages = []  # (level, timestamp_us, text)
        self.dropouts = []         # duration_ms
        self.errors = []           # (offset, what)
        self.truncated = False
        self.info_multiple = {}    # 'M' messages: name -> list of values
        self.param_defaults = {}   # 'Q' messages
        self._appended = []        # offsets where appended data starts
        self._raw = {}             # msg_id -> list of payloads
        self._dtypes = {}
        self._parse()

    # --- parsing ---
    def _parse(self):
        b = self._bytes
        if len(b) < 16 or b[:7] != MAGIC:
            raise ULogError(f'{self.path}: not a ULog file')
        self.start_us = struct.unpack_from('<Q', b, 8)[0]
        offset = 16
        definitions = True
        first = True
        while offset < len(b):
            if self._appended and offset >= self._appended[0]:
                offset = self._appended.pop(0)  # a partly written message may precede it
            elif self._appended and offset + 3 <= len(b) and offset + 3 + struct.unpack_from('<H', b, offset)[0] > self._appended[0]:
                offset = self._appended.pop(0)
            if offset + 3 > len(b):
                self.truncated = True
                break
            size, kind = struct.unpack_from('<HB', b, offset)
            if offset + 3 + size > len(b):
                self.truncated = True
                break
            payload = b[offset + 3:offset + 3 + size]
            try:
                if kind not in KNOWN:
                    raise ULogError(f'unknown message type 0x{kind:02x}')
                if first and kind != ord('B'):
                    raise ULogError("the flag bits ('B') must come first")
                first = False
                if kind in (ord('A'), ord('D'), ord('L'), ord('O'), ord('S'), ord('R')):
                    definitions = False
                self._message(chr(kind), payload, offset, definitions)
            except (ULogError, struct.error, ValueError, UnicodeDecodeError) as e:
                self.errors.append((offset, str(e)))
                resume = b.find(SYNC, offset + 3)
                if resume < 0:
                    break
                offset = resume + len(SYNC)  # the sync payload ends there
                continue
            offset += 3 + size

    def _message(self, kind, p, offset, definitions):
        if kind == 'B':
            if len(p) < 40:
                raise ULogError('flag bits too short')
            if p[8] & ~1 or any(p[9:16]):
                raise ULogError('incompatible flags set')
            if p[8] & 1:  # data appended: the stream continues at these offsets
                self._appended = sorted(o for o in struct.unpack_from('<3Q', p, 16) if o)
        elif kind == 'F':
            name, fields = p.decode('ascii').split(':', 1)
            self.formats[name] = [parse_field(f) for f in fields.split(';') if f.strip()]
        elif kind in ('I', 'M', 'P', 'Q'):
            start = 1 if kind in ('M', 'Q') else 0  # 'M': is_continued, 'Q': default types
            key_len = p[start]
            key = p[start + 1:start + 1 + key_len].decode('ascii')
            kind_text, count, name = parse_field(key)
            value = self._value(kind_text, count, p[start + 1 + key_len:])
            if kind == 'Q':
                self.param_defaults[name] = value
            elif kind == 'M':
                previous = self.info_multiple.setdefault(name, [])
                if p[0] and previous:
                    previous[-1] += value
                else:
                    previous.append(value)
            elif kind == 'P':
                if definitions or name not in self.params:
                    self.params.setdefault(name, value)
                if not definitions:
                    self.param_changes.append((offset, name, value))
            else:
                self.info[name] = value
        elif kind == 'A':
            multi_id, msg_id = struct.unpack_from('<BH', p, 0)
            name = p[3:].decode('ascii')
            if name not in self.formats:
                raise ULogError(f"subscription to unknown format '{name}'")
            self.subscriptions[msg_id] = (name, multi_id)
            self._raw.setdefault(msg_id, [])
        elif kind == 'D':
            msg_id = struct.unpack_from('<H', p, 0)[0]
            if msg_id not in self.subscriptions:
                raise ULogError(f'data for unknown subscription {msg_id}')
            name = self.subscriptions[msg_id][0]
            dtype = self._dtype(name)
            size = len(p) - 2
            if size == dtype.itemsize:
                self._raw[msg_id].append(p[2:])
            elif size == dtype.itemsize - self._trailing_padding(name):
                self._raw[msg_id].append(p[2:] + bytes(dtype.itemsize - size))  # PX4 leaves the tail padding out
            else:
                raise ULogError(f'data of {size} bytes, its format has {dtype.itemsize}')
        elif kind in ('L', 'C'):
            level = p[0]
            start = 3 if kind == 'C' else 1  # 'C': a uint16 tag after the level
            timestamp = struct.unpack_from('<Q', p, start)[0]
            self.logged_messages.append((level - ord('0') if level >= ord('0') else level, timestamp,
                                         p[start + 8:].decode('utf-8', 'replace')))
        elif kind == 'R':
            self.subscriptions.pop(struct.unpack_from('<H', p, 0)[0], None)
        elif kind == 'O':
            self.dropouts.append(struct.unpack_from('<H', p, 0)[0])
        elif kind == 'S':
            if p[:8] != SYNC:
                raise ULogError('bad sync magic')

    @staticmethod
    def _value(kind, count, raw):
        if kind == 'char':
            return raw.decode('utf-8', 'replace')
        dtype = np.dtype(TYPES[kind])
        values = np.frombuffer(raw[:dtype.itemsize * max(count, 1)], dtype=dtype)
        return values.tolist() if count else values[0].item()

    def _trailing_padding(self, name):
        kind, count, field = self.formats[name][-1]
        return self._element(kind).itemsize * max(count, 1) if field.startswith('_padding') else 0

    def _element(self, kind):
        if kind in TYPES:
            return np.dtype(TYPES[kind])
        if kind in self.formats:
            return self._dtype(kind)  # a nested format
        raise ULogError(f"unknown field type '{kind}'")

    def _dtype(self, name):
        if name not in self._dtypes:
            fields = []
            for kind, count, field in self.formats[name]:
                element = self._element(kind)
                fields.append((field, element, (count,)) if count else (field, element))
            self._dtypes[name] = np.dtype(fields)
        return self._dtypes[name]

    def _columns(self, name, array, prefix, columns):
        for kind, count, field in self.formats[name]:
            if field.startswith('_padding'):
                continue
            values = array[field]
            if kind == 'char' and count:
                columns[prefix + field] = np.array([bytes(v).split(b'\0', 1)[0].decode('utf-8', 'replace') for v in values])
            elif kind in self.formats:  # nested: 'field.sub' (arrays 'field[k].sub'), as pyulog names them
                for k in range(max(count, 1)):
                    inner = values[:, k] if count else values
                    self._columns(kind, inner, f'{prefix}{field}[{k}].' if count else f'{prefix}{field}.', columns)
            elif count:
                for k in range(count):
                    columns[f'{prefix}{field}[{k}]'] = values[:, k]
            else:
                columns[prefix + field] = values

    # --- access ---
    def topic_names(self):
        """(format name, multi_id) of every subscription with data."""
        return sorted({self.subscriptions[i] for i, rows in self._raw.items() if rows})

    def topic(self, name, instance=0):
        """Columns of a topic instance: 'timestamp', scalars by name, arrays as 'x[0]', 'x[1]', ...
        (padding left out), every column a numpy array; None if the log has no such data."""
        ids = [i for i, (n, m) in self.subscriptions.items() if n == name and m == instance]
        rows = [r for i in ids for r in self._raw[i]]
        if not rows:
            return None
        array = np.frombuffer(b''.join(rows), dtype=self._dtype(name))
        columns = {}
        self._columns(name, array, '', columns)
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
    print(f'{log.path}: start {log.start_us} us, {len(log.params)} parameters, {len(log.logged_messages)} logged strings, '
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

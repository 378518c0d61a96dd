#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Generates C++ structs, topic metadata and printers from PX4-syntax .msg files.

Per message Foo.msg (type foo): uORB/topics/foo.hpp with `struct foo_s`, one `uORB::Topic<foo_s>`
constant per topic in namespace `topic`, and the printer used by `listener`. One topics.cpp holds
the printers and the table of all topics.

Layout: `timestamp` first, then fields sorted by element alignment (largest first, stable), so the
struct has no implicit padding; the tail is padded to 8 bytes with a field `_paddingN`. The ULog
field string lists exactly the bytes of the struct, so the logger can write it as it is.
"""
import argparse
import os
import re
import sys

PRIMITIVES = {
    # msg type: (C++ type, ULog type, size)
    'bool': ('bool', 'bool', 1),
    'char': ('char', 'char', 1),
    'int8': ('int8_t', 'int8_t', 1),
    'uint8': ('uint8_t', 'uint8_t', 1),
    'int16': ('int16_t', 'int16_t', 2),
    'uint16': ('uint16_t', 'uint16_t', 2),
    'int32': ('int32_t', 'int32_t', 4),
    'uint32': ('uint32_t', 'uint32_t', 4),
    'int64': ('int64_t', 'int64_t', 8),
    'uint64': ('uint64_t', 'uint64_t', 8),
    'float32': ('float', 'float', 4),
    'float64': ('double', 'double', 8),
}
NAME_RE = re.compile(r'^[a-z][a-z0-9_]*$')
CONST_RE = re.compile(r'^[A-Z][A-Z0-9_]*$')
FIELD_RE = re.compile(r'^(\w+)(?:\[(\d+)\])?\s+(\w+)\s*(?:=\s*(\S+))?\s*(?:#\s*(.*))?$')
DEFAULT_QUEUE = 1


class MsgError(Exception):
    pass


class Field:
    def __init__(self, msg_type, name, count, comment):
        self.msg_type = msg_type
        self.name = name
        self.count = count  # None for a scalar
        self.comment = comment
        self.cpp, self.ulog, self.size = PRIMITIVES[msg_type]

    @property
    def total_size(self):
        return self.size * (self.count or 1)


class Message:
    def __init__(self, path):
        self.path = path
        base = os.path.splitext(os.path.basename(path))[0]
        self.name = re.sub(r'(?<!^)(?=[A-Z])', '_', base).lower()
        self.fields = []
        self.constants = []  # (cpp type, name, value, comment)
        self.topics = [self.name]
        self.queue = DEFAULT_QUEUE
        self.parse()
        self.layout()

    def fail(self, line_no, what):
        raise MsgError(f'{self.path}:{line_no}: {what}')

    def parse(self):
        with open(self.path, encoding='utf-8') as f:
            lines = f.read().splitlines()
        names = set()
        for line_no, raw in enumerate(lines, 1):
            line = raw.strip()
            if not line:
                continue
            if line.startswith('#'):
                m = re.match(r'^#\s*TOPICS\s+(.+)$', line)
                if m:
                    self.topics = m.group(1).split()
                    for t in self.topics:
                        if not NAME_RE.match(t):
                            self.fail(line_no, f"bad topic name '{t}'")
                continue
            m = FIELD_RE.match(line)
            if not m:
                self.fail(line_no, f"cannot parse '{line}'")
            msg_type, count, name, value, comment = m.groups()
            if msg_type not in PRIMITIVES:
                self.fail(line_no, f"unknown type '{msg_type}' (nested messages are not supported; use arrays)")
            if name in names:
                self.fail(line_no, f"duplicate name '{name}'")
            names.add(name)
            if value is not None:
                if count is not None or not CONST_RE.match(name):
                    self.fail(line_no, f"constant '{name}' must be an UPPER_CASE scalar")
                if name == 'ORB_QUEUE_LENGTH':
                    self.queue = int(value, 0)
                    if self.queue < 1 or self.queue > 255 or self.queue & (self.queue - 1):
                        self.fail(line_no, 'ORB_QUEUE_LENGTH must be a power of two in [1, 128]')
                self.constants.append((PRIMITIVES[msg_type][0], name, value, comment or ''))
                continue
            if not NAME_RE.match(name) or name.startswith('_'):
                self.fail(line_no, f"field name '{name}' must be lower_case")
            n = int(count) if count is not None else None
            if n is not None and n < 1:
                self.fail(line_no, 'array length must be positive')
            self.fields.append(Field(msg_type, name, n, comment or ''))
        if not self.fields or self.fields[0].name != 'timestamp' or self.fields[0].msg_type != 'uint64' \
                or self.fields[0].count is not None:
            raise MsgError(f'{self.path}: the first field must be "uint64 timestamp"')

    def layout(self):
        rest = sorted(self.fields[1:], key=lambda f: -f.size)
        self.fields = [self.fields[0]] + rest
        size = sum(f.total_size for f in self.fields)
        self.size_no_padding = size
        self.padding = (-size) % 8
        self.size = size + self.padding

    def ulog_fields(self):
        parts = []
        for f in self.fields:
            t = f.ulog + (f'[{f.count}]' if f.count else '')
            parts.append(f'{t} {f.name};')
        if self.padding:
            parts.append(f'uint8_t[{self.padding}] _padding0;')
        return ''.join(parts)


def header(msg):
    out = [f'// Generated from {os.path.basename(msg.path)} by Tools/msg/generate_msgs.py. Do not edit.',
           '#pragma once', '', '#include <cstdint>', '#include <string>', '',
           '#include <uORB/Topic.hpp>', '#include <uORB/topics/topic_ids.hpp>', '',
           f'struct {msg.name}_s {{']
    for f in msg.fields:
        arr = f'[{f.count}]' if f.count else ''
        comment = f'  // {f.comment}' if f.comment else ''
        out.append(f'\t{f.cpp} {f.name}{arr};{comment}')
    if msg.padding:
        out.append(f'\tuint8_t _padding0[{msg.padding}];  // explicit so the struct has no hidden bytes')
    for cpp, name, value, comment in msg.constants:
        c = f'  // {comment}' if comment else ''
        out.append(f'\tstatic constexpr {cpp} {name} = {value};{c}')
    out += ['};', '',
            f'static_assert(sizeof({msg.name}_s) == {msg.size}, "generated layout of {msg.name}_s");', '',
            f'void print_message_{msg.name}(const void *data, std::string &out);', '',
            'namespace topic', '{']
    for t in msg.topics:
        out.append(f'inline constexpr orb_metadata {t}_metadata{{"{t}", "{msg.name}", '
                   f'"{msg.ulog_fields()}", {msg.size}, {msg.size_no_padding}, {msg.queue}, '
                   f'uORB::topic_id::{t}, &print_message_{msg.name}}};')
        out.append(f'inline constexpr uORB::Topic<{msg.name}_s> {t}{{&{t}_metadata}};')
    out += ['}  // namespace topic', '']
    return '\n'.join(out)


def printer(msg):
    out = [f'void print_message_{msg.name}(const void *data, std::string &out)', '{',
           f'\tconst {msg.name}_s &m = *static_cast<const {msg.name}_s *>(data);']
    for f in msg.fields:
        if f.count:
            if f.msg_type == 'char':
                out.append(f'\tuORB::print_field(out, "{f.name}", m.{f.name}, {f.count});')
            else:
                out.append(f'\tuORB::print_array(out, "{f.name}", m.{f.name}, {f.count});')
        else:
            out.append(f'\tuORB::print_field(out, "{f.name}", m.{f.name});')
    out.append('}')
    return '\n'.join(out)


def topic_ids(messages):
    topics = sorted(t for m in messages for t in m.topics)
    out = ['// Generated by Tools/msg/generate_msgs.py. Do not edit.', '#pragma once', '',
           '#include <cstdint>', '', 'namespace uORB', '{', '',
           '/// Dense ids of all topics, in name order; index into all_topics().',
           'namespace topic_id', '{']
    for i, t in enumerate(topics):
        out.append(f'inline constexpr uint16_t {t} = {i};')
    out += ['}  // namespace topic_id', '', f'inline constexpr uint16_t topic_count = {len(topics)};', '',
            '}  // namespace uORB', '']
    return '\n'.join(out), topics


def sources(messages, topics):
    out = ['// Generated by Tools/msg/generate_msgs.py. Do not edit.', '#include <uORB/topics/all_topics.hpp>',
           '#include <uORB/Printing.hpp>', '']
    for m in messages:
        out.append(f'#include <uORB/topics/{m.name}.hpp>')
    out.append('')
    for m in messages:
        out.append(printer(m))
        out.append('')
    out += ['namespace uORB', '{', '', 'static constexpr const orb_metadata *kAllTopics[] = {']
    for t in topics:
        out.append(f'\t&topic::{t}_metadata,')
    out += ['};', '', 'std::span<const orb_metadata *const> all_topics()', '{', '\treturn kAllTopics;', '}', '',
            'const orb_metadata *find_topic(std::string_view name)', '{',
            '\tfor (const orb_metadata *meta : kAllTopics) {', '\t\tif (name == meta->o_name) {',
            '\t\t\treturn meta;', '\t\t}', '\t}', '', '\treturn nullptr;', '}', '', '}  // namespace uORB', '']
    return '\n'.join(out)


ALL_TOPICS_HPP = '''// Generated by Tools/msg/generate_msgs.py. Do not edit.
#pragma once

#include <span>
#include <string_view>

#include <uORB/Topic.hpp>

namespace uORB
{

/// Every topic of the build, in name order (index == o_id).
std::span<const orb_metadata *const> all_topics();

/// The topic called `name`, or nullptr.
const orb_metadata *find_topic(std::string_view name);

}  // namespace uORB
'''


def write_if_changed(path, text):
    if os.path.exists(path):
        with open(path, encoding='utf-8') as f:
            if f.read() == text:
                return
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, 'w', encoding='utf-8') as f:
        f.write(text)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--out', required=True, help='output include directory')
    ap.add_argument('--list-outputs', action='store_true', help='print the files that would be written')
    ap.add_argument('msgs', nargs='+')
    args = ap.parse_args()
    try:
        messages = [Message(p) for p in args.msgs]
        seen = {}
        for m in messages:
            for t in m.topics:
                if t in seen:
                    raise MsgError(f'{m.path}: topic {t} already defined by {seen[t]}')
                seen[t] = m.path
    except MsgError as e:
        print(f'generate_msgs: {e}', file=sys.stderr)
        return 1
    topics_dir = os.path.join(args.out, 'uORB', 'topics')
    outputs = [os.path.join(topics_dir, f'{m.name}.hpp') for m in messages]
    outputs += [os.path.join(topics_dir, 'topic_ids.hpp'), os.path.join(topics_dir, 'all_topics.hpp'),
                os.path.join(args.out, 'topics.cpp')]
    if args.list_outputs:
        print(';'.join(outputs))
        return 0
    ids, topics = topic_ids(messages)
    write_if_changed(os.path.join(topics_dir, 'topic_ids.hpp'), ids)
    write_if_changed(os.path.join(topics_dir, 'all_topics.hpp'), ALL_TOPICS_HPP)
    for m in messages:
        write_if_changed(os.path.join(topics_dir, f'{m.name}.hpp'), header(m))
    write_if_changed(os.path.join(args.out, 'topics.cpp'), sources(messages, topics))
    return 0


if __name__ == '__main__':
    sys.exit(main())

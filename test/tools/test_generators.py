#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""The message and parameter generators: layouts they emit and inputs they refuse."""
import os
import subprocess
import sys
import tempfile
import unittest

ROOT = None


def run(tool, *args):
    return subprocess.run(['/usr/bin/python3', os.path.join(ROOT, 'Tools', tool), *args],
                          capture_output=True, text=True)


class MsgGenerator(unittest.TestCase):
    def generate(self, text, name='Sample.msg'):
        tmp = tempfile.mkdtemp()
        path = os.path.join(tmp, name)
        with open(path, 'w') as f:
            f.write(text)
        return run('msg/generate_msgs.py', '--out', os.path.join(tmp, 'out'), path), tmp

    def test_layout_sorted_and_padded(self):
        result, tmp = self.generate('uint64 timestamp\nuint8 flag\nfloat32[3] x\nuint16 n\n'
                                    'uint8 ORB_QUEUE_LENGTH = 4\n# TOPICS sample sample_copy\n')
        self.assertEqual(result.returncode, 0, result.stderr)
        with open(os.path.join(tmp, 'out', 'uORB', 'topics', 'sample.hpp')) as f:
            header = f.read()
        # 8 + 12 + 2 + 1 = 23 bytes, padded to 24; largest alignment first after timestamp.
        self.assertIn('"uint64_t timestamp;float[3] x;uint16_t n;uint8_t flag;uint8_t[1] _padding0;", 24, 23, 4', header)
        self.assertIn('sample_copy_metadata', header)

    def test_errors_name_file_and_line(self):
        cases = {
            'float32 x\n': 'first field must be "uint64 timestamp"',
            'uint64 timestamp\nfoo32 x\n': ':2: unknown type',
            'uint64 timestamp\nuint8 x\nuint8 x\n': ':3: duplicate name',
            'uint64 timestamp\nuint8 ORB_QUEUE_LENGTH = 3\n': 'power of two',
            'uint64 timestamp\nthis is not a field\n': ':2: cannot parse',
        }
        for text, message in cases.items():
            result, _ = self.generate(text)
            self.assertEqual(result.returncode, 1, text)
            self.assertIn(message, result.stderr, text)

    def test_repository_messages_generate(self):
        msg_dir = os.path.join(ROOT, 'msg')
        files = [os.path.join(msg_dir, f) for f in sorted(os.listdir(msg_dir)) if f.endswith('.msg')]
        result = run('msg/generate_msgs.py', '--out', tempfile.mkdtemp(), *files)
        self.assertEqual(result.returncode, 0, result.stderr)


class ParamGenerator(unittest.TestCase):
    def generate(self, text):
        tmp = tempfile.mkdtemp()
        path = os.path.join(tmp, 'p.yaml')
        with open(path, 'w') as f:
            f.write(text)
        return run('params/generate_params.py', '--out', os.path.join(tmp, 'parameters.hpp'), path), tmp

    def test_table(self):
        result, tmp = self.generate('group: G\nparameters:\n'
                                    '  B_P:\n    type: int32\n    default: 2\n    min: 0\n    max: 5\n    description: b\n'
                                    '  A_P:\n    type: float\n    default: 0.5\n    min: 0\n    max: 1\n    unit: m\n'
                                    '    description: a\n    reboot_required: true\n')
        self.assertEqual(result.returncode, 0, result.stderr)
        with open(os.path.join(tmp, 'parameters.hpp')) as f:
            header = f.read()
        self.assertLess(header.index('\tA_P,'), header.index('\tB_P,'), 'sorted by name')
        self.assertIn('ParamValue::of_float(0.5f)', header)
        self.assertIn('ParamValue::of_int(2)', header)

    def test_refuses_bad_declarations(self):
        base = '  X_P:\n    type: {t}\n    default: {d}\n    min: 0\n    max: 1\n    description: x\n'
        cases = {
            base.format(t='double', d=0): 'type must be float or int32',
            base.format(t='float', d=2): 'outside',
            base.format(t='int32', d=0.5): 'must be an int32',
            base.format(t='float', d='abc'): 'must be a number',
            '  lower:\n    type: float\n': 'UPPER_CASE',
            '  X_P:\n    type: float\n    default: 0\n    min: 0\n    max: 1\n    description: x\n    colour: red\n':
                'unknown keys',
        }
        for body, message in cases.items():
            result, _ = self.generate('group: G\nparameters:\n' + body)
            self.assertEqual(result.returncode, 1, body)
            self.assertIn(message, result.stderr, body)


if __name__ == '__main__':
    ROOT = sys.argv.pop(1)
    unittest.main(verbosity=2)

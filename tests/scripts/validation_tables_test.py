#!/usr/bin/python3
"""docs/data/validation_tables.py, the script that builds docs/validation.md's compact tables,
on a real (tiny) campaign: examples/campaign_quick.toml. It reads the campaign's CSV files by
column name, so a renamed column would break the documentation silently; this test says so.
Independent check: the counts it prints (F_c > F_mean, friction drops) recounted here from the
runs' own per_snapshot.csv files."""
import csv, os, subprocess, sys, tempfile, unittest

GOUGE = os.environ['GOUGE_BINARY']
SOURCE = os.environ['GOUGE_SOURCE_DIR']


def table_rows(markdown, first_header):
    """The body rows of the Markdown table whose header starts with first_header."""
    blocks = markdown.strip().split('\n\n')
    for block in blocks:
        lines = block.split('\n')
        if lines[0].startswith('| ' + first_header):
            return [[c.strip() for c in l.strip().strip('|').split('|')] for l in lines[2:]]
    raise AssertionError(f'no table starting with {first_header!r} in:\n{markdown}')


class ValidationTables(unittest.TestCase):
    def test_quick_campaign(self):
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, 'quick')
            subprocess.run([GOUGE, 'campaign', os.path.join(SOURCE, 'examples', 'campaign_quick.toml'),
                            '-o', out], check=True, capture_output=True)
            text = subprocess.run([sys.executable, os.path.join(SOURCE, 'docs', 'data', 'validation_tables.py'), out],
                                  check=True, capture_output=True, text=True).stdout
            with open(os.path.join(out, 'table1.csv')) as f:
                runs = [r['run'] for r in csv.DictReader(f)]
            self.assertGreaterEqual(len(runs), 2)
            friction = table_rows(text, 'run | paper row')
            ratios = table_rows(text, 'run | snapshots')
            statements = table_rows(text, 'run | F_c > F_mean')
            self.assertEqual([r[0] for r in friction], runs)
            self.assertEqual([r[0] for r in ratios], runs)
            self.assertEqual([r[0] for r in statements], runs)
            for row in statements:
                with open(os.path.join(out, 'runs', row[0], 'analysis', 'per_snapshot.csv')) as f:
                    shear = [r for r in csv.DictReader(f) if r['stage'] == 'shear']
                above = sum(float(r['F_c']) > float(r['F_mean']) for r in shear)
                self.assertEqual(row[1], f'{above}/{len(shear)}')
                # K+1 at drops: up/down, recounted from consecutive snapshots.
                up = down = 0
                for a, b in zip(shear, shear[1:]):
                    if float(b['friction']) < float(a['friction']):
                        dk = float(b['K_plus_1']) - float(a['K_plus_1'])
                        up += dk > 0
                        down += dk < 0
                self.assertTrue(row[8].startswith(f'{up}/{down} ('), (row[8], up, down))
            # The friction column is mean ± std, as in the campaign's table1.csv.
            with open(os.path.join(out, 'table1.csv')) as f:
                first = next(csv.DictReader(f))
            self.assertEqual(friction[0][8], f"{float(first['friction_mean']):.3f} ± {float(first['friction_std']):.3f}")


if __name__ == '__main__':
    unittest.main()

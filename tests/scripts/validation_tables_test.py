#!/usr/bin/python3
"""docs/data/validation_tables.py, the script that builds docs/validation.md's tables.

1. On a real (tiny) campaign, examples/campaign_quick.toml (needs GOUGE_BINARY; skipped
   without it): the script reads the campaign's CSV files by column name, so a renamed column
   would break the documentation silently; this test says so.
2. On the committed main campaign (docs/data/campaign, no binary needed): the tables
   docs/validation.md shows.
Independent checks in both: the counts it prints (F_c > F_mean, rises / falls at friction
drops) recounted here from the runs' own per_snapshot.csv files; its autocorrelation-corrected
p-values never below gouge's uncorrected ones (statements.csv), and equal to them where both
series have a lag-1 autocorrelation <= 0 (n_eff = n), which checks its Student t against
gouge's own; the t tail recomputed here by numerical integration."""
import csv, math, os, subprocess, sys, tempfile, unittest

SOURCE = os.environ.get('GOUGE_SOURCE_DIR') or os.path.dirname(os.path.dirname(
    os.path.dirname(os.path.abspath(__file__))))
SCRIPT = os.path.join(SOURCE, 'docs', 'data', 'validation_tables.py')


def table_rows(markdown, first_header):
    """(header, body rows) of the Markdown table whose header starts with first_header."""
    for block in markdown.strip().split('\n\n'):
        lines = block.split('\n')
        if lines[0].startswith('| ' + first_header):
            cells = lambda l: [c.strip() for c in l.strip().strip('|').split('|')]
            return cells(lines[0]), [cells(l) for l in lines[2:]]
    raise AssertionError(f'no table starting with {first_header!r} in:\n{markdown}')


def shear_rows(path):
    with open(path) as f:
        return [r for r in csv.DictReader(f) if r['stage'] == 'shear']


def lag1(x):
    if len(x) < 3:
        return 0.0
    m = sum(x) / len(x)
    d = [v - m for v in x]
    den = sum(v * v for v in d)
    return sum(a * b for a, b in zip(d, d[1:])) / den if den > 0 else 0.0


def t_two_sided(t, df, steps=20000):
    """2 P(T > |t|) by Simpson's rule on the density over u = atan(x) (independent of the
    script's incomplete beta)."""
    c = math.exp(math.lgamma((df + 1) / 2) - math.lgamma(df / 2)) / math.sqrt(df * math.pi)
    a, b = math.atan(abs(t)), math.pi / 2
    f = lambda u: 0.0 if u >= b else c * (1 + math.tan(u) ** 2 / df) ** (-(df + 1) / 2) / math.cos(u) ** 2
    h = (b - a) / steps
    s = f(a) + f(b) + sum((4 if k % 2 else 2) * f(a + k * h) for k in range(1, steps))
    return 2 * s * h / 3


def split(cell):
    """'+0.62 (0.012)' or '14/10 (0.54)' -> ('+0.62', 0.012); p nan where printed '-'."""
    value, p = cell.split(' (')
    p = p.rstrip(')')
    return value, float('nan') if p == '-' else float(p)


def number(text):
    try:
        return float(text)
    except ValueError:
        return float('nan')


class Checks:
    def check_statements(self, text, per_snapshot_path, statements_csv):
        header, body = table_rows(text, 'run | F_c > F_mean')
        col = {h: i for i, h in enumerate(header)}
        with open(statements_csv) as f:
            gouge = {r['run']: r for r in csv.DictReader(f)}
        for row in body:
            run = row[0]
            shear = shear_rows(per_snapshot_path(run))
            above = sum(float(r['F_c']) > float(r['F_mean']) for r in shear)
            self.assertEqual(row[col['F_c > F_mean']], f'{above}/{len(shear)}')
            mu = [float(r['friction']) for r in shear]
            for name, key, csv_key in (('K+1', 'K_plus_1', 'Kp1'), ('F_c', 'F_c', 'Fc'),
                                       ('F_c/F_max', 'F_c_rel', 'Fc_rel')):
                x = [float(r[key]) for r in shear]
                up = down = 0
                for k in range(len(x) - 1):
                    if mu[k + 1] < mu[k]:
                        up += x[k + 1] > x[k]
                        down += x[k + 1] < x[k]
                value, p = split(row[col[f'{name} at drops: up/down (p)']])
                self.assertEqual(value, f'{up}/{down}', (run, name))
                p_gouge = number(gouge[run][csv_key + '_sign_p'])
                if p == p and p_gouge == p_gouge:
                    self.assertGreaterEqual(p, p_gouge * 0.99 - 1e-12)
            for name, key, csv_key in (('F_c', 'F_c', 'Fc'), ('F_c/F_max', 'F_c_rel', 'Fc_rel'),
                                       ('K+1', 'K_plus_1', 'Kp1')):
                x = [float(r[key]) for r in shear]
                value, p = split(row[col[f'r({name}, mu) (p)']])
                p_gouge = number(gouge[run][csv_key + '_friction_p'])
                if not (p == p and p_gouge == p_gouge) or len(x) < 4:
                    continue        # too few snapshots for a p-value
                self.assertEqual(value, f"{float(gouge[run][csv_key + '_friction_r']):+.2f}")
                self.assertGreaterEqual(p, float(f'{p_gouge:.2g}') * 0.99, (run, name))
                if lag1(x) <= 0 or lag1(mu) <= 0:
                    # n_eff = n: the script's p is gouge's.
                    self.assertEqual(p, float(f'{p_gouge:.2g}'), (run, name))
                # Its p recomputed: n_eff from the lag-1 autocorrelations, t by integration.
                r = float(gouge[run][csv_key + '_friction_r'])
                rho = max(0.0, lag1(x)) * max(0.0, lag1(mu))
                ne = len(x) * (1 - rho) / (1 + rho)
                if ne > 2:
                    mine = t_two_sided(r * math.sqrt((ne - 2) / (1 - r * r)), ne - 2)
                    self.assertAlmostEqual(p, float(f'{mine:.2g}'),
                                           delta=0.051 * max(p, 1e-300) + 1e-12, msg=(run, name))


class QuickCampaign(unittest.TestCase, Checks):
    @unittest.skipUnless(os.environ.get('GOUGE_BINARY'), 'GOUGE_BINARY not set (needs a build)')
    def test_quick_campaign(self):
        gouge = os.environ['GOUGE_BINARY']
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, 'quick')
            subprocess.run([gouge, 'campaign', os.path.join(SOURCE, 'examples', 'campaign_quick.toml'),
                            '-o', out], check=True, capture_output=True)
            text = subprocess.run([sys.executable, SCRIPT, out],
                                  check=True, capture_output=True, text=True).stdout
            with open(os.path.join(out, 'table1.csv')) as f:
                runs = [r['run'] for r in csv.DictReader(f)]
            self.assertGreaterEqual(len(runs), 2)
            _, friction = table_rows(text, 'run | paper row')
            _, ratios = table_rows(text, 'run | snapshots')
            _, statements = table_rows(text, 'run | F_c > F_mean')
            self.assertEqual([r[0] for r in friction], runs)
            self.assertEqual([r[0] for r in ratios], runs)
            self.assertEqual([r[0] for r in statements], runs)
            self.check_statements(
                text, lambda run: os.path.join(out, 'runs', run, 'analysis', 'per_snapshot.csv'),
                os.path.join(out, 'statements.csv'))
            # The friction column is mean ± std, as in the campaign's table1.csv.
            with open(os.path.join(out, 'table1.csv')) as f:
                first = next(csv.DictReader(f))
            self.assertEqual(friction[0][8], f"{float(first['friction_mean']):.3f} ± {float(first['friction_std']):.3f}")


class CommittedCampaign(unittest.TestCase, Checks):
    def test_committed_main_campaign(self):
        data = os.path.join(SOURCE, 'docs', 'data')
        text = subprocess.run([sys.executable, SCRIPT, os.path.join(data, 'campaign')],
                              check=True, capture_output=True, text=True).stdout
        with open(os.path.join(data, 'campaign', 'table1.csv')) as f:
            runs = [r['run'] for r in csv.DictReader(f)]
        self.assertEqual(len(runs), 22)
        _, statements = table_rows(text, 'run | F_c > F_mean')
        self.assertEqual([r[0] for r in statements], runs)
        self.check_statements(
            text, lambda run: os.path.join(data, 'campaign', 'per_snapshot', run + '.csv'),
            os.path.join(data, 'campaign', 'statements.csv'))
        # The K+1 ratio column against table2.csv.
        header, ratios = table_rows(text, 'run | snapshots')
        with open(os.path.join(data, 'campaign', 'table2.csv')) as f:
            t2 = {r['run']: r for r in csv.DictReader(f)}
        for row in ratios:
            r = t2[row[0]]
            want = (f"{float(r['Kp1_mean']) / float(r['paper_Kp1_mean']):.1f}"
                    if r['paper_Kp1_mean'] else '-')
            self.assertEqual(row[header.index('K+1 gouge/paper')], want)
        # The verdicts: the F_c drops of the c* runs recounted, and the rule applied.
        header, tests = table_rows(text, 'statement | ')
        row = next(t for t in tests if t[1] == 'F_c falls at friction drops')
        falls_more = 0
        for run in ('om015c', 'om017c', 'om016c', 'om013c', 'om017c_0.00005', 'om016Lc'):
            shear = shear_rows(os.path.join(data, 'campaign', 'per_snapshot', run + '.csv'))
            up = down = 0
            for a, b in zip(shear, shear[1:]):
                if float(b['friction']) < float(a['friction']):
                    up += float(b['F_c']) > float(a['F_c'])
                    down += float(b['F_c']) < float(a['F_c'])
            self.assertIn(f'{run}: {up}/{down} (', row[2])
            falls_more += down > up
        self.assertEqual(row[3], f'{falls_more}/6')
        for t in tests:
            on_side, total = map(int, t[3].split('/'))
            p = float(t[4])
            want = ('does not hold' if on_side < total else
                    'holds' if p < 0.05 else 'holds in direction, not significant')
            self.assertEqual(t[5], want, t)


if __name__ == '__main__':
    unittest.main()

#!/usr/bin/env python3
"""How well a person's arm swivel can be told from the hand alone.

usage: swivel_predictability.py FILE.csv [--config NAME] [--k K]

Reads `build/bench/mocap_realism --csv FILE` (one row per frame,
configuration and arm; the person's swivel and hand columns are the same
for every configuration, so one configuration's rows are used: dls-rest
by default) and predicts each subject's swivel from the other subjects'
frames (cross-validation by subject), three ways:
  constant  the other subjects' median swivel;
  linear    least squares on the 9 hand features (the wrist from the
            shoulder, divided by 60 cm; the palm's normal and direction);
  knn       the median swivel of the K nearest training arms (default 50)
            in the same features.
Prints the median and 90th percentile of |predicted - person| (degrees,
wrapped). A solver that sees only the hand's position and orientation
cannot, on these takes, get nearer people than the best of these."""
import csv
import sys

FEATURES = ('reach_out_cm', 'reach_up_cm', 'reach_fwd_cm', 'palm_normal_out', 'palm_normal_up',
            'palm_normal_fwd', 'palm_dir_out', 'palm_dir_up', 'palm_dir_fwd')


def wrap(a):
    return (a + 180.0) % 360.0 - 180.0


def quantile(values, q):
    v = sorted(values)
    return v[min(len(v) - 1, int(q * (len(v) - 1) + 0.5))]


def solve(a, b):
    """Gaussian elimination with partial pivoting: a x = b."""
    n = len(b)
    m = [row[:] + [b[i]] for i, row in enumerate(a)]
    for c in range(n):
        p = max(range(c, n), key=lambda r: abs(m[r][c]))
        m[c], m[p] = m[p], m[c]
        for r in range(c + 1, n):
            f = m[r][c] / m[c][c]
            for k in range(c, n + 1):
                m[r][k] -= f * m[c][k]
    x = [0.0] * n
    for r in range(n - 1, -1, -1):
        x[r] = (m[r][n] - sum(m[r][k] * x[k] for k in range(r + 1, n))) / m[r][r]
    return x


def linear_fit(xs, ys, ridge=1e-3):
    rows = [[1.0] + x for x in xs]
    n = len(rows[0])
    a = [[sum(r[i] * r[j] for r in rows) + (ridge if i == j else 0.0) for j in range(n)] for i in range(n)]
    b = [sum(r[i] * y for r, y in zip(rows, ys)) for i in range(n)]
    w = solve(a, b)
    return lambda x: w[0] + sum(wi * xi for wi, xi in zip(w[1:], x))


def knn_fit(xs, ys, k):
    def predict(x):
        d = sorted((sum((a - b) ** 2 for a, b in zip(t, x)), y) for t, y in zip(xs, ys))
        return quantile([y for _, y in d[:k]], 0.5)
    return predict


def main(argv):
    if not argv or argv[0].startswith('-'):
        print(__doc__.split('\n\n')[1], file=sys.stderr)
        return 2
    config = argv[argv.index('--config') + 1] if '--config' in argv else 'dls-rest'
    k = int(argv[argv.index('--k') + 1]) if '--k' in argv else 50
    rows = [r for r in csv.DictReader(open(argv[0])) if r['config'] == config]
    if not rows or FEATURES[0] not in rows[0]:
        print(f'swivel_predictability.py: no `{config}` rows with the hand columns in {argv[0]}', file=sys.stderr)
        return 2
    data = []
    for r in rows:
        x = [float(r[f]) for f in FEATURES]
        x[0:3] = [v / 60.0 for v in x[0:3]]
        data.append((r['subject'], x, float(r['person_swivel_deg'])))
    errors = {'constant': [], 'linear': [], f'knn (k={k})': []}
    for s in sorted({d[0] for d in data}):
        train = [d for d in data if d[0] != s]
        test = [d for d in data if d[0] == s]
        xs, ys = [d[1] for d in train], [d[2] for d in train]
        guesses = {'constant': lambda x, c=quantile(ys, 0.5): c, 'linear': linear_fit(xs, ys),
                   f'knn (k={k})': knn_fit(xs, ys, k)}
        for name, predict in guesses.items():
            errors[name] += [abs(wrap(predict(x) - y)) for _, x, y in test]
    print(f'{len(data)} arms, held out by subject: |predicted - person| swivel, degrees')
    for name, e in errors.items():
        print(f'  {name:12s} median {quantile(e, 0.5):5.1f}  p90 {quantile(e, 0.9):5.1f}')
    return 0


if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))

#!/usr/bin/python3
"""Writes a synthetic run folder in the formats of docs/run-folder.md and the analysis's
analysis-files.md, and expected.json with the numbers the tests check the report and the VTK
files against. The percolation here is its own small union-find, independent of gouge's.

usage: make_fixture_run.py RUN_DIR [--nx 12 --ny 6 --nz 8] [--snapshots 3] [--seed 1]
"""
import argparse, json, math, os, random

import h5py
import numpy as np

DIAMETER = 5e-4


def lattice(nx, ny, nz, rng):
    """Gouge particles on a jittered cubic lattice between one bottom and one top plate layer."""
    ids, pos, rad, role = [], [], [], []
    index = {}
    for k in range(-1, nz + 1):
        for j in range(ny):
            for i in range(nx):
                r = 0 if 0 <= k < nz else (2 if k < 0 else 1)
                index[(i, j, k)] = len(ids)
                ids.append(1000 + len(ids))
                jitter = [rng.uniform(-0.02, 0.02) * DIAMETER for _ in range(3)]
                pos.append([(i + 0.5) * DIAMETER + jitter[0], (j + 0.5) * DIAMETER + jitter[1],
                            (k + 1.5) * DIAMETER + jitter[2]])
                rad.append(0.5 * DIAMETER * rng.uniform(0.98, 1.02))
                role.append(r)
    return ids, np.array(pos), np.array(rad), role, index


def contacts_of(nx, ny, nz, index, pos, lx, rng):
    """Neighbour pairs along x (periodic), y and z; plate pairs never; a few side-wall contacts."""
    out = []
    for (i, j, k), a in index.items():
        for di, dj, dk in ((1, 0, 0), (0, 1, 0), (0, 0, 1)):
            ii, jj, kk = (i + di) % nx, j + dj, k + dk
            if (ii, jj, kk) not in index:
                continue
            b = index[(ii, jj, kk)]
            gouge_a, gouge_b = 0 <= k < nz, 0 <= kk < nz
            if not gouge_a and not gouge_b:
                continue
            branch = pos[b] - pos[a]
            branch[0] -= lx * round(branch[0] / lx)
            # Half the plate contacts are written plate-first, as an engine may.
            if not gouge_a and rng.random() < 0.5:
                a, b, branch = b, a, -branch
            out.append((a, b, branch))
        if 0 <= k < nz and j == 0 and i % 3 == 0:
            out.append((a, -3, np.array([0.0, -2 * pos[a][1], 0.0])))
    return out


def percolation(n, role, contacts, force):
    """F_c, K+1 and the clusters at any threshold, as docs/analysis.md defines them."""
    edges = [(c, force[c]) for c in range(len(contacts)) if contacts[c][1] != -3]
    edges.sort(key=lambda e: -e[1])

    def clusters(ft):
        parent = list(range(n))

        def find(a):
            while parent[a] != a:
                parent[a] = parent[parent[a]]
                a = parent[a]
            return a
        touch = [0] * n
        for c, f in edges:
            if f < ft:
                break
            a, b, _ = contacts[c]
            ga = role[a] == 0
            gb = b >= 0 and role[b] == 0
            if ga and gb:
                parent[find(a)] = find(b)
            else:
                g, other = (a, b) if ga else (b, a)
                touch[g] |= 1 if role[other] == 1 else 2
        mask, size = {}, {}
        for p in range(n):
            if role[p] != 0:
                continue
            r = find(p)
            mask[r] = mask.get(r, 0) | touch[p]
            size[r] = size.get(r, 0) + 1
        spanning = sorted([r for r in mask if mask[r] == 3], key=lambda r: -size[r])
        return find, spanning, size

    # F_c: the largest F_t at which something spans. Spanning only grows as F_t falls, so a
    # bisection over the sorted forces finds the first one at which it does.
    forces = [f for _, f in edges]
    lo, hi = 0, len(forces) - 1
    if not clusters(forces[hi])[1]:
        return None, clusters
    while lo < hi:
        mid = (lo + hi) // 2
        if clusters(forces[mid])[1]:
            hi = mid
        else:
            lo = mid + 1
    return forces[lo], clusters


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('run_dir')
    ap.add_argument('--nx', type=int, default=12)
    ap.add_argument('--ny', type=int, default=6)
    ap.add_argument('--nz', type=int, default=8)
    ap.add_argument('--snapshots', type=int, default=3)
    ap.add_argument('--seed', type=int, default=1)
    ap.add_argument('--no-analysis', action='store_true')
    args = ap.parse_args()
    rng = random.Random(args.seed)
    run = args.run_dir
    os.makedirs(os.path.join(run, 'snapshots'), exist_ok=True)
    nx, ny, nz = args.nx, args.ny, args.nz
    lx, ly = nx * DIAMETER, ny * DIAMETER
    lo = [0.0, 0.0, 0.0]
    # The periodic box reaches far above the top plate (the plates' outer faces are at 0 and
    # (nz + 2) DIAMETER), as a run's box may: the report's 3D view must frame the layer.
    hi = [lx, ly, 2 * (nz + 2) * DIAMETER]

    with open(os.path.join(run, 'config.toml'), 'w') as f:
        # One long line, as gouge's own comments are: the page must wrap it inside its box.
        f.write('# synthetic fixture' + ', a comment longer than the page is wide' * 6 + '\n[psd]\nkind = "gaussian"\nmean_diameter_m = 0.0005\n'
                'std_diameter_m = 4.4e-05\n\n[loading]\nnormal_stress_pa = 15000000.0\n'
                'shear_velocity_m_per_s = 0.01\n')

    # timeseries: 5 compaction rows, then shear rows up to strain 0.5
    n_compaction, n_shear = 5, 60
    cols = ['step', 'time_s', 'stage', 'shear_strain', 'shear_stress_pa', 'normal_stress_pa',
            'shear_stress_top_pa', 'shear_stress_bottom_pa', 'normal_stress_top_pa',
            'normal_stress_bottom_pa', 'friction_top', 'friction_bottom', 'friction',
            'thickness_m', 'inertial_number', 'kinetic_energy_j', 'contacts', 'coordination']
    rows = []
    for r in range(n_compaction + n_shear):
        shear = r >= n_compaction
        strain = (r - n_compaction) / (n_shear - 1) * 0.5 if shear else 0.0
        mu = 0.36 + 0.03 * math.sin(20 * strain) if shear else 0.05
        sigma = 15e6 * (1 + 0.01 * math.cos(7 * r))
        rows.append([r * 100, r * 1e-5, 'shear' if shear else 'compaction', strain, mu * sigma, sigma,
                     (mu + 0.01) * sigma, (mu - 0.01) * sigma, sigma, sigma, mu + 0.01, mu - 0.01, mu,
                     nz * DIAMETER * (1 + 0.01 * strain), 1e-3 * (1 + strain), 1e-6, 1700, 5.5])
    with open(os.path.join(run, 'timeseries.csv'), 'w') as f:
        f.write(','.join(cols) + '\n')
        for row in rows:
            f.write(','.join(repr(v) if not isinstance(v, str) else v for v in row) + '\n')

    ids, pos, rad, role, index = lattice(nx, ny, nz, rng)
    contacts = contacts_of(nx, ny, nz, index, pos, lx, rng)
    n = len(ids)
    expected = {'timeseries_rows': n_compaction + n_shear, 'shear_rows': n_shear,
                'particles': n, 'box': {'lo': lo, 'hi': hi}, 'snapshots': []}
    snap_steps = [n_compaction * 100 + 1000 * (s + 1) for s in range(args.snapshots)]
    jsonl = []
    for s, step in enumerate(snap_steps):
        strain = 0.1 + 0.15 * s
        # |F| lognormal and distinct; direction along the branch plus a tangential part
        force = [rng.lognormvariate(-6, 0.6) for _ in contacts]
        fn, ft = [], []
        for (a, b, branch), f in zip(contacts, force):
            u = branch / np.linalg.norm(branch)
            t = np.cross(u, [0.3, 0.5, 0.8]); t /= np.linalg.norm(t)
            cn, ct = f * math.cos(0.3), f * math.sin(0.3)
            fn.append(-cn * u); ft.append(ct * t)
        vel = np.array([[rng.uniform(-1, 1) * 1e-3 for _ in range(3)] for _ in range(n)])
        path = os.path.join(run, 'snapshots', f'snapshot_{step:012d}.h5')
        with h5py.File(path, 'w') as h:
            # Fixed-length ASCII strings, as gouge writes them (the HDF5 wrapper of the foundation
            # does not read h5py's default variable-length UTF-8 strings yet).
            for k, v in dict(format='gouge-snapshot', source='fixture', units='SI').items():
                h.attrs[k] = np.bytes_(v)
            h.attrs['format_version'] = np.int64(1)
            h.attrs['step'] = np.int64(step)
            h.attrs['time_s'] = step * 1e-7
            h.attrs['shear_strain'] = strain
            h.attrs['shear_axis'] = np.int64(0)
            h.attrs['normal_axis'] = np.int64(2)
            h['box/lo'] = np.array(lo); h['box/hi'] = np.array(hi)
            h['box/periodic'] = np.array([1, 0, 0], dtype=np.uint8)
            h['particles/id'] = np.array(ids, dtype=np.int64)
            h['particles/radius'] = rad
            h['particles/position'] = pos
            h['particles/velocity'] = vel
            h['particles/angular_velocity'] = np.zeros((n, 3))
            h['particles/role'] = np.array(role, dtype=np.uint8)
            h['contacts/id_i'] = np.array([ids[a] for a, b, _ in contacts], dtype=np.int64)
            h['contacts/id_j'] = np.array([ids[b] if b >= 0 else b for a, b, _ in contacts], dtype=np.int64)
            h['contacts/contact_point'] = np.array([pos[a] + 0.5 * br for a, b, br in contacts])
            h['contacts/force_normal'] = np.array(fn)
            h['contacts/force_tangential'] = np.array(ft)
            h['contacts/branch'] = np.array([br for a, b, br in contacts])
            h['contacts/overlap'] = np.full(len(contacts), 1e-7)
        # Recompute |F| from the stored vectors, as any reader will.
        force = [float(np.linalg.norm(a + b)) for a, b in zip(fn, ft)]
        force_contacts = [c for c in range(len(contacts)) if contacts[c][1] != -3]
        fmean = sum(force[c] for c in force_contacts) / len(force_contacts)
        fmax = max(force[c] for c in force_contacts)
        f_c, clusters = percolation(n, role, contacts, force)
        find, spanning, size = clusters(f_c)
        kp1 = size[spanning[0]]
        gouge = [p for p in range(n) if role[p] == 0]
        entry = {'step': step, 'shear_strain': strain, 'file': os.path.relpath(path, run),
                 'mean_gouge_radius': float(np.mean(rad[gouge])),
                 'contacts': len(contacts), 'force_contacts': len(force_contacts),
                 'f_mean': fmean, 'f_max': fmax, 'f_c': f_c, 'k_plus_1': kp1,
                 'force': [force[c] for c in force_contacts],
                 'kind': [('gouge' if contacts[c][1] >= 0 and role[contacts[c][1]] == 0 and role[contacts[c][0]] == 0 else 'boundary')
                          for c in force_contacts],
                 'network_file': None}
        thresholds = [('1Fc', f_c), ('0.9Fc', 0.9 * f_c)]
        tinfo = []
        for name, t in thresholds:
            fnd, sp, sz = clusters(t)
            tinfo.append({'name': name, 'F_t': t, 'F_t_rel': t / fmax, 'spanning_clusters': len(sp),
                          'spanning_sizes': [sz[r] for r in sp], 'find': fnd, 'roots': sp})
        entry['thresholds'] = [{k: v for k, v in t.items() if k not in ('find', 'roots')} for t in tinfo]
        # the analysis network file for all but the middle snapshot (that one the report builds itself)
        if not args.no_analysis and s != 1:
            cut = min(t for _, t in thresholds)
            keep = [c for c in force_contacts if force[c] >= cut]
            touched = sorted({p for c in keep for p in contacts[c][:2] if p >= 0})
            local = {p: q for q, p in enumerate(touched)}
            ci, cj, p0, p1, labels = [], [], [], [], [[] for _ in tinfo]
            spanning_contacts = [0 for _ in tinfo]
            for c in keep:
                a, b, br = contacts[c]
                if role[a] != 0:
                    a, b, br = b, a, -br
                ci.append(local[a]); cj.append(local[b])
                p0 += list(pos[a]); p1 += list(pos[a] + br)
                for q, t in enumerate(tinfo):
                    if force[c] < t['F_t']:
                        labels[q].append(-1)
                        continue
                    root = t['find'](a)
                    lab = t['roots'].index(root) if root in t['roots'] else len(t['roots']) + 7
                    labels[q].append(lab)
                    if lab < len(t['roots']):
                        spanning_contacts[q] += 1
            net = {'format': 'gouge-network', 'format_version': 1, 'step': step, 'shear_strain': strain,
                   'shear_axis': 0, 'normal_axis': 2,
                   'box': {'lo': lo, 'hi': hi, 'periodic': [True, False, False]},
                   'F_mean': fmean, 'F_max': fmax, 'F_c': f_c, 'F_cut': cut, 'truncated': False,
                   'thresholds': entry['thresholds'],
                   'particles': {'id': [ids[p] for p in touched], 'role': [role[p] for p in touched],
                                 'radius': [float(rad[p]) for p in touched],
                                 'position': [float(x) for p in touched for x in pos[p]]},
                   'contacts': {'i': ci, 'j': cj, 'F': [force[c] for c in keep], 'p0': p0, 'p1': p1,
                                'labels': labels}}
            os.makedirs(os.path.join(run, 'analysis', 'network'), exist_ok=True)
            npath = os.path.join(run, 'analysis', 'network', f'snapshot_{step:012d}.json')
            with open(npath, 'w') as f:
                json.dump(net, f)
            entry['network_file'] = os.path.relpath(npath, run)
            entry['network_contacts'] = len(keep)
            entry['network_force'] = [force[c] for c in keep]
            entry['spanning_contacts_at'] = {t['name']: spanning_contacts[q] for q, t in enumerate(tinfo)}
        expected['snapshots'].append(entry)
        ratio = [force[c] / fmean for c in force_contacts]
        counts = [0] * 100
        for v in ratio:
            if v < 10:
                counts[int(v / 0.1)] += 1
        curve_rel = [1 - k / 40 for k in range(41)]
        jsonl.append({'file': entry['file'], 'step': step, 'shear_strain': strain,
                      'timeseries': {'friction': 0.36}, 'n_force_contacts': len(force_contacts),
                      'F_mean': fmean, 'F_max': fmax, 'F_c': f_c, 'F_c_rel': f_c / fmax, 'K_plus_1': kp1,
                      'spanning_clusters_at_F_c': len(spanning),
                      'force_histogram': {'lo': 0.0, 'hi': 10.0, 'bins': 100, 'counts': counts},
                      'orientation': {'bins': 36, 'bin_width_deg': 5.0, 'shear_normal': [1.0] * 36,
                                      'shear_transverse': [2.0] * 36, 'strong_force_n': 36.0,
                                      'fabric_strong': {'angle_deg': 125.0, 'angle_acute_deg': 55.0}},
                      'percolation_curve': {'F_t_rel': curve_rel, 'spanning_clusters': [0] * 41,
                                            'largest_cluster_size': [1] * 41, 'largest_spanning_size': [0] * 41},
                      'thresholds': [{'name': t['name'], 'F_t': t['F_t'], 'F_t_rel': t['F_t_rel'],
                                      'spanning': [{'size': z, 'linearity': 0.8, 'planarity': 0.1, 'isotropy': 0.1,
                                                    'long_axis_angle_deg': 120.0} for z in t['spanning_sizes']]}
                                     for t in tinfo]})
    if not args.no_analysis:
        with open(os.path.join(run, 'analysis', 'snapshots.jsonl'), 'w') as f:
            for o in jsonl:
                f.write(json.dumps(o) + '\n')
        with open(os.path.join(run, 'analysis', 'summary_table2.csv'), 'w') as f:
            f.write('run,snapshots,step_increment,F_mean,F_max,F_max_max,Fc_abs_mean,Fc_abs_std,Fc_rel_mean,'
                    'Fc_rel_std,Kp1_mean,Kp1_std,non_percolating,friction_mean,friction_std\n')
            f.write(f'fixture,{len(jsonl)},1000,0.003,0.02,0.03,0.01,0.001,0.3,0.03,60,10,0,0.36,0.02\n')
    with open(os.path.join(run, 'expected.json'), 'w') as f:
        json.dump(expected, f)


if __name__ == '__main__':
    main()

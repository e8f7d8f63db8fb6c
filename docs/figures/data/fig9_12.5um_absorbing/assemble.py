# Assembles figure 9 at 12.5 um with absorbing sides (JC, Yg1, 15 us): eps_g = 10 % at P_l = 150 MPa
# and eps_g = 50 % at P_l = 150 and 140 MPa, the paper's three curves, every run with the binary of
# c3e750f (the solver of figure 8's session 19 runs, before the second-order remap; session 20).
# The out/ sweeps it reads are not in git; kept as the record of how this directory was made.
# Redraw: /usr/bin/python3 tools/study/figures.py docs/figures/data/fig9_12.5um_absorbing
import csv, os
root = '/work/main'
here = os.path.join(root, 'docs/figures/data/fig9_12.5um_absorbing')
dst = os.path.join(here, 'fig9_crater_epsg')
os.makedirs(dst, exist_ok=True)
SPEED, STEEL, TARGET = 'objects.projectile.speed', 'objects.projectile.material', 'objects.target.material'
EPS, PL = 'materials.edm3_yg1.porosity.eps_g', 'materials.edm3_yg1.porosity.P_l'
KEYS = ['run', SPEED, STEEL, TARGET, EPS, PL, 'status', 'reason']
rows, fields = [], None
# (sweep directory under out/, its eps_g, the name of its copy of sweep.toml here)
SWEEPS = [('out/s20/fig8_jc2685_c3e750f', '0.1', 'sweep_eps10_2685.toml'),
          ('out/s20/fig8_jc_c3e750f', '0.1', 'sweep_eps10.toml'),
          ('out/fig9_12.5um_absorbing_s20', '0.5', 'sweep_eps50.toml')]
for sub, eps, toml in SWEEPS:
    sweep = os.path.join(root, sub)
    if not os.path.exists(os.path.join(sweep, 'results.csv')):
        continue
    open(os.path.join(here, toml), 'w').write(open(os.path.join(sweep, 'sweep.toml')).read())
    for r in csv.DictReader(open(os.path.join(sweep, 'results.csv'))):
        if r['status'] != 'completed':
            continue
        fields = fields or [k for k in r if k not in KEYS and k != SPEED and k != PL]
        name = f"eps{eps}_{r['run']}"
        row = {'run': name, SPEED: r[SPEED], STEEL: 'steel_52100_jc', TARGET: 'edm3_yg1', EPS: eps,
               PL: r[PL], 'status': 'completed', 'reason': ''}
        row.update({k: r.get(k, '') for k in fields})
        rows.append(row)
        s = os.path.join(sweep, 'runs', r['run'], 'summary.json')
        if os.path.exists(s):
            open(os.path.join(dst, name + '_summary.json'), 'w').write(open(s).read())
rows.sort(key=lambda r: (r[EPS], -float(r[PL]), float(r[SPEED])))
with open(os.path.join(dst, 'results.csv'), 'w', newline='') as f:
    w = csv.DictWriter(f, KEYS + fields)
    w.writeheader()
    for r in rows:
        w.writerow(r)
print(len(rows), 'rows')

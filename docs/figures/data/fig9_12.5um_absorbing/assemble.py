# Assembles figure 9 at 12.5 um with absorbing sides: the eps_g = 10 % runs are figure 8's JC runs at
# P_l = 140 and 150 MPa (../fig8_12.5um_absorbing, sessions 15-18), the eps_g = 50 % ones session 20's
# sweep, run with the binary of c3e750f (the solver of figure 8's session 19 runs, before the
# second-order remap). The out/ sweep it reads is not in git; kept as the record of how this
# directory was made. Redraw: /usr/bin/python3 tools/study/figures.py docs/figures/data/fig9_12.5um_absorbing
import csv, os
root = '/work/main'
here = os.path.join(root, 'docs/figures/data/fig9_12.5um_absorbing')
dst = os.path.join(here, 'fig9_crater_epsg')
os.makedirs(dst, exist_ok=True)
SPEED, STEEL, TARGET = 'objects.projectile.speed', 'objects.projectile.material', 'objects.target.material'
EPS, PL = 'materials.edm3_yg1.porosity.eps_g', 'materials.edm3_yg1.porosity.P_l'
KEYS = ['run', SPEED, STEEL, TARGET, EPS, PL, 'status', 'reason']
rows, fields = [], None
fig8 = os.path.join(root, 'docs/figures/data/fig8_12.5um_absorbing/fig8_crater_pl')
for r in csv.DictReader(open(os.path.join(fig8, 'results.csv'))):
    if r[STEEL] != 'steel_52100_jc' or r[PL] not in ('140e6', '150e6') or r['status'] != 'completed':
        continue
    fields = fields or [k for k in r if k not in KEYS]
    row = {k: r.get(k, '') for k in KEYS}
    row[EPS] = '0.1'
    row.update({k: r[k] for k in fields})
    rows.append(row)
    s = os.path.join(fig8, r['run'] + '_summary.json')
    if os.path.exists(s):
        open(os.path.join(dst, r['run'] + '_summary.json'), 'w').write(open(s).read())
sweep = os.path.join(root, 'out/fig9_12.5um_absorbing_s20')
if os.path.exists(os.path.join(sweep, 'results.csv')):
    open(os.path.join(here, 'sweep_s20.toml'), 'w').write(open(os.path.join(sweep, 'sweep.toml')).read())
    for r in csv.DictReader(open(os.path.join(sweep, 'results.csv'))):
        if r['status'] != 'completed':
            continue
        name = 's20_' + r['run']
        row = {'run': name, SPEED: r[SPEED], STEEL: 'steel_52100_jc', TARGET: 'edm3_yg1', EPS: '0.5',
               PL: r[PL], 'status': 'completed', 'reason': ''}
        row.update({k: r.get(k, '') for k in fields})
        rows.append(row)
        s = os.path.join(sweep, 'runs', r['run'], 'summary.json')
        if os.path.exists(s):
            open(os.path.join(dst, name + '_summary.json'), 'w').write(open(s).read())
rows.sort(key=lambda r: (r[EPS], r[PL], float(r[SPEED])))
with open(os.path.join(dst, 'results.csv'), 'w', newline='') as f:
    w = csv.DictWriter(f, KEYS + fields)
    w.writeheader()
    for r in rows:
        w.writerow(r)
print(len(rows), 'rows')

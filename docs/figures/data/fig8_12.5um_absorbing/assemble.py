# Assembles figure 8 at 12.5 um with absorbing sides from the sweeps and single runs of sessions 15-19
# (the out/ run directories they name are not in git; kept as the record of how this directory was made).
import csv, json, os, sys
root = '/work/main'
dst = os.path.join(root, 'docs/figures/data/fig8_12.5um_absorbing/fig8_crater_pl')
os.makedirs(dst, exist_ok=True)
SPEED, STEEL, PL = 'objects.projectile.speed', 'objects.projectile.material', 'materials.edm3_yg1.porosity.P_l'
TARGET = 'objects.target.material'
rows, fields = [], None
def add_sweep(path, steel, tag):
    global fields
    if not os.path.exists(os.path.join(path, 'results.csv')): return
    for r in csv.DictReader(open(os.path.join(path, 'results.csv'))):
        if r['status'] != 'completed': continue
        diag = [k for k in r if k not in ('run', SPEED, PL, 'status', 'reason')]
        if fields is None: fields = diag
        name = f"{tag}_{r['run']}"
        rows.append(dict({'run': name, SPEED: r[SPEED], STEEL: steel, TARGET: 'edm3_yg1', PL: r[PL], 'status': 'completed', 'reason': ''}, **{k: r[k] for k in diag}))
        s = os.path.join(path, 'runs', r['run'], 'summary.json')
        if os.path.exists(s):
            open(os.path.join(dst, name + '_summary.json'), 'w').write(open(s).read())
def add_summary(path, speed, steel, pl, name):
    d = json.load(open(path))
    row = {'run': name, SPEED: speed, STEEL: steel, TARGET: 'edm3_yg1', PL: pl, 'status': 'completed', 'reason': ''}
    for k in fields:
        v = d.get(k, '')
        row[k] = ('true' if v else 'false') if isinstance(v, bool) else v
    rows.append(row)
    open(os.path.join(dst, name + '_summary.json'), 'w').write(open(path).read())
add_sweep(root + '/out/fig8_jc_12.5um_absorbing_s17', 'steel_52100_jc', 'jc_s17')
add_sweep(root + '/out/fig8_epp_12.5um_absorbing_s18', 'steel_52100_epp', 'epp_s18')
add_sweep(root + '/out/fig8_epp140_12.5um_absorbing_s18', 'steel_52100_epp', 'epp140_s18')
add_sweep(root + '/out/fig8_epp_12.5um_absorbing_s18b', 'steel_52100_epp', 'epp_s18b')
s15 = root + '/docs/figures/data/session15/'
add_summary(s15 + 'fig8_run_0000_jc2685_pl140_absorbing_12.5um_summary.json', '2685', 'steel_52100_jc', '140e6', 'jc_s15_speed=2685_P_l=140e6')
add_summary(s15 + 'fig8_run_0001_jc2685_pl150_absorbing_12.5um_summary.json', '2685', 'steel_52100_jc', '150e6', 'jc_s15_speed=2685_P_l=150e6')
j = root + '/out/fig8_jc2685_pl200_s18/runs'
if os.path.isdir(j):
    for r in os.listdir(j):
        s = os.path.join(j, r, 'summary.json')
        if os.path.exists(s) and json.load(open(s)).get('status') == 'completed':
            add_summary(s, '2685', 'steel_52100_jc', '200e6', 'jc_s18_speed=2685_P_l=200e6')
with open(os.path.join(dst, 'results.csv'), 'w', newline='') as f:
    w = csv.DictWriter(f, ['run', SPEED, STEEL, TARGET, PL, 'status', 'reason'] + fields)
    w.writeheader()
    for r in rows: w.writerow(r)
print(len(rows), 'rows')

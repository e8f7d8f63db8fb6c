# Assembles figure 8 at 12.5 um (15 us, absorbing sides, eps_g = 10 %) with the JC column from the
# solver of c3e750f (sessions 20-21) and the EPP rows from fig8_12.5um_absorbing (sessions 18-19,
# af1f3eb and c3e750f, whose solvers differ by two refactorings with the same results); any JC
# point not run with c3e750f falls back to fig8_12.5um_absorbing's (session 17, f00b907-fc96746). The out/ sweep directories it reads are not in git; kept
# as the record of how this directory was made. Run from the repository root.
import csv, json, os, shutil
root = os.getcwd()
dst = os.path.join(root, 'docs/figures/data/fig8_12.5um_c3e750f/fig8_crater_pl')
old = os.path.join(root, 'docs/figures/data/fig8_12.5um_absorbing/fig8_crater_pl')
os.makedirs(dst, exist_ok=True)
SPEED, STEEL, PL = 'objects.projectile.speed', 'objects.projectile.material', 'materials.edm3_yg1.porosity.P_l'
TARGET = 'objects.target.material'
old_rows = list(csv.DictReader(open(os.path.join(old, 'results.csv'))))
fields = list(old_rows[0].keys())
rows = []
def add_sweep(path, tag):
    if not os.path.exists(os.path.join(path, 'results.csv')): return
    for r in csv.DictReader(open(os.path.join(path, 'results.csv'))):
        if r['status'] != 'completed': continue
        row = {k: r.get(k, '') for k in fields}
        row.update({'run': f"{tag}_{r['run']}", STEEL: 'steel_52100_jc', TARGET: 'edm3_yg1'})
        rows.append(row)
        shutil.copy(os.path.join(path, 'runs', r['run'], 'summary.json'),
                    os.path.join(dst, row['run'] + '_summary.json'))
add_sweep(os.path.join(root, 'out/s20/fig8_jc_c3e750f'), 'jc_s20')
add_sweep(os.path.join(root, 'out/s20/fig8_jc2685_c3e750f'), 'jc_s20')
add_sweep(os.path.join(root, 'out/s21/fig8_jc2685_pl_c3e750f'), 'jc_s21_2685')
add_sweep(os.path.join(root, 'out/s21/fig8_jc3500_pl_c3e750f'), 'jc_s21_3500')
add_sweep(os.path.join(root, 'out/s21/fig8_jc1500_pl_c3e750f'), 'jc_s21_1500')
have = {(r[STEEL], r[SPEED], r[PL]) for r in rows}
for r in old_rows:
    key = (r[STEEL], r[SPEED], r[PL])
    if key in have: continue
    rows.append(r)
    shutil.copy(os.path.join(old, r['run'] + '_summary.json'), os.path.join(dst, r['run'] + '_summary.json'))
with open(os.path.join(dst, 'results.csv'), 'w', newline='') as f:
    w = csv.DictWriter(f, fields)
    w.writeheader()
    for r in rows: w.writerow(r)
print(len(rows), 'rows')

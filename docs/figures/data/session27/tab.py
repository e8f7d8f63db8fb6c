# usage: /usr/bin/python3 tab.py SWEEP_DIR...: PPD/d_p, % of the maximum, F where failed; crater D/d_p
import csv,sys
for d in sys.argv[1:]:
    rows=list(csv.DictReader(open(d+'/results.csv')))
    rows.sort(key=lambda r: float(r['objects.projectile.speed']))
    p=[float(r['ppd_over_dp']) if r['status']=='completed' else float('nan') for r in rows]
    mx=max(p)
    print(d, ' '.join('%s:%.2f(%.0f%%%s)'%(r['objects.projectile.speed'],x,100*x/mx,'F' if r.get('projectile_failed')=='true' else '') for r,x in zip(rows,p)), 'D:', ' '.join('%.2f'%float(r['crater_diameter_over_dp']) for r in rows))

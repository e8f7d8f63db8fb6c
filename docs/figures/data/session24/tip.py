import csv, sys, glob, json, os
d_p = 5e-4
for run in sorted(glob.glob(sys.argv[1] + '/runs/*')):
    rows = list(csv.DictReader(open(run + '/history.csv')))
    t = [float(r['time']) for r in rows]; z = [float(r['projectile_tip_z']) for r in rows]
    v = [float(r['projectile_velocity_z']) for r in rows]
    out = []
    for tt in [3e-6, 4.5e-6, 6e-6, 8e-6, 10e-6, 12e-6, 15e-6]:
        k = min(range(len(t)), key=lambda i: abs(t[i] - tt))
        if abs(t[k] - tt) < 0.3e-6: out.append('%4.1fus %.3f (%+.0f)' % (tt * 1e6, -z[k] / d_p, v[k]))
    kmin = min(range(len(z)), key=lambda i: z[i])
    s = ''
    if os.path.exists(run + '/summary.json'):
        js = json.load(open(run + '/summary.json')); s = 'ppd %.3f' % js['ppd_over_dp']
    print(os.path.basename(run), ' | '.join(out), '| deepest %.3f at %.2f us' % (-z[kmin] / d_p, t[kmin] * 1e6), s)

# Per node: the steel side's and graphite side's velocity change in the Lagrange phase and in the remap, summed over the trace
import sys, re, collections
lines = open(sys.argv[1]).read().splitlines()
pat = re.compile(r"TR (\d+) (\S+) (lag|rem) node (\d+) (\d+) chi (\S+) wp (\S+) u (\S+) (\S+) du (\S+) (\S+) side_p (\S+) (\S+) t (\S+) (\S+)")
last = {}
acc = collections.defaultdict(lambda: [0.0]*8)
first = {}
for L in lines:
    m = pat.match(L)
    if not m: continue
    step, t, ph, i, j = int(m[1]), float(m[2]), m[3], int(m[4]), int(m[5])
    sp = (float(m[12]), float(m[13])); st = (float(m[14]), float(m[15]))
    key = (i, j)
    if key in last:
        pph, psp, pst = last[key]
        a = acc[key]
        off = 0 if ph == 'lag' else 4
        a[off+0] += sp[0]-psp[0]; a[off+1] += sp[1]-psp[1]; a[off+2] += st[0]-pst[0]; a[off+3] += st[1]-pst[1]
    else:
        first[key] = (t, sp, st)
    last[key] = (ph, sp, st)
for key in sorted(acc):
    a = acc[key]
    print(key, 'start steel %.1f %.1f graphite %.1f %.1f' % (*first[key][1], *first[key][2]), '| end steel %.1f %.1f graphite %.1f %.1f' % (*last[key][1], *last[key][2]))
    print('     lagrange: steel %+.1f %+.1f graphite %+.1f %+.1f | remap: steel %+.1f %+.1f graphite %+.1f %+.1f' % tuple(a))

import csv,sys
for d in sys.argv[1:]:
    rows=list(csv.DictReader(open(d+'/results.csv')))
    keys=[k for k in rows[0] if k.startswith('materials.')]
    for r in sorted(rows,key=lambda r:(tuple(r[k] for k in keys),float(r['objects.projectile.speed']))):
        print(d.split('/')[-1],[r[k] for k in keys],r['objects.projectile.speed'],'ppd %.2f'%float(r['ppd_over_dp']),'F' if r['projectile_failed']=='true' else '-',
          'dmg_end %.3g peak %.3g t_f %s disp %.3f eps_max %.2f width %.2f resH %.2f resW %.2f vz %.0f'%(float(r['projectile_damaged_mass_fraction']),float(r['projectile_damaged_mass_fraction_peak']),r['projectile_failed_time_s'][:7],float(r['projectile_dispersed_mass_fraction']),float(r['projectile_max_plastic_strain']),float(r['projectile_max_width_m'])/5e-4,float(r['projectile_residual_height_m'])/5e-4,float(r['projectile_residual_width_m'])/5e-4,float(r['projectile_velocity_z'])))

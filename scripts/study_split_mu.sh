#!/bin/bash
# The README's 3D study: split_mu and split_mu_wet, each channel mode, castering nose, pilot steering (default
# gains) and pilot steering with the former default gains (k_y 0.008, k_psi 0.38, k_r 0.03 s: under-damped on the
# 3D model, gear_dynamics/pilot_steering.hpp).
cd "$(dirname "$0")/.."
out=${1:-results/study_split_mu}; mkdir -p "$out"
for sc in split_mu split_mu_wet; do for ch in independent low_select yaw_limited; do for ns in caster pilot pilot_former; do
  extra="--set nose_steering.mode=$ns"
  [ $ns = pilot_former ] && extra="--set nose_steering.mode=pilot --set nose_steering.lateral_gain_rad_per_m=0.008 --set nose_steering.heading_gain=0.38 --set nose_steering.yaw_rate_gain_s=0.03"
  build/lgsim run scenarios/$sc.yaml --set anti_skid.channels=$ch $extra --out $out/$sc-$ch-$ns >$out/$sc-$ch-$ns.log 2>&1 || echo "$sc $ch $ns FAILED: $(tail -1 $out/$sc-$ch-$ns.log)"
done; done; done
OUT="$out" python3 - <<'PY'
import json,os
names={'caster':'caster','pilot':'pilot','pilot_former':'pilot, former gains'}
for sc in ['split_mu','split_mu_wet']:
 for ch in ['independent','low_select','yaw_limited']:
  for ns in ['caster','pilot','pilot_former']:
   f=os.environ['OUT']+'/%s-%s-%s/summary.json'%(sc,ch,ns)
   if not os.path.exists(f): print("| %s | %s | %s | run failed |"%(sc,ch,names[ns])); continue
   d=json.load(open(f))
   yn=lambda b: 'yes' if b else 'no'
   print("| %s | %s | %s | %.1f | %s | %.1f | %.1f | %d / %d | %s / %s | %s | %.1f |" % (sc,ch,names[ns],d['stop_distance_m'], d['end_reason'], d['lateral_deviation_max_m'], d['heading_end_deg'], d['deep_skid_count_left'], d['deep_skid_count_right'], yn(d['wheel_locked_left']), yn(d['wheel_locked_right']), yn(d['left_runway']), d['real_time_factor']))
PY

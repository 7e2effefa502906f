id: syn-1773
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: variant
  name: hands_on_hips~1-2
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_on_hips
  seed: 1
  index: 2
  pose: hands_on_hips
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.22514407404022083, volume: 0.1935208866155158, height: 0.24959595959595948}
- {id: 1, label: ARM_B, length: 0.16510188116338922, volume: 0.16065170029364403,
  height: 0.7106349206349206}
- {id: 2, label: LOWARM_A, length: 0.016216940407558004, volume: 0.014019134223737805,
  height: 0.5451851851851851}
- {id: 3, label: HEAD, length: 0.09531484896053198, volume: 0.1277825139717723, height: 0.8856790123456788}
- {id: 4, label: BODY, length: 0.0768017946543198, volume: 0.13441318556408074, height: 0.6473015873015874}
- {id: 5, label: LEG_A, length: 0.21421791229114207, volume: 0.20962394619683627,
  height: 0.27366666666666667}
- {id: 6, label: ARM_A, length: 0.20720254848283812, volume: 0.1599886331344132, height: 0.7065497076023391}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 4]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [5, 6]

id: syn-2116
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arms_raised~1-1
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: arms_raised
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.25610934839007976, volume: 0.2209965203227956, height: 0.22056668295065945}
- {id: 1, label: BODY, length: 0.09530642065566965, volume: 0.2095209891167543, height: 0.5622383784974664}
- {id: 2, label: ARM_A, length: 0.1939941851160971, volume: 0.11075738505959873, height: 0.831339857436269}
- {id: 3, label: LEG_A, length: 0.262898658326785, volume: 0.24379951136447767, height: 0.21587377480277306}
- {id: 4, label: HEAD_UPARM, length: 0.19169138751136844, volume: 0.21492559413637374,
  height: 0.8013732833957553}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]

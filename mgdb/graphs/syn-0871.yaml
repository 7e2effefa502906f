id: syn-0871
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arm_raised_l~1-1
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: arm_raised_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.03139425641293004, volume: 0.002738032149796856,
  height: 0.6998191681735985}
- {id: 1, label: UNLABELED, length: 0.020294710612983977, volume: 0.001236530648295354,
  height: 0.670886075949367}
- {id: 2, label: ARM_A, length: 0.17451029947561802, volume: 0.1086380498145204, height: 0.7492465340566606}
- {id: 3, label: LEG_B, length: 0.27034548072550435, volume: 0.25075075075075076,
  height: 0.28279019660651766}
- {id: 4, label: HEAD_UPARM, length: 0.16533524228154586, volume: 0.20040628864158275,
  height: 0.8928270042194092}
- {id: 5, label: BODY, length: 0.09570239513364304, volume: 0.21683448154036392, height: 0.6395042194092826}
- {id: 6, label: LEG_A, length: 0.24241761535777487, volume: 0.21939586645468998,
  height: 0.2661040787623066}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 5]
- [3, 5]
- [3, 6]
- [4, 5]
- [5, 6]

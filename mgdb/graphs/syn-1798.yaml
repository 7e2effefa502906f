id: syn-1798
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.17521630873719377, volume: 0.10451761102603369,
  height: 0.8164078056551174}
- {id: 1, label: BODY, length: 0.08449651008595359, volume: 0.19104134762633998, height: 0.5432098765432098}
- {id: 2, label: UNLABELED, length: 0.01223394667584224, volume: 0.004498468606431854,
  height: 0.6543209876543211}
- {id: 3, label: HEAD, length: 0.07521315835155577, volume: 0.1127488514548239, height: 0.7592592592592593}
- {id: 4, label: LEG_B, length: 0.24861998879224725, volume: 0.2551684532924962, height: 0.2227964398507034}
- {id: 5, label: ARM_A, length: 0.17163306871651418, volume: 0.10260336906584994,
  height: 0.8172043010752688}
- {id: 6, label: LEG_A, length: 0.2325870186406932, volume: 0.2294218989280245, height: 0.2328042328042328}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 5]
- [4, 6]
